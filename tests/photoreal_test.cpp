// The povray engine: renders keyed by what POV-Ray sees, deterministic, and
// true to the ground truth (the modeller finds the objects where the exact
// footprints are, through the lens's distortion and the objects' side faces).
// The renders live in tests/data/renders, so these tests never start POV-Ray
// except to check that it still draws the same bytes (skipped without it).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <unistd.h>

#include "graspack/core/gripper.hpp"
#include "graspack/io/error.hpp"
#include "graspack/grasp/evaluate.hpp"
#include "graspack/grasp/grasp_planner.hpp"
#include "graspack/grasp/target.hpp"
#include "graspack/photoreal/photoreal.hpp"
#include "graspack/vision/calibration.hpp"
#include "graspack/vision/image_io.hpp"
#include "graspack/vision/model_accuracy.hpp"
#include "graspack/vision/modeller.hpp"
#include "graspack/vision/scene.hpp"

namespace {
using namespace graspack;

const std::string kCache = std::string(GRASPACK_SOURCE_DIR) + "/tests/data/renders";

vision::Scene one_object(const std::string& shape, double x, double y, double theta, double thickness_mm) {
  vision::Scene s;
  s.seed = 11;
  s.render.engine = "povray";
  vision::SceneObject o;
  o.spec.name = shape;
  o.x_mm = x;
  o.y_mm = y;
  o.theta = theta;
  o.thickness_mm = thickness_mm;
  s.objects = {o};
  return s;
}

// A thin blue box off the image's centre.
vision::Scene thin_box() { return one_object("box", 35, -20, 0.35, 2); }
// A 20 mm rattle far from the camera's axis: its side faces show.
vision::Scene thick_rattle() { return one_object("rattle", 95, 55, 0.9, 20); }
// A 30 mm remote control under a camera tilted 25 degrees: its top is seen
// 10 mm from its footprint.
vision::Scene tilted_remote() {
  vision::Scene s = one_object("remote_control", 30, -40, 2.6, 30);
  const double tilt = 25 * CV_PI / 180;
  s.camera = vision::Camera::looking_down(500, 0, 500 * std::tan(tilt), 0, {}, tilt);
  return s;
}
// The thin box near a corner under a strong barrel distortion.
vision::Scene distorted_box() {
  vision::Scene s = one_object("box", -150, 95, -0.5, 2);
  vision::Intrinsics k;
  k.k1 = -0.25;
  k.k2 = 0.05;
  s.camera = vision::Camera::looking_down(500, 0, 0, 0, k);
  return s;
}

std::string file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(Photoreal, ARenderIsKeyedByWhatPovRaySeesNotByTheSensor) {
  const vision::Scene base = thin_box();
  vision::Scene noisy = base;
  noisy.render.noise = 8;
  noisy.render.blur = 1.5;
  EXPECT_EQ(photoreal::scene_key(base), photoreal::scene_key(noisy)) << "noise levels must share one render";
  vision::Scene metal = base, wood_table = base, moved = base, thick = base;
  metal.objects[0].material = "metal";
  wood_table.render.table = "wood";
  moved.objects[0].x_mm += 0.5;
  thick.objects[0].thickness_mm = 10;
  for (const vision::Scene* s : {&metal, &wood_table, &moved, &thick})
    EXPECT_NE(photoreal::scene_key(base), photoreal::scene_key(*s));
}

TEST(Photoreal, AMissingRenderIsAnErrorWhenRenderingIsOff) {
  vision::Scene s = thin_box();
  s.objects[0].x_mm = 1.25;  // a render nobody made
  EXPECT_THROW((void)photoreal::render(s, {kCache, false}), io::InputError);
}

TEST(Photoreal, TheModellerFindsAThinMatteObjectWhereTheTruthIs) {
  const vision::Scene s = thin_box();
  const cv::Mat img = photoreal::render(s, {kCache, false});
  ASSERT_EQ(img.cols, 640);
  const auto models = vision::model_objects(img, s.camera);
  ASSERT_EQ(models.size(), 1u);
  const auto truth = vision::ground_truth(s);
  const vision::BoxError e = vision::compare_box(models[0].box_mm, truth[0]);
  EXPECT_LT(e.centre_mm, 0.6);
  EXPECT_LT(e.angle_deg, 0.5);
  EXPECT_LT(std::abs(e.width_mm), 1.5);
  EXPECT_LT(std::abs(e.height_mm), 1.5);
  EXPECT_GT(vision::outline_iou(models[0], truth[0], s.camera), 0.93);
}

TEST(Photoreal, TheLensDistortionIsTheCamerasOwn) {
  // The modeller undistorts with the camera's model: if the engine bent the
  // image the other way, the box would land millimetres off.
  const vision::Scene s = distorted_box();
  const cv::Mat img = photoreal::render(s, {kCache, false});
  const auto models = vision::model_objects(img, s.camera);
  ASSERT_EQ(models.size(), 1u);
  const vision::BoxError e = vision::compare_box(models[0].box_mm, vision::ground_truth(s)[0]);
  EXPECT_LT(e.centre_mm, 1.0);
  EXPECT_LT(e.angle_deg, 1.0);
}

/// The largest distance (mm) by which a footprint vertex lies outside the
/// model's outline seen at its height.
double footprint_outside_mm(const vision::ObjectModel& m, const vision::TruthObject& t, const vision::Camera& cam) {
  const vision::Camera seen = vision::camera_for(m, cam);
  std::vector<cv::Point2f> outline;
  for (const cv::Point& p : m.contour) {
    const Eigen::Vector2d v = seen.pixel_to_table({p.x, p.y});
    outline.emplace_back(static_cast<float>(v.x()), static_cast<float>(v.y()));
  }
  double worst = 0;
  for (const auto& part : t.parts)
    for (const auto& v : part)
      worst = std::max(worst, -cv::pointPolygonTest(outline, cv::Point2f(static_cast<float>(v.x()), static_cast<float>(v.y())), true));
  return worst;
}

/// A thick object is one model, and a jaw kept clear of it by the
/// planner's clearance misses the object: its outline, seen at the height
/// the modeller found (or at the table when it found none), covers the
/// footprint.
std::vector<vision::ObjectModel> expect_one_covering_model(const vision::Scene& s) {
  const cv::Mat img = photoreal::render(s, {kCache, false});
  const auto models = vision::model_objects(img, s.camera);
  EXPECT_EQ(models.size(), 1u);
  if (!models.empty()) {
    EXPECT_LT(footprint_outside_mm(models[0], vision::ground_truth(s)[0], s.camera), core::Gripper{}.jaw_clearance_mm);
  }
  return models;
}

TEST(Photoreal, AThickObjectsSideFacesStayWithIt) { expect_one_covering_model(thick_rattle()); }

TEST(Photoreal, AnObliqueViewOfAThickObjectIsSeenAtItsHeight) {
  // Seen at the table, its top would lie 10 mm off the footprint.
  const vision::Scene s = tilted_remote();
  const auto models = expect_one_covering_model(s);
  ASSERT_FALSE(models.empty());
  const vision::TruthObject t = vision::ground_truth(s)[0];
  EXPECT_NEAR(models[0].height_mm, 30, 3);
  EXPECT_GT(vision::outline_iou(models[0], t, s.camera), 0.9);
  EXPECT_LT(vision::compare_box(models[0].box_mm, t).centre_mm, 1.5);
}

TEST(Photoreal, PovRayDrawsTheCommittedRendersAgain) {
  if (!photoreal::povray_available()) GTEST_SKIP() << "povray is not on PATH";
  // A folder of this process's own: two test runs at once must not share it.
  const std::string dir = testing::TempDir() + "/graspack_renders_" + std::to_string(::getpid());
  std::filesystem::remove_all(dir);
  const vision::Scene s = thin_box();
  (void)photoreal::render(s, {dir, true});
  const std::string key = photoreal::scene_key(s);
  EXPECT_TRUE(file_bytes(dir + "/" + key + ".png") == file_bytes(kCache + "/" + key + ".png")) << "render " << key << " differs";
  std::filesystem::remove_all(dir);
}

}  // namespace

namespace {

// Part 4 of issue 43: a photo as a user has it -- a plain PNG and a camera
// calibrated from chessboard photos (instances/photo, made by
// instances/photo/make.py with POV-Ray) -- modelled and grasped, the grasps
// judged on the scene's exact footprints.
const std::string kPhoto = std::string(GRASPACK_SOURCE_DIR) + "/instances/photo";

std::vector<std::string> board_photos() {
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::directory_iterator(kPhoto + "/boards")) out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  return out;
}

TEST(PhotoEndToEnd, TheCalibratedCameraPutsTheTableWhereItIs) {
  const vision::Calibration c = vision::calibrate(board_photos(), kPhoto + "/table.png", {9, 6, 20});
  EXPECT_EQ(c.boards, 18);
  EXPECT_LT(c.rms_px, 0.3);
  // Where the photo's objects lie, the calibrated camera maps pixels to the
  // table within 1.5 mm of the true camera (the scene's).
  const vision::Scene truth_scene = vision::parse_scene(kPhoto + "/scene.json");
  for (const vision::TruthObject& t : vision::ground_truth(truth_scene)) {
    const Eigen::Vector2d px = truth_scene.camera.table_to_pixel({t.x_mm, t.y_mm});
    EXPECT_LT((c.camera.pixel_to_table(px) - Eigen::Vector2d(t.x_mm, t.y_mm)).norm(), 1.5) << t.name;
  }
}

TEST(PhotoEndToEnd, APhotoIsModelledAndGraspedThroughACalibration) {
  const vision::Calibration c = vision::calibrate(board_photos(), kPhoto + "/table.png", {9, 6, 20});
  const cv::Mat photo = vision::read_image(kPhoto + "/photo.png", vision::ImageMode::colour);
  const auto truth = vision::ground_truth(vision::parse_scene(kPhoto + "/scene.json"));
  const auto models = vision::model_objects(photo, c.camera);
  const auto planner = grasp::make_grasp_planner("antipodal");
  std::vector<int> grasped(truth.size(), 0);
  for (std::size_t m = 0; m < models.size(); ++m) {
    if (models[m].occluded || models[m].touches_border) continue;
    const int shown = vision::shown_truth(models[m], truth, c.camera);
    if (shown < 0) continue;
    const grasp::PlanResult plan = planner->plan(models[m], grasp::obstacles_for(models, m), c.camera, core::Gripper{});
    if (plan.status != grasp::PlanStatus::ok) continue;
    const grasp::Evaluation ev = grasp::evaluate_grasp(plan.grasps.front(), truth, shown, core::Gripper{});
    grasped[static_cast<std::size_t>(shown)] += ev.outcome == grasp::Outcome::success;
  }
  for (std::size_t i = 0; i < truth.size(); ++i) EXPECT_EQ(grasped[i], 1) << truth[i].name << " (a " << i << ")";
}

}  // namespace
