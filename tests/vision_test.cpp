#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "graspack/core/prng.hpp"
#include "graspack/io/error.hpp"
#include "graspack/vision/camera.hpp"
#include "graspack/vision/model_accuracy.hpp"
#include "graspack/vision/modeller.hpp"
#include "graspack/vision/scene.hpp"
#include "graspack/vision/table_region.hpp"

using namespace graspack::vision;

TEST(Camera, PixelTableRoundTripsWithAndWithoutDistortion) {
  for (double k1 : {0.0, -0.15}) {
    Intrinsics k;
    k.k1 = k1;
    k.k2 = k1 == 0 ? 0 : 0.02;
    const Camera cam = Camera::looking_down(500, 12, -7, 0.3, k);
    for (double u : {0.0, 100.5, 319.5, 639.0})
      for (double v : {0.0, 239.5, 479.0}) {
        const Eigen::Vector2d mm = cam.pixel_to_table({u, v});
        const Eigen::Vector2d back = cam.table_to_pixel(mm);
        EXPECT_NEAR(back.x(), u, 1e-9) << k1;
        EXPECT_NEAR(back.y(), v, 1e-9) << k1;
      }
  }
}

TEST(Camera, LooksStraightDownFromHalfAMetre) {
  const Camera cam = Camera::looking_down();
  const Eigen::Vector2d centre = cam.pixel_to_table({319.5, 239.5});
  EXPECT_NEAR(centre.x(), 0, 1e-12);
  EXPECT_NEAR(centre.y(), 0, 1e-12);
  EXPECT_NEAR(cam.mm_per_pixel(), 500.0 / 600.0, 1e-9);
  // Table x runs along image columns, table y against image rows.
  const Eigen::Vector2d px = cam.table_to_pixel({10, 10});
  EXPECT_GT(px.x(), 319.5);
  EXPECT_LT(px.y(), 239.5);
}

TEST(Render, SameSeedSameBytesOtherSeedOtherBytes) {
  Scene s = parse_scene(R"({"seed": 5, "render": {"shadow": true},
      "objects": [{"shape": "remote_control", "theta": 0.3}, {"shape": "salt_shaker", "x_mm": 120}]})");
  const cv::Mat a = render(s), b = render(s);
  ASSERT_EQ(a.size(), cv::Size(640, 480));
  EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0.0);
  s.seed = 6;
  EXPECT_GT(cv::norm(a, render(s), cv::NORM_L1), 0.0);
}

namespace {
ObjectModel model_one(const std::string& spec) {
  const Scene s = parse_scene(spec);
  const auto models = model_objects(render(s), s.camera);
  EXPECT_FALSE(models.empty()) << spec;
  return models.empty() ? ObjectModel{} : models.front();
}
}  // namespace

TEST(Modeller, BoxOfARotatedRectangleIsWithinTolerance) {
  const std::string spec =
      R"({"seed": 11, "objects": [{"shape": "box", "x_mm": 30, "y_mm": -20, "theta": 0.6}]})";
  const ObjectModel m = model_one(spec);
  const auto truth = ground_truth(parse_scene(spec));
  const BoxError e = compare_box(m.box_mm, truth.front());
  EXPECT_LT(e.centre_mm, 0.5);
  EXPECT_LT(e.angle_deg, 0.5);
  EXPECT_LT(std::fabs(e.width_mm), 0.8);
  EXPECT_LT(std::fabs(e.height_mm), 0.8);
  EXPECT_NEAR(truth.front().box_w, 90, 1e-3);
  EXPECT_FALSE(m.occluded);
  EXPECT_GT(m.contour.size(), 200u);
}

namespace {
// A disc with a bar 1.6 mm wide (two pixels) reaching 30 mm beyond it, as
// the polygon of a scene: x_mm of the bar's tip is 50 mm from the centre.
std::string disc_with_a_bar(double theta) {
  std::string pts;
  for (int i = 0; i <= 60; ++i) {
    const double t = 0.05 + (2 * CV_PI - 0.1) * i / 60;
    pts += fmt::format("[{:.4f}, {:.4f}],", 20 * std::cos(t), 20 * std::sin(t));
  }
  pts += "[50, -0.8], [50, 0.8]";
  return fmt::format(R"({{"seed": 5, "objects": [{{"shape": "polygon", "points_mm": [{}], "x_mm": 10, "y_mm": 15, "theta": {}}}]}})",
                     pts, theta);
}
double reach_along(const ObjectModel& m, const Camera& cam, double theta) {
  double reach = 0;
  for (const cv::Point& p : m.contour) {
    const Eigen::Vector2d t = cam.pixel_to_table({p.x, p.y}) - Eigen::Vector2d(10, 15);
    reach = std::max(reach, t.x() * std::cos(theta) + t.y() * std::sin(theta));
  }
  return reach;
}
}  // namespace

TEST(Modeller, FollowsAThinPartPastTheCoarseDetection) {
  // A part two pixels wide falls between the coarse samples and under the
  // half-contrast cut; a jaw that comes down on it collides. With the thin
  // parts stage the outline reaches the bar's tip; without it, it does not.
  for (double theta : {0.3, 1.2, 2.5}) {
    const Scene s = parse_scene(disc_with_a_bar(theta));
    const cv::Mat img = render(s);
    const auto with = model_objects(img, s.camera);
    ModellerParams off;
    off.follow_thin_parts = false;
    const auto without = model_objects(img, s.camera, off);
    ASSERT_EQ(with.size(), 1u);
    ASSERT_EQ(without.size(), 1u);
    EXPECT_NEAR(reach_along(with.front(), s.camera, theta), 50, 1.5) << theta;
    EXPECT_LT(reach_along(without.front(), s.camera, theta), 48) << theta;
  }
}

TEST(Modeller, ThinPartsLeaveAPlainOutlineAndItsNeighboursAlone) {
  // A box's outline stays at 50 % coverage (the soft rim is not a part), and
  // two boxes 2.5 mm apart (3 px: their rims touch) stay two objects.
  const std::string spec = R"({"seed": 7, "objects": [{"shape": "box", "x_mm": 0, "y_mm": 0, "theta": 0.2},
      {"shape": "rectangle", "x_mm": 0, "y_mm": 0, "theta": 0.2}]})";
  Scene s = parse_scene(spec);
  s.objects[1].x_mm = (90 / 2.0 + 80 / 2.0 + 2.5) * std::cos(0.2);
  s.objects[1].y_mm = (90 / 2.0 + 80 / 2.0 + 2.5) * std::sin(0.2);
  const cv::Mat img = render(s);
  ModellerParams off;
  off.follow_thin_parts = false;
  const auto with = model_objects(img, s.camera), without = model_objects(img, s.camera, off);
  ASSERT_EQ(with.size(), 2u);
  ASSERT_EQ(without.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) EXPECT_EQ(with[i].contour, without[i].contour);
}

TEST(Modeller, ATableRegionKeepsTheFloorOutAndFlagsObjectsItsEdgeCuts) {
  // A photo whose border shows floor and clutter, not table: the table is
  // the polygon in the middle. Without the region the modeller learns the
  // floor as the table; with it, it finds the box and only the box, and
  // the object its edge cuts is flagged.
  const std::string spec = R"({"seed": 3, "objects": [{"shape": "box", "x_mm": -20, "y_mm": 10, "theta": 0.5},
      {"shape": "salt_shaker", "x_mm": 225, "y_mm": 0}]})";
  const Scene s = parse_scene(spec);
  cv::Mat img = render(s);
  const std::vector<cv::Point> table = {{80, 60}, {580, 40}, {600, 440}, {60, 420}};
  cv::Mat region = cv::Mat::zeros(img.size(), CV_8U);
  cv::fillPoly(region, std::vector<std::vector<cv::Point>>{table}, cv::Scalar(255));
  graspack::core::SplitMix64 rng(9);
  cv::Mat floor(img.size(), CV_8UC3, cv::Scalar(60, 90, 140));
  for (int i = 0; i < 60; ++i) {  // tiles and things lying on the floor
    const cv::Point a(static_cast<int>(rng.below(640)), static_cast<int>(rng.below(480)));
    cv::rectangle(floor, a, a + cv::Point(10 + static_cast<int>(rng.below(40)), 10 + static_cast<int>(rng.below(40))),
                  cv::Scalar(static_cast<double>(rng.below(256)), static_cast<double>(rng.below(256)), static_cast<double>(rng.below(256))),
                  cv::FILLED);
  }
  floor.copyTo(img, region == 0);
  ModellerParams with;
  with.table_region = region;
  const auto models = model_objects(img, s.camera, with);
  const auto truth = ground_truth(s);
  std::vector<const ObjectModel*> whole;
  for (const auto& m : models)
    if (!m.touches_border) whole.push_back(&m);
  ASSERT_EQ(whole.size(), 1u);
  const BoxError e = compare_box(whole.front()->box_mm, truth.front());
  EXPECT_LT(e.centre_mm, 1.0);
  EXPECT_LT(e.angle_deg, 1.0);
  EXPECT_LT(std::fabs(e.width_mm), 1.5);
  EXPECT_EQ(models.size(), 2u);  // and the shaker, which the region's edge cuts
  const auto without = model_objects(img, s.camera);
  EXPECT_NE(without.size(), 2u);
}

/// A floor of tiles (60 px, each its own shade, parted by dark joints) with
/// things lying on it, outside `table`.
cv::Mat tiled_floor(cv::Size size, std::uint64_t seed) {
  graspack::core::SplitMix64 rng(seed);
  cv::Mat floor(size, CV_8UC3, cv::Scalar(40, 45, 50));
  for (int y = 0; y < size.height; y += 60)
    for (int x = 0; x < size.width; x += 60) {
      const double g = 120 + static_cast<double>(rng.below(60));
      cv::rectangle(floor, {x + 2, y + 2}, {x + 57, y + 57}, cv::Scalar(g - 10, g, g + 15), cv::FILLED);
    }
  for (int i = 0; i < 12; ++i) {  // chair feet, cables, a robot's base
    const cv::Point a(static_cast<int>(rng.below(static_cast<std::uint64_t>(size.width))),
                      static_cast<int>(rng.below(static_cast<std::uint64_t>(size.height))));
    cv::circle(floor, a, 6 + static_cast<int>(rng.below(20)),
               cv::Scalar(static_cast<double>(rng.below(256)), static_cast<double>(rng.below(256)), static_cast<double>(rng.below(256))),
               cv::FILLED);
  }
  return floor;
}

TEST(TableRegion, TheTableIsFoundAmongTheFloorsTilesAndWhatLiesOnIt) {
  // Found automatically (--table-roi auto), the region holds the table with
  // the objects on it and none of the floor, and the modeller then finds
  // what the given region finds.
  const Scene s = parse_scene(R"({"seed": 5, "objects": [{"shape": "box", "x_mm": -20, "y_mm": 10, "theta": 0.5},
      {"shape": "rattle", "x_mm": 60, "y_mm": -40, "theta": 2.0}]})");
  const std::vector<cv::Point> corners = {{90, 70}, {570, 50}, {590, 430}, {70, 410}};  // an oblique camera's board
  cv::Mat table = cv::Mat::zeros(480, 640, CV_8U);
  cv::fillPoly(table, std::vector<std::vector<cv::Point>>{corners}, cv::Scalar(255));
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    cv::Mat img = render(s);
    tiled_floor(img.size(), seed).copyTo(img, table == 0);
    const cv::Mat found = find_table_region(img, "test");
    cv::Mat inner;
    cv::erode(table, inner, cv::getStructuringElement(cv::MORPH_RECT, {33, 33}));
    EXPECT_GT(cv::countNonZero(found & inner), 0.95 * cv::countNonZero(inner)) << "seed " << seed;
    EXPECT_LT(cv::countNonZero(found & ~table), 0.01 * cv::countNonZero(~table)) << "seed " << seed;
    ModellerParams given, automatic;
    given.table_region = table;
    automatic.table_region = found;
    const auto a = model_objects(img, s.camera, given), b = model_objects(img, s.camera, automatic);
    ASSERT_EQ(a.size(), b.size()) << "seed " << seed;
    EXPECT_EQ(a.size(), 2u) << "seed " << seed;
    for (std::size_t i = 0; i < a.size(); ++i)
      EXPECT_LT(std::hypot(a[i].box_mm.cx - b[i].box_mm.cx, a[i].box_mm.cy - b[i].box_mm.cy), 0.5) << "seed " << seed;
  }
}

TEST(TableRegion, APhotoWithNoSmoothRegionHasNoTable) {
  cv::Mat tiles(480, 640, CV_8UC3);
  cv::randu(tiles, cv::Scalar::all(0), cv::Scalar::all(255));
  EXPECT_THROW((void)find_table_region(tiles, "--table-roi"), graspack::io::InputError);
}

TEST(Modeller, AnObjectsConfidenceIsHighAndASoftDarkBlobsLow) {
  // A box is an edge all round; a blurred dark blob, darker than a shadow
  // may be, is modelled too, but its outline runs through its own blur.
  const Scene s = parse_scene(R"({"seed": 4, "objects": [{"shape": "box", "x_mm": -60, "y_mm": 20, "theta": 0.3}]})");
  cv::Mat img = render(s);
  cv::Mat blob = img.clone();
  cv::circle(blob, {470, 300}, 40, cv::Scalar(30, 30, 30), cv::FILLED);
  cv::GaussianBlur(blob, blob, cv::Size(0, 0), 12);
  cv::Mat spot = cv::Mat::zeros(img.size(), CV_8U);
  cv::circle(spot, {470, 300}, 90, cv::Scalar(255), cv::FILLED);
  blob.copyTo(img, spot);
  const auto models = model_objects(img, s.camera);
  ASSERT_EQ(models.size(), 2u);
  const auto box = std::min_element(models.begin(), models.end(), [](const ObjectModel& a, const ObjectModel& b) {
    return a.box_px.cx < b.box_px.cx;
  });
  const auto& other = models[box == models.begin() ? 1 : 0];
  EXPECT_GT(box->confidence, 0.9);
  EXPECT_LT(other.confidence, 0.5);
}

TEST(Modeller, SurvivesNoiseUnevenLightAndShadow) {
  const std::string spec = R"({"seed": 4, "render": {"noise": 5, "illumination": 0.5, "shadow": true},
      "objects": [{"shape": "remote_control", "x_mm": -40, "y_mm": 30, "theta": 2.2}]})";
  const BoxError e = compare_box(model_one(spec).box_mm, ground_truth(parse_scene(spec)).front());
  EXPECT_LT(e.centre_mm, 1.0);
  EXPECT_LT(e.angle_deg, 1.0);
  EXPECT_LT(std::fabs(e.width_mm), 1.5);
}

namespace {
/// How many of `scenes` the modeller finds as one object with an outline IoU of at least 0.85.
int found_whole(const std::vector<Scene>& scenes, const ModellerParams& p) {
  int found = 0;
  for (const Scene& s : scenes) {
    const auto models = model_objects(render(s), s.camera, p);
    found += models.size() == 1 && outline_iou(models.front(), ground_truth(s).front(), s.camera) >= 0.85;
  }
  return found;
}

/// Each shape at four poses (seeds 1-4, turned by 0.4 rad each), with the
/// render settings `render` (JSON members, or empty) and the objects'
/// `colour` (JSON members, or empty).
std::vector<Scene> posed_scenes(std::initializer_list<const char*> shapes, const std::string& render, const std::string& colour) {
  std::vector<Scene> scenes;
  for (const char* shape : shapes)
    for (std::uint64_t seed = 1; seed <= 4; ++seed) {
      Scene s = parse_scene(fmt::format(R"({{"render": {{{}}}, "objects": [{{"shape": "{}", "theta": {}{}}}]}})", render, shape,
                                        0.4 * static_cast<double>(seed), colour));
      s.seed = seed;
      scenes.push_back(s);
    }
  return scenes;
}

std::vector<Scene> noisy_scenes(double noise) {
  return posed_scenes({"neck", "remote_control", "animal", "convex_polygon", "l_shape"}, fmt::format(R"("noise": {})", noise), "");
}
}  // namespace

TEST(Modeller, ANoisyImageIsSmoothedUntilItsObjectsStandOut) {
  // At 8 and 16 grey levels the noise raises every threshold above a
  // moderate object's contrast (a green neck on the green table); smoothed,
  // the image shows each object whole. Without the smoothing most are lost.
  ModellerParams off;
  off.smooth_noise = false;
  for (double noise : {8.0, 16.0}) {
    const auto scenes = noisy_scenes(noise);
    const int n = static_cast<int>(scenes.size());
    EXPECT_GE(found_whole(scenes, {}), n - 1) << noise;
    EXPECT_LE(found_whole(scenes, off), n / 2) << noise;
  }
}

TEST(Modeller, ACleanImageIsNotSmoothed) {
  // Up to about 4 grey levels the modeller sees the image as it is: the
  // outlines are pixel for pixel those without the smoothing stage.
  ModellerParams off;
  off.smooth_noise = false;
  for (double noise : {0.0, 2.0, 4.0})
    for (const Scene& s : noisy_scenes(noise)) {
      const cv::Mat img = render(s);
      const auto with = model_objects(img, s.camera), without = model_objects(img, s.camera, off);
      ASSERT_EQ(with.size(), without.size()) << noise;
      for (std::size_t i = 0; i < with.size(); ++i) EXPECT_EQ(with[i].contour, without[i].contour) << noise;
    }
}

namespace {
/// Light grey tables lit unevenly, each with one object `contrast` grey
/// levels brighter than the table and of its hue (a white shaker on a light
/// board), or none (contrast 0: the table alone).
std::vector<Scene> faint_scenes(int contrast) {
  const int c = 200 + contrast;
  return posed_scenes({"salt_shaker", "remote_control", "rounded_rectangle", "convex_polygon", "l_shape"},
                      R"("table_colour": [200, 200, 200], "table_texture": 1, "object_texture": 0, "illumination": 0.4, "noise": 2)",
                      fmt::format(R"(, "colour": [{}, {}, {}])", c, c, c));
}
}  // namespace

TEST(Modeller, AnObjectAFewGreyLevelsOffTheTableIsFoundByItsEdges) {
  // Five grey levels (2.5 %) are below every colour threshold and within
  // the uneven light's swing across the table, but not within the light's
  // change across the table around the object.
  ModellerParams off;
  off.faint_objects = ModellerParams::FaintObjects::off;
  const auto scenes = faint_scenes(5);
  const int n = static_cast<int>(scenes.size());
  EXPECT_GE(found_whole(scenes, {}), n - 1);
  EXPECT_EQ(found_whole(scenes, off), 0);
}

TEST(Modeller, AnUnevenlyLitBareTableShowsNoFaintObject) {
  for (const Scene& s : faint_scenes(0)) EXPECT_TRUE(model_objects(render(s), s.camera).empty()) << s.seed;
}

TEST(Modeller, FindsEveryObjectOfAClutteredTable) {
  const Scene s = parse_scene(R"({"seed": 2, "objects": [
      {"shape": "remote_control", "x_mm": -90, "y_mm": 110, "theta": 0.1},
      {"shape": "salt_shaker", "x_mm": -170, "y_mm": -100},
      {"shape": "pepper_shaker", "x_mm": -90, "y_mm": -100, "theta": 0.4},
      {"shape": "music_player", "x_mm": 140, "y_mm": 100, "theta": -0.3},
      {"shape": "rattle", "x_mm": 40, "y_mm": -60, "theta": 1.0}]})");
  const auto models = model_objects(render(s), s.camera);
  EXPECT_EQ(models.size(), 5u);
  for (const auto& m : models) EXPECT_FALSE(m.occluded);
}

TEST(Modeller, OverlappingObjectsYieldTheTopObjectWhole) {
  // The box lies across the remote control (later objects are on top), so
  // the remote's visible part falls into two pieces on either side.
  const std::string spec = R"({"seed": 8, "objects": [
      {"shape": "remote_control", "x_mm": 0, "y_mm": 0, "theta": 0.0},
      {"shape": "box", "x_mm": 40, "y_mm": 20, "theta": 0.5}]})";
  const Scene s = parse_scene(spec);
  const auto models = model_objects(render(s), s.camera);
  ASSERT_EQ(models.size(), 3u);
  EXPECT_FALSE(models[0].occluded);
  EXPECT_TRUE(models[1].occluded);
  EXPECT_TRUE(models[2].occluded);
  const BoxError e = compare_box(models[0].box_mm, ground_truth(s)[1]);
  EXPECT_LT(e.centre_mm, 1.5);
  EXPECT_LT(e.angle_deg, 1.5);
}

TEST(SceneSpec, BadSpecsAreRejectedWithAClearError) {
  auto err = [](const std::string& spec) {
    try {
      parse_scene(spec);
    } catch (const graspack::io::InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(err(R"({"objects": [{"shape": "teapot"}]})").rfind("--scene: scene.objects[0]: unknown shape 'teapot'", 0), 0u);
  EXPECT_EQ(err(R"({"objects": [{"shape": "box", "width_mm": -5}]})"),
            "--scene: scene.objects[0].width_mm: -5 is outside 0..1000");
  EXPECT_EQ(err(R"({"objects": [{"shape": "box", "x_mm": 900}]})"),
            "--scene: scene.objects[0] (box at x=900 mm, y=0 mm) is off the table: part of it lies outside the camera image");
  EXPECT_EQ(err("{\"objects\": [\n{\"shape\": \"box\",}]}").rfind("--scene:2: malformed JSON", 0), 0u);
  EXPECT_EQ(err(R"({"objects": []})"), "--scene: scene.objects: expected a non-empty array of objects");
  EXPECT_EQ(err(R"({"objects": [{"shape": "box"}], "lighting": 1})"), "--scene: scene: unknown key 'lighting'");
  EXPECT_EQ(err(R"({"render": {"noise": "loud"}, "objects": [{"shape": "box"}]})"),
            "--scene: scene.render.noise: expected a number");
  // Shape seeds: any 64-bit integer; not negative, no float beyond what doubles hold exactly.
  EXPECT_EQ(parse_scene(R"({"objects": [{"shape": "box", "seed": 18446744073709551615}]})").objects[0].spec.seed,
            18446744073709551615u);
  EXPECT_EQ(err(R"({"objects": [{"shape": "box", "seed": -1}]})"), "--scene: scene.objects[0].seed: -1 is outside 0..1000000000000000");
  EXPECT_EQ(err(R"({"objects": [{"shape": "box", "seed": 2e16}]})"),
            "--scene: scene.objects[0].seed: 2e+16 is outside 0..1000000000000000");
}

namespace {
// Fraction of random two-object overlaps (later object on top) where the one
// model the modeller leaves unoccluded is the top object.
double top_object_accuracy(bool seam_rule, int trials, int* judged) {
  const std::vector<std::string> names = {"remote_control", "music_player", "box", "pepper_shaker", "salt_shaker",
                                          "rattle", "rounded_rectangle", "ellipse", "l_shape"};
  graspack::core::SplitMix64 rng(2024);
  ModellerParams mp;
  mp.seam_rule = seam_rule;
  int right = 0;
  *judged = 0;
  for (int t = 0; t < trials; ++t) {
    Scene s;
    s.seed = rng.next();
    SceneObject a, b;
    a.spec.name = names[rng.below(names.size())];
    do b.spec.name = names[rng.below(names.size())];
    while (b.spec.name == a.spec.name);
    a.x_mm = -60 + 120 * rng.uniform();
    a.y_mm = -40 + 80 * rng.uniform();
    a.theta = 2 * M_PI * rng.uniform();
    const double dir = 2 * M_PI * rng.uniform(), dist = 15 + 25 * rng.uniform();
    b.x_mm = a.x_mm + dist * std::cos(dir);
    b.y_mm = a.y_mm + dist * std::sin(dir);
    b.theta = 2 * M_PI * rng.uniform();
    s.objects = {a, b};
    const auto truth = ground_truth(s);
    const auto models = model_objects(render(s), s.camera, mp);
    // Judge only scenes seen as one blob split in two or more parts.
    if (models.size() < 2 || models[0].occluded || (models.size() > 1 && !models[1].occluded)) continue;
    ++*judged;
    cv::Moments mo = cv::moments(models[0].contour);
    const Eigen::Vector2d c = s.camera.pixel_to_table({mo.m10 / mo.m00, mo.m01 / mo.m00});
    bool in_top = false;
    for (const auto& part : truth[1].parts) {
      std::vector<cv::Point2f> poly;
      for (const auto& v : part) poly.emplace_back(static_cast<float>(v.x()), static_cast<float>(v.y()));
      in_top = in_top || cv::pointPolygonTest(poly, cv::Point2f(static_cast<float>(c.x()), static_cast<float>(c.y())), false) > 0;
    }
    right += in_top;
  }
  return *judged ? static_cast<double>(right) / *judged : 0;
}
}  // namespace

TEST(Modeller, SeamBulgeFindsTheTopOfOverlappingObjectsMoreOftenThanSolidityAlone) {
  int judged_seam = 0, judged_solid = 0;
  const double seam = top_object_accuracy(true, 150, &judged_seam);
  const double solid = top_object_accuracy(false, 150, &judged_solid);
  std::printf("top object right: seam rule %.1f %% of %d, solidity only %.1f %% of %d\n", 100 * seam, judged_seam,
              100 * solid, judged_solid);
  EXPECT_GT(judged_seam, 75);
  EXPECT_GE(seam, solid);
  EXPECT_GT(seam, 0.85);
}

TEST(Modeller, ADarkObjectOnABrightPileIsModelledWhole) {
  // The black shaker's contrast is far below the orange and brown objects'
  // under it; a cut set by theirs alone would drop it into their outline.
  const Scene s = parse_scene(R"({"seed": 4, "objects": [
      {"shape": "ellipse", "x_mm": -15, "y_mm": 10, "theta": 0.3},
      {"shape": "box", "x_mm": 20, "y_mm": -5, "theta": 1.1},
      {"shape": "pepper_shaker", "x_mm": 5, "y_mm": 5, "theta": 0.5}]})");
  const auto truth = ground_truth(s);
  const auto models = model_objects(render(s), s.camera);
  ASSERT_GE(models.size(), 3u);
  EXPECT_FALSE(models[0].occluded);
  EXPECT_EQ(shown_truth(models[0], truth, s.camera), 2);
  EXPECT_LT(compare_box(models[0].box_mm, truth[2]).centre_mm, 1.0);
}

namespace {
/// A regression scene saved from a tidy-up step, and the models of its
/// image that show truth object `k`.
std::vector<ObjectModel> models_of_stored_scene(const std::string& name, int k, Scene& s) {
  s = parse_scene(std::string(GRASPACK_SOURCE_DIR "/instances/regression/scenes/") + name);
  const auto truth = ground_truth(s);
  std::vector<ObjectModel> out;
  for (const auto& m : model_objects(render(s), s.camera))
    if (shown_truth(m, truth, s.camera) == k) out.push_back(m);
  return out;
}
}  // namespace

TEST(Modeller, AStripWedgedBetweenTwoObjectsDoesNotOutweighTheGapItsObjectShowsIn) {
  // Table seed 29 of the tidy-up at step 8 (graspack tidy --seed 29
  // --objects 5-25 --draw writes it): an ellipse on a blue remote, two brown
  // boxes on both. A strip of the remote shows between the boxes and bulges
  // like a top object; the remote's pieces either side of the boxes say it
  // lies below. The ellipse, under the boxes, was taken for a top object.
  // (The scene keeps the tidy-up's own 64-bit shape seeds.)
  Scene s;
  const auto ellipse = models_of_stored_scene("table29_step08.json", 8, s);
  ASSERT_EQ(s.objects.size(), 20u);
  EXPECT_EQ(s.objects[8].spec.seed, 18223946395051930863u);
  ASSERT_EQ(ellipse.size(), 1u);
  EXPECT_TRUE(ellipse[0].occluded) << "the ellipse under the boxes is taken for a top object";
}

TEST(Modeller, APieceTooSmallToBeAnObjectStillShowsItsObjectGoesOnUnderItsNeighbour) {
  // Table seed 6 of the tidy-up at step 12: a rattle's disc under two black
  // shakers, which merge into one outline whose notch the disc fills, so
  // the disc bulges like a top object. A crescent of the disc shows between
  // the shakers, under an object's size; as evidence it says the shakers
  // lie across the rattle.
  Scene s;
  const auto rattle = models_of_stored_scene("table6_step12.json", 11, s);
  ASSERT_EQ(s.objects[11].spec.name, "rattle");
  ASSERT_EQ(rattle.size(), 1u);  // the crescent is no model of its own
  EXPECT_TRUE(rattle[0].occluded) << "the rattle under the shakers is taken for a top object";
  EXPECT_GE(rattle[0].area_px, 120);
}

TEST(Modeller, TwoObjectsOfOneColourWithTableBetweenThemAreNoObjectCutInTwo) {
  // Table seed 34 of the tidy-up at step 9: a brown box on a rattle's disc,
  // a second brown box touching the disc's far side. The rattle touches
  // both, which read as one box cut in two by the rattle, so the rattle was
  // taken for the top object; most of what lies between the boxes is table.
  Scene s;
  const auto rattle = models_of_stored_scene("table34_step09.json", 0, s);
  ASSERT_EQ(s.objects[0].spec.name, "rattle");
  ASSERT_EQ(rattle.size(), 1u);
  EXPECT_TRUE(rattle[0].occluded) << "the rattle under the box is taken for a top object";
}

TEST(Scene, RandomPilesRepeatAndTheirLastObjectLiesOnTop) {
  const std::vector<std::string> names = {"box", "ellipse", "remote_control", "rattle", "l_shape"};
  const Scene a = random_pile(names, 5, 9), b = random_pile(names, 5, 9);
  EXPECT_EQ(scene_truth_json(a), scene_truth_json(b));
  EXPECT_NE(scene_truth_json(a), scene_truth_json(random_pile(names, 5, 10)));
  const auto hidden = hidden_fraction(a);
  ASSERT_EQ(hidden.size(), 5u);
  EXPECT_EQ(hidden.back(), 0.0);
  EXPECT_GT(*std::max_element(hidden.begin(), hidden.end() - 1), 0.1);  // the later ones lie on the pile
  check_scene_in_view(a, "pile");
}

TEST(Modeller, TheFirstModelOfARandomPileShowsAnObjectNothingLiesOn) {
  // Piles of 3 and 4 differently coloured table objects; the tidy-up grasps
  // the first model. (experiments/piles.toml measures 3-6 at three noise levels.)
  const std::vector<std::string> names = {"remote_control", "box", "pepper_shaker", "salt_shaker", "rattle",
                                          "rectangle", "rounded_rectangle", "ellipse", "l_shape"};
  int right = 0;
  const int piles = 60;
  for (int t = 0; t < piles; ++t) {
    const Scene s = random_pile(names, 3 + t % 2, graspack::core::mix_seed(77, static_cast<std::uint64_t>(t)));
    const auto models = model_objects(render(s), s.camera);
    if (models.empty()) continue;
    const int k = shown_truth(models.front(), ground_truth(s), s.camera);
    right += k >= 0 && hidden_fraction(s)[static_cast<std::size_t>(k)] <= 0.01;
  }
  std::printf("first model on top in %d of %d piles\n", right, piles);
  EXPECT_GE(right, 45);  // 75 %; the rule before piles were judged got about two in three
}

TEST(Shapes, EveryFamilyMemberIsASimpleOutlineOfTheAdvertisedSize) {
  for (const std::string& family : shape_families())
    for (std::uint64_t seed = 0; seed < 40; ++seed) {
      ShapeSpec spec;
      spec.name = family;
      spec.seed = seed;
      const Shape s = make_shape(spec);
      ASSERT_FALSE(s.parts.empty()) << family;
      std::vector<cv::Point2f> pts;
      for (const auto* set : {&s.parts, &s.holes})
        for (const Polygon2& p : *set) {
          EXPECT_EQ(polygon_problem(p), "") << family << " seed " << seed;
          for (const auto& v : p) pts.emplace_back(static_cast<float>(v.x()), static_cast<float>(v.y()));
        }
      if (family == "convex_polygon" || family == "nonconvex_polygon") continue;  // sized by width/height instead
      const Box b = min_area_box(pts);
      EXPECT_GE(b.w, 59.9) << family << " seed " << seed;  // float box corners
      EXPECT_LE(b.w, 100.1) << family << " seed " << seed;
    }
}

TEST(Shapes, PolygonProblemsAreNamed) {
  EXPECT_EQ(polygon_problem({{0, 0}, {10, 0}, {0, 10}}), "");
  EXPECT_NE(polygon_problem({{0, 0}, {10, 0}}).find("at least 3"), std::string::npos);
  EXPECT_NE(polygon_problem({{0, 0}, {10, 0}, {20, 0}}).find("no area"), std::string::npos);
  EXPECT_NE(polygon_problem({{0, 0}, {10, 10}, {10, 0}, {0, 4}}).find("cross"), std::string::npos);  // a bow tie
  EXPECT_NE(polygon_problem({{0, 0}, {10, 0}, {10, 10}, {0, 10}, {0, 0.0 / 0.0}}).find("finite"), std::string::npos);
  EXPECT_NE(polygon_problem({{0, 0}, {10, 0}, {5, 0}, {5, 5}}).find("fold"), std::string::npos);
}

TEST(Render, AHoleShowsTheTable) {
  const Scene s = parse_scene(R"({"objects": [{"shape": "ring", "seed": 3}]})");
  const TruthObject t = ground_truth(s).front();
  ASSERT_EQ(t.holes.size(), 1u);
  Eigen::Vector2d c = Eigen::Vector2d::Zero();
  for (const auto& v : t.holes.front()) c += v;
  c /= static_cast<double>(t.holes.front().size());
  const cv::Mat img = render(s);
  const Eigen::Vector2d px = s.camera.table_to_pixel(c);
  const cv::Vec3b hole = img.at<cv::Vec3b>(static_cast<int>(px.y()), static_cast<int>(px.x()));
  const Eigen::Vector2d wall = s.camera.table_to_pixel(t.parts.front().front() * 0.97 + c * 0.03);
  const cv::Vec3b body = img.at<cv::Vec3b>(static_cast<int>(wall.y()), static_cast<int>(wall.x()));
  const auto dist = [](const cv::Vec3b& a, const std::array<int, 3>& b) {
    return std::abs(a[0] - b[0]) + std::abs(a[1] - b[1]) + std::abs(a[2] - b[2]);
  };
  const std::array<int, 3> table = s.render.table_colour;
  EXPECT_LT(dist(hole, table), 60);
  EXPECT_GT(dist(body, table), 100);
}
