#include "graspack/vision/scene.hpp"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <stdexcept>
#include <Eigen/LU>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>

#include "graspack/core/prng.hpp"
#include "graspack/io/error.hpp"
#include "graspack/io/text.hpp"
#include "graspack/vision/modeller.hpp"
#include "graspack/vision/outline_io.hpp"
#include "outline_json.hpp"

namespace graspack::vision {
namespace {

using core::SplitMix64;

/// The truth's minimum-area box, normalised as the modeller's (w >= h, angle in [0, pi)).
void min_box(const std::vector<Polygon2>& parts, TruthObject& t) {
  std::vector<cv::Point2f> pts;
  for (const auto& p : parts)
    for (const auto& v : p) pts.emplace_back(static_cast<float>(v.x()), static_cast<float>(v.y()));
  const Box b = min_area_box(pts);
  t.box_cx = b.cx;
  t.box_cy = b.cy;
  t.box_w = b.w;
  t.box_h = b.h;
  t.box_angle = b.angle;
}

/// Smooth random field in [-1, 1]: bilinear upsampling of a coarse grid of
/// SplitMix64 values (portable, unlike cv::RNG-based noise across versions).
cv::Mat smooth_noise(int w, int h, int cell, SplitMix64& rng) {
  const int gw = w / cell + 2, gh = h / cell + 2;
  cv::Mat g(gh, gw, CV_32F);
  for (int y = 0; y < gh; ++y)
    for (int x = 0; x < gw; ++x) g.at<float>(y, x) = static_cast<float>(2 * rng.uniform() - 1);
  cv::Mat up;
  cv::resize(g, up, cv::Size(gw * cell, gh * cell), 0, 0, cv::INTER_LINEAR);
  return up(cv::Rect(0, 0, w, h)).clone();
}


/// Exact area coverage (to 1/256 of a pixel) of a union of polygons:
/// filled without anti-aliasing at 16x resolution in the region of interest,
/// then averaged down. Pixel (x, y) covers [x - 0.5, x + 0.5] x [y - 0.5, y + 0.5].
/// (OpenCV's LINE_AA fill grows shapes by about half a pixel, which would
/// bias every measurement against the ground truth.)
cv::Mat coverage(const Camera& cam, const std::vector<Polygon2>& parts, const std::vector<Polygon2>& holes,
                 cv::Rect& roi) {
  constexpr int kS = 16;
  std::vector<std::vector<Eigen::Vector2d>> px;
  double x0 = 1e18, y0 = 1e18, x1 = -1e18, y1 = -1e18;
  std::vector<Polygon2> all = parts;
  all.insert(all.end(), holes.begin(), holes.end());
  for (const auto& p : all) {
    std::vector<Eigen::Vector2d> q;
    for (const auto& v : p) {
      q.push_back(cam.table_to_pixel(v));
      x0 = std::min(x0, q.back().x());
      y0 = std::min(y0, q.back().y());
      x1 = std::max(x1, q.back().x());
      y1 = std::max(y1, q.back().y());
    }
    px.push_back(std::move(q));
  }
  const Intrinsics& k = cam.intrinsics();
  roi = cv::Rect(cv::Point(static_cast<int>(std::floor(x0)) - 1, static_cast<int>(std::floor(y0)) - 1),
                 cv::Point(static_cast<int>(std::ceil(x1)) + 2, static_cast<int>(std::ceil(y1)) + 2)) &
        cv::Rect(0, 0, k.width, k.height);
  if (roi.empty()) return {};
  // High-resolution pixel X has its centre at (X + 0.5) / kS - 0.5 + roi.x; fillPoly
  // with 4 fractional bits fills the pixels whose centres lie inside.
  constexpr int kShift = 4;
  std::vector<std::vector<cv::Point>> hi;
  for (const auto& q : px) {
    std::vector<cv::Point> h;
    for (const auto& v : q) {
      const double X = (v.x() - roi.x + 0.5) * kS - 0.5, Y = (v.y() - roi.y + 0.5) * kS - 0.5;
      h.emplace_back(static_cast<int>(std::lround(X * (1 << kShift))), static_cast<int>(std::lround(Y * (1 << kShift))));
    }
    hi.push_back(std::move(h));
  }
  cv::Mat big = cv::Mat::zeros(roi.height * kS, roi.width * kS, CV_8U);
  // One polygon at a time: fillPoly's even-odd rule would cut the overlap of
  // two parts out of their union.
  for (std::size_t i = 0; i < hi.size(); ++i)
    cv::fillPoly(big, std::vector<std::vector<cv::Point>>{hi[i]}, cv::Scalar(i < parts.size() ? 255 : 0), cv::LINE_8, kShift);
  cv::Mat small;
  cv::resize(big, small, roi.size(), 0, 0, cv::INTER_AREA);
  small.convertTo(small, CV_32F, 1.0 / 255);
  return small;
}

}  // namespace

std::vector<TruthObject> ground_truth(const Scene& scene) {
  std::vector<TruthObject> out;
  for (const SceneObject& o : scene.objects) {
    const Shape s = make_shape(o.spec);
    TruthObject t;
    t.name = s.name;
    t.x_mm = o.x_mm;
    t.y_mm = o.y_mm;
    t.theta = o.theta;
    t.straight_sides = s.straight_sides;
    for (const auto& p : s.parts) t.parts.push_back(place(p, o.x_mm, o.y_mm, o.theta));
    for (const auto& p : s.holes) t.holes.push_back(place(p, o.x_mm, o.y_mm, o.theta));
    min_box(t.parts, t);
    out.push_back(std::move(t));
  }
  return out;
}

Scene random_pile(const std::vector<std::string>& names, int n, std::uint64_t seed) {
  if (names.empty() || n < 1 || n > 12) throw std::invalid_argument("a pile holds 1..12 objects of at least one shape");
  SplitMix64 rng(core::mix_seed(seed, 0x9113));
  Scene scene;
  scene.seed = seed;
  std::vector<std::string> left;
  for (int i = 0; i < n; ++i) {
    if (left.empty()) left = names;
    const std::size_t pick = rng.below(left.size());
    SceneObject o;
    o.spec.name = left[pick];
    o.spec.seed = rng.below(1'000'000'000);  // within what a scene file accepts: the pile can be saved and re-read
    left.erase(left.begin() + static_cast<std::ptrdiff_t>(pick));
    // Redraw the offset until the object stays in view; the pile's first
    // object near the centre leaves room for that on every side.
    for (int attempt = 0; attempt < 40; ++attempt) {
      if (i == 0) {
        o.x_mm = -30 + 60 * rng.uniform();
        o.y_mm = -20 + 40 * rng.uniform();
      } else {
        const SceneObject& base = scene.objects[rng.below(scene.objects.size())];
        const double dir = 2 * CV_PI * rng.uniform(), dist = 15 + 25 * rng.uniform();
        o.x_mm = base.x_mm + dist * std::cos(dir);
        o.y_mm = base.y_mm + dist * std::sin(dir);
      }
      o.theta = 2 * CV_PI * rng.uniform();
      Scene one;
      one.objects = {o};
      try {
        check_scene_in_view(one, "");
        break;
      } catch (const std::exception&) {
        o.x_mm = scene.objects.empty() ? 0 : scene.objects.front().x_mm;
        o.y_mm = scene.objects.empty() ? 0 : scene.objects.front().y_mm;
      }
    }
    scene.objects.push_back(o);
  }
  return scene;
}

std::vector<double> hidden_fraction(const Scene& scene) {
  const std::vector<TruthObject> truth = ground_truth(scene);
  const Intrinsics& k = scene.camera.intrinsics();
  std::vector<cv::Mat> masks;
  for (const TruthObject& t : truth) {
    cv::Mat m = cv::Mat::zeros(k.height, k.width, CV_8U);
    cv::Rect roi;
    const cv::Mat c = coverage(scene.camera, t.parts, t.holes, roi);
    if (!c.empty()) {
      cv::Mat inside = c > 0.5f;
      inside.copyTo(m(roi));
    }
    masks.push_back(std::move(m));
  }
  std::vector<double> out(truth.size(), 0.0);
  cv::Mat above = cv::Mat::zeros(k.height, k.width, CV_8U);
  for (std::size_t i = truth.size(); i-- > 0;) {
    const int own = cv::countNonZero(masks[i]);
    if (own > 0) out[i] = static_cast<double>(cv::countNonZero(masks[i] & above)) / own;
    above |= masks[i];
  }
  return out;
}

const std::vector<std::string>& render_engines() {
  static const std::vector<std::string> v = {"synthetic", "povray"};
  return v;
}
const std::vector<std::string>& table_finishes() {
  static const std::vector<std::string> v = {"grey", "wood", "granite", "low_contrast"};
  return v;
}
const std::vector<std::string>& material_names() {
  static const std::vector<std::string> v = {"matte", "metal", "wood", "paper"};
  return v;
}

cv::Mat render(const Scene& scene) {
  const RenderParams& rp = scene.render;
  const Intrinsics& k = scene.camera.intrinsics();
  const int W = k.width, H = k.height;
  SplitMix64 rng(core::mix_seed(scene.seed, 0x5ce7e));
  // Table: base colour with a low-frequency and a fine texture.
  cv::Mat img(H, W, CV_32FC3);
  const cv::Mat coarse = smooth_noise(W, H, 24, rng), fine = smooth_noise(W, H, 3, rng);
  for (int y = 0; y < H; ++y) {
    auto* row = img.ptr<cv::Vec3f>(y);
    for (int x = 0; x < W; ++x) {
      const float t = static_cast<float>(rp.table_texture) * (0.7f * coarse.at<float>(y, x) + 0.3f * fine.at<float>(y, x));
      for (int c = 0; c < 3; ++c) row[x][c] = static_cast<float>(rp.table_colour[static_cast<std::size_t>(c)]) + t;
    }
  }
  const std::vector<TruthObject> truth = ground_truth(scene);
  if (rp.shadow) {
    cv::Mat soft = cv::Mat::zeros(H, W, CV_32F);
    for (const TruthObject& t : truth) {
      std::vector<Polygon2> shifted, shifted_holes;
      for (const auto& p : t.parts) shifted.push_back(place(p, rp.shadow_offset_mm, -rp.shadow_offset_mm, 0));
      for (const auto& p : t.holes) shifted_holes.push_back(place(p, rp.shadow_offset_mm, -rp.shadow_offset_mm, 0));
      cv::Rect roi;
      const cv::Mat c = coverage(scene.camera, shifted, shifted_holes, roi);
      if (!c.empty()) {
        cv::Mat dst = soft(roi);
        cv::max(dst, c, dst);
      }
    }
    cv::GaussianBlur(soft, soft, cv::Size(0, 0), 3.0);
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x) img.at<cv::Vec3f>(y, x) *= 1.0f - static_cast<float>(rp.shadow_strength) * soft.at<float>(y, x);
  }
  // Objects in order: anti-aliased coverage, own colour, stripes and speckle.
  for (std::size_t i = 0; i < truth.size(); ++i) {
    const SceneObject& o = scene.objects[i];
    const Shape s = make_shape(o.spec);
    const std::array<int, 3> col = o.has_colour ? o.colour : s.colour;
    cv::Rect roi;
    const cv::Mat cover = coverage(scene.camera, truth[i].parts, truth[i].holes, roi);
    const double period = 6 + 6 * rng.uniform(), phase = 2 * CV_PI * rng.uniform();
    const double dir = o.theta + CV_PI * rng.uniform();
    const double cd = std::cos(dir), sd = std::sin(dir);
    if (cover.empty()) continue;
    for (int y = roi.y; y < roi.y + roi.height; ++y) {
      const float* cov = cover.ptr<float>(y - roi.y);
      auto* row = img.ptr<cv::Vec3f>(y);
      for (int x = roi.x; x < roi.x + roi.width; ++x) {
        const float a = cov[x - roi.x];
        if (a <= 0) continue;
        const float tex = static_cast<float>(rp.object_texture * (0.6 * std::sin(2 * CV_PI * (cd * x + sd * y) / period + phase)));
        for (int c = 0; c < 3; ++c)
          row[x][c] = (1 - a) * row[x][c] + a * (static_cast<float>(col[static_cast<std::size_t>(c)]) + tex);
      }
    }
  }
  // Uneven lighting: a linear gradient in a random direction and vignetting.
  const double gdir = 2 * CV_PI * rng.uniform();
  const double gx = std::cos(gdir), gy = std::sin(gdir);
  for (int y = 0; y < H; ++y) {
    auto* row = img.ptr<cv::Vec3f>(y);
    for (int x = 0; x < W; ++x) {
      const double u = (x - W / 2.0) / (W / 2.0), v = (y - H / 2.0) / (W / 2.0);
      const double gain = 1 + rp.illumination * (0.7 * (gx * u + gy * v) - 0.5 * (u * u + v * v) + 0.25);
      row[x] *= static_cast<float>(gain);
    }
  }
  if (rp.blur > 0) cv::GaussianBlur(img, img, cv::Size(0, 0), rp.blur);
  if (rp.noise > 0)
    for (int y = 0; y < H; ++y) {
      auto* row = img.ptr<cv::Vec3f>(y);
      for (int x = 0; x < W; ++x)
        for (int c = 0; c < 3; ++c) row[x][c] += static_cast<float>(rp.noise * core::standard_normal(rng));
    }
  cv::Mat out;
  img.convertTo(out, CV_8UC3);
  return out;
}

namespace {

using nlohmann::json;

[[noreturn]] void bad(const std::string& src, const std::string& msg) { throw io::InputError(src, 0, msg); }

double number(const json& j, const char* key, double fallback, double lo, double hi, const std::string& src,
              const std::string& path) {
  if (!j.contains(key)) return fallback;
  const json& v = j.at(key);
  if (!v.is_number()) bad(src, fmt::format("{}.{}: expected a number", path, key));
  const double d = v.get<double>();
  if (!std::isfinite(d) || d < lo || d > hi) bad(src, fmt::format("{}.{}: {} is outside {}..{}", path, key, d, lo, hi));
  return d;
}

void only(const json& j, std::initializer_list<const char*> keys, const std::string& src, const std::string& path) {
  for (auto it = j.begin(); it != j.end(); ++it) {
    bool ok = false;
    for (const char* k : keys) ok = ok || it.key() == k;
    if (!ok) bad(src, fmt::format("{}: unknown key '{}'", path, it.key()));
  }
}

std::array<int, 3> colour(const json& j, const std::string& src, const std::string& path) {
  if (!j.is_array() || j.size() != 3) bad(src, fmt::format("{}: expected [b, g, r] with values 0..255", path));
  std::array<int, 3> c{};
  for (std::size_t i = 0; i < 3; ++i) {
    if (!j[i].is_number_integer() || j[i].get<int>() < 0 || j[i].get<int>() > 255)
      bad(src, fmt::format("{}: expected [b, g, r] with values 0..255", path));
    c[i] = j[i].get<int>();
  }
  return c;
}

/// A general pose: "rotation" (world to camera, 3 rows of 3) and
/// "centre_mm" [x, y, z], as graspack calibrate writes them.
Camera posed_camera(const json& c, const Intrinsics& k, const std::string& src, const std::string& path) {
  for (const char* key : {"height_mm", "x_mm", "y_mm", "yaw", "tilt"})
    if (c.contains(key)) bad(src, fmt::format("{}: give '{}' or 'rotation' and 'centre_mm', not both", path, key));
  if (!c.contains("rotation") || !c.contains("centre_mm")) bad(src, path + ": 'rotation' and 'centre_mm' go together");
  const json& r = c["rotation"];
  const json& t = c["centre_mm"];
  Eigen::Matrix3d R;
  bool ok = r.is_array() && r.size() == 3 && t.is_array() && t.size() == 3;
  for (std::size_t i = 0; ok && i < 3; ++i) {
    ok = r[i].is_array() && r[i].size() == 3 && t[i].is_number() && std::isfinite(t[i].get<double>());
    for (std::size_t j = 0; ok && j < 3; ++j) {
      ok = r[i][j].is_number() && std::isfinite(r[i][j].get<double>());
      if (ok) R(static_cast<int>(i), static_cast<int>(j)) = r[i][j].get<double>();
    }
  }
  if (!ok) bad(src, path + ": 'rotation' is 3 rows of 3 numbers, 'centre_mm' 3 numbers");
  if (!(R * R.transpose()).isApprox(Eigen::Matrix3d::Identity(), 1e-6) || !(R.determinant() > 0))
    bad(src, path + ".rotation: not a rotation (its rows must be orthonormal and right-handed)");
  const Eigen::Vector3d C(t[0].get<double>(), t[1].get<double>(), t[2].get<double>());
  if (!(C.z() > 0)) bad(src, path + ".centre_mm: the camera must be above the table (z > 0)");
  if (!(R.row(2).z() < 0)) bad(src, path + ".rotation: the camera must look down at the table");
  return Camera(k, R, C);
}

Camera camera_from_json(const json& c, const std::string& src, const std::string& path, int width, int height) {
  if (!c.is_object()) bad(src, path + ": expected an object");
  only(c, {"height_mm", "x_mm", "y_mm", "yaw", "tilt", "rotation", "centre_mm", "width", "height", "fx", "fy", "cx", "cy", "k1",
           "k2", "rms_px", "boards"}, src, path);
  Intrinsics k;
  k.width = static_cast<int>(number(c, "width", width, kMinImageSide, kMaxImageSide, src, path));
  k.height = static_cast<int>(number(c, "height", height, kMinImageSide, kMaxImageSide, src, path));
  k.fx = number(c, "fx", 600, 1, 1e5, src, path);
  k.fy = number(c, "fy", k.fx, 1, 1e5, src, path);
  k.cx = number(c, "cx", (k.width - 1) / 2.0, -1e4, 1e4, src, path);
  k.cy = number(c, "cy", (k.height - 1) / 2.0, -1e4, 1e4, src, path);
  k.k1 = number(c, "k1", 0, -1, 1, src, path);
  k.k2 = number(c, "k2", 0, -1, 1, src, path);
  if (c.contains("rotation") || c.contains("centre_mm")) return posed_camera(c, k, src, path);
  return Camera::looking_down(number(c, "height_mm", 500, 50, 5000, src, path), number(c, "x_mm", 0, -1e4, 1e4, src, path),
                              number(c, "y_mm", 0, -1e4, 1e4, src, path), number(c, "yaw", 0, -10, 10, src, path), k,
                              number(c, "tilt", 0, -1.3, 1.3, src, path));
}

}  // namespace

Camera parse_camera(const std::string& spec, int width, int height) {
  const bool inline_json = !spec.empty() && spec.front() == '{';
  const std::string src = inline_json ? "--camera" : spec;
  const std::string text = inline_json ? spec : io::TextFile::read(spec, std::size_t{1} << 20).text();
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {
    throw io::InputError(src, 0, fmt::format("malformed JSON: {}", e.what()));
  }
  if (!j.is_object()) bad(src, "a camera must be a JSON object");
  // A ground truth graspack render wrote, or a scene, carries its camera inside.
  if (j.contains("scene") && j["scene"].is_object()) j = json(j["scene"]);
  if (j.contains("objects")) {
    if (!j.contains("camera")) return camera_from_json(json::object(), src, "camera", width, height);
    return camera_from_json(j["camera"], src, "scene.camera", width, height);
  }
  return camera_from_json(j, src, "camera", width, height);
}

Scene parse_scene(const std::string& spec, std::uint64_t seed_if_missing) {
  const bool inline_json = !spec.empty() && spec.front() == '{';
  bool is_name = false;
  for (const auto& n : shape_names()) is_name = is_name || n == spec;
  Scene scene;
  scene.seed = seed_if_missing;
  if (is_name) {
    SceneObject o;
    o.spec.name = spec;
    scene.objects.push_back(o);
    return scene;
  }
  if (inline_json) return parse_scene_json(spec, "--scene", seed_if_missing);
  return parse_scene_json(io::TextFile::read(spec, std::size_t{1} << 20).text(), spec, seed_if_missing);
}

namespace {

json parse_json(const std::string& text, const std::string& src) {
  try {
    return json::parse(text);
  } catch (const json::parse_error& e) {
    long line = 1;
    for (std::size_t i = 0; i < std::min<std::size_t>(e.byte, text.size()); ++i) line += text[i] == '\n';
    throw io::InputError(src, line, fmt::format("malformed JSON: {}", e.what()));
  } catch (const json::exception& e) {  // e.g. a number too large for a double (found by fuzz_scene)
    throw io::InputError(src, 0, fmt::format("malformed JSON: {}", e.what()));
  }
}

std::string one_of(const json& j, const char* key, const std::string& fallback, const std::vector<std::string>& names,
                   const std::string& src, const std::string& path) {
  if (!j.contains(key)) return fallback;
  const json& v = j.at(key);
  for (const std::string& n : names)
    if (v.is_string() && v.get<std::string>() == n) return n;
  bad(src, fmt::format("{}.{}: expected one of {}", path, key, fmt::join(names, ", ")));
}

RenderParams render_of(const json& r, const std::string& src, RenderParams p) {
  if (!r.is_object()) bad(src, "scene.render: expected an object");
  only(r, {"noise", "blur", "illumination", "table_texture", "object_texture", "shadow", "shadow_strength",
           "shadow_offset_mm", "table_colour", "engine", "table"}, src, "scene.render");
  p.noise = number(r, "noise", p.noise, 0, 50, src, "scene.render");
  p.blur = number(r, "blur", p.blur, 0, 10, src, "scene.render");
  p.illumination = number(r, "illumination", p.illumination, 0, 0.6, src, "scene.render");
  p.table_texture = number(r, "table_texture", p.table_texture, 0, 40, src, "scene.render");
  p.object_texture = number(r, "object_texture", p.object_texture, 0, 40, src, "scene.render");
  p.shadow_strength = number(r, "shadow_strength", p.shadow_strength, 0, 0.5, src, "scene.render");
  p.shadow_offset_mm = number(r, "shadow_offset_mm", p.shadow_offset_mm, 0, 50, src, "scene.render");
  if (r.contains("shadow")) {
    if (!r["shadow"].is_boolean()) bad(src, "scene.render.shadow: expected true or false");
    p.shadow = r["shadow"].get<bool>();
  }
  if (r.contains("table_colour")) p.table_colour = colour(r["table_colour"], src, "scene.render.table_colour");
  p.engine = one_of(r, "engine", p.engine, render_engines(), src, "scene.render");
  p.table = one_of(r, "table", p.table, table_finishes(), src, "scene.render");
  return p;
}

// The user's own footprint: inline points, a polygon file or a silhouette image.
ShapeSpec own_footprint(const json& o, const std::string& src, const std::string& path) {
  ShapeSpec spec;
  const auto beside = [&src](const std::string& f) {
    const std::filesystem::path fp(f);
    if (fp.is_absolute() || src == "--scene" || !std::filesystem::is_regular_file(src)) return f;
    return (std::filesystem::path(src).parent_path() / fp).string();
  };
  const auto file_key = [&](const char* key) {
    if (!o[key].is_string()) bad(src, fmt::format("{}.{}: expected a file name", path, key));
    return beside(o[key].get<std::string>());
  };
  const int given = o.contains("points_mm") + o.contains("file") + o.contains("mask");
  if (given != 1) bad(src, path + ": a polygon needs exactly one of points_mm, file (polygon CSV or JSON) or mask (image)");
  if (o.contains("points_mm")) {
    nlohmann::json poly = {{"points_mm", o["points_mm"]}};
    if (o.contains("holes_mm")) poly["holes_mm"] = o["holes_mm"];
    spec = polygon_from_json(poly, src, path);
    spec.label = "polygon";
  } else if (o.contains("file")) {
    spec = polygon_from_file(file_key("file"));
  } else {
    spec = polygon_from_mask(file_key("mask"), number(o, "length_mm", 80, 0.001, 1000, src, path));
  }
  if (o.contains("holes_mm") && !o.contains("points_mm")) bad(src, path + ".holes_mm: only beside points_mm");
  if (o.contains("length_mm") && !o.contains("mask")) bad(src, path + ".length_mm: only beside mask");
  return spec;
}

SceneObject object_of(const json& o, const std::string& src, const std::string& path, std::size_t i) {
  if (!o.is_object()) bad(src, path + ": expected an object");
  only(o, {"shape", "x_mm", "y_mm", "theta", "width_mm", "height_mm", "radius_mm", "seed", "colour", "points_mm", "holes_mm",
           "file", "mask", "length_mm", "material", "thickness_mm", "square_mm"},
       src, path);
  if (!o.contains("shape") || !o["shape"].is_string()) bad(src, path + ".shape: expected a shape name");
  SceneObject so;
  so.spec.name = o["shape"].get<std::string>();
  if (so.spec.name == "polygon" || so.spec.name == "mask") {
    so.spec = own_footprint(o, src, path);
  } else {
    for (const char* k : {"points_mm", "holes_mm", "file", "mask", "length_mm"})
      if (o.contains(k)) bad(src, fmt::format("{}.{}: only for shape \"polygon\"", path, k));
  }
  so.x_mm = number(o, "x_mm", 0, -1e4, 1e4, src, path);
  so.y_mm = number(o, "y_mm", 0, -1e4, 1e4, src, path);
  so.theta = number(o, "theta", 0, -100, 100, src, path);
  so.spec.width_mm = number(o, "width_mm", 0, 0, 1000, src, path);
  so.spec.height_mm = number(o, "height_mm", 0, 0, 1000, src, path);
  so.spec.radius_mm = number(o, "radius_mm", 0, 0, 1000, src, path);
  if (o.contains("width_mm") && so.spec.width_mm <= 0) bad(src, path + ".width_mm: must be positive");
  if (o.contains("height_mm") && so.spec.height_mm <= 0) bad(src, path + ".height_mm: must be positive");
  if (o.contains("radius_mm") && so.spec.radius_mm <= 0) bad(src, path + ".radius_mm: must be positive");
  // Any 64-bit seed written as an integer (a tidy-up's tables use them all);
  // a seed written as a float only where doubles hold integers exactly.
  so.spec.seed = o.contains("seed") && o["seed"].is_number_unsigned()
                     ? o["seed"].get<std::uint64_t>()
                     : static_cast<std::uint64_t>(number(o, "seed", static_cast<double>(i), 0, 1e15, src, path));
  std::vector<std::string> materials = material_names();
  materials.push_back("chessboard");
  so.material = one_of(o, "material", so.material, materials, src, path);
  so.square_mm = number(o, "square_mm", so.square_mm, 1, 200, src, path);
  if (o.contains("square_mm") && so.material != "chessboard") bad(src, path + ".square_mm: only for material \"chessboard\"");
  so.thickness_mm = number(o, "thickness_mm", so.thickness_mm, 0.1, 500, src, path);
  if (o.contains("colour")) {
    so.colour = colour(o["colour"], src, path + ".colour");
    so.has_colour = true;
  }
  try {
    make_shape(so.spec);
  } catch (const std::invalid_argument& e) {
    bad(src, path + ": " + e.what());
  }
  return so;
}

}  // namespace

Scene parse_scene_json(const std::string& text, const std::string& src, std::uint64_t seed_if_missing) {
  Scene scene;
  scene.seed = seed_if_missing;
  json j = parse_json(text, src);
  if (!j.is_object()) bad(src, "a scene must be a JSON object");
  // A ground-truth file that `graspack render` wrote reads back as the scene
  // it describes: it carries that scene's spec under "scene".
  if (j.contains("top_object")) {
    only(j, {"seed", "camera", "render", "objects", "top_object", "scene"}, src, "ground truth");
    if (!j.contains("scene") || !j["scene"].is_object())
      bad(src, "ground truth without its 'scene' spec (written by an older graspack): render it again");
    j = json(j["scene"]);
  }
  only(j, {"seed", "camera", "render", "objects"}, src, "scene");
  if (j.contains("seed")) {
    if (!j["seed"].is_number_unsigned()) bad(src, "scene.seed: expected a non-negative integer");
    scene.seed = j["seed"].get<std::uint64_t>();
  }
  if (j.contains("camera")) scene.camera = camera_from_json(j["camera"], src, "scene.camera", 640, 480);
  if (j.contains("render")) scene.render = render_of(j["render"], src, scene.render);
  if (!j.contains("objects") || !j["objects"].is_array() || j["objects"].empty())
    bad(src, "scene.objects: expected a non-empty array of objects");
  if (j["objects"].size() > 200) bad(src, "scene.objects: more than 200 objects");
  for (std::size_t i = 0; i < j["objects"].size(); ++i)
    scene.objects.push_back(object_of(j["objects"][i], src, fmt::format("scene.objects[{}]", i), i));
  check_scene_in_view(scene, src);
  return scene;
}

void check_scene_in_view(const Scene& scene, const std::string& source) {
  const auto truth = ground_truth(scene);
  const Intrinsics& k = scene.camera.intrinsics();
  for (std::size_t i = 0; i < truth.size(); ++i)
    for (const auto& p : truth[i].parts)
      for (const auto& v : p) {
        const Eigen::Vector2d px = scene.camera.table_to_pixel(v);
        if (!(px.x() >= 1 && px.y() >= 1 && px.x() <= k.width - 2 && px.y() <= k.height - 2))
          throw io::InputError(source, 0,
                               fmt::format("scene.objects[{}] ({} at x={} mm, y={} mm) is off the table: part of it "
                                           "lies outside the camera image",
                                           i, truth[i].name, truth[i].x_mm, truth[i].y_mm));
      }
}

namespace {
nlohmann::ordered_json polygon_json(const Polygon2& p) {
  nlohmann::ordered_json a = nlohmann::ordered_json::array();
  for (const auto& v : p) a.push_back({v.x(), v.y()});
  return a;
}
nlohmann::ordered_json polygons_json(const std::vector<Polygon2>& ps) {
  nlohmann::ordered_json a = nlohmann::ordered_json::array();
  for (const auto& p : ps) a.push_back(polygon_json(p));
  return a;
}
nlohmann::ordered_json spec_json(const Scene& scene) {
  const Intrinsics& k = scene.camera.intrinsics();
  const RenderParams& r = scene.render;
  nlohmann::ordered_json spec;
  spec["seed"] = scene.seed;
  const Eigen::Matrix3d& R = scene.camera.rotation();
  spec["camera"] = {{"height_mm", scene.camera.centre().z()}, {"x_mm", scene.camera.centre().x()},
                    {"y_mm", scene.camera.centre().y()},     {"yaw", std::atan2(R(0, 1), R(0, 0))},
                    {"width", k.width},                       {"height", k.height},
                    {"fx", k.fx},                             {"fy", k.fy},
                    {"cx", k.cx},                             {"cy", k.cy},
                    {"k1", k.k1},                             {"k2", k.k2}};
  if (scene.camera.tilt() != 0) spec["camera"]["tilt"] = scene.camera.tilt();
  const Camera same = Camera::looking_down(scene.camera.centre().z(), scene.camera.centre().x(), scene.camera.centre().y(),
                                           std::atan2(R(0, 1), R(0, 0)), k, scene.camera.tilt());
  if (!same.rotation().isApprox(R, 1e-12)) {  // a general pose (a calibrated camera): rotation and centre
    for (const char* key : {"height_mm", "x_mm", "y_mm", "yaw", "tilt"}) spec["camera"].erase(key);
    nlohmann::ordered_json rows = nlohmann::ordered_json::array();
    for (int i = 0; i < 3; ++i) rows.push_back({R(i, 0), R(i, 1), R(i, 2)});
    spec["camera"]["rotation"] = rows;
    spec["camera"]["centre_mm"] = {scene.camera.centre().x(), scene.camera.centre().y(), scene.camera.centre().z()};
  }
  spec["render"] = {{"noise", r.noise}, {"blur", r.blur}, {"illumination", r.illumination},
                    {"table_texture", r.table_texture}, {"object_texture", r.object_texture}, {"shadow", r.shadow},
                    {"shadow_strength", r.shadow_strength}, {"shadow_offset_mm", r.shadow_offset_mm},
                    {"table_colour", r.table_colour}};
  if (r.engine != "synthetic") {  // written only when used, so older scene files keep their bytes
    spec["render"]["engine"] = r.engine;
    spec["render"]["table"] = r.table;
  }
  nlohmann::ordered_json sobjs = nlohmann::ordered_json::array();
  for (const SceneObject& so : scene.objects) {
    nlohmann::ordered_json o;
    o["shape"] = so.spec.name;
    o["x_mm"] = so.x_mm;
    o["y_mm"] = so.y_mm;
    o["theta"] = so.theta;
    if (so.spec.width_mm > 0) o["width_mm"] = so.spec.width_mm;
    if (so.spec.height_mm > 0) o["height_mm"] = so.spec.height_mm;
    if (so.spec.radius_mm > 0) o["radius_mm"] = so.spec.radius_mm;
    if (so.spec.name == "polygon") {  // the outline itself, so the spec reads back without its files
      o["shape"] = "polygon";
      o["points_mm"] = polygon_json(so.spec.outline.front());
      if (!so.spec.outline_holes.empty()) o["holes_mm"] = polygons_json(so.spec.outline_holes);
    }
    o["seed"] = so.spec.seed;
    if (so.has_colour) o["colour"] = so.colour;
    if (so.material != "matte") o["material"] = so.material;
    if (so.thickness_mm != 20) o["thickness_mm"] = so.thickness_mm;
    if (so.material == "chessboard") o["square_mm"] = so.square_mm;
    sobjs.push_back(o);
  }
  spec["objects"] = sobjs;
  return spec;
}
}  // namespace

std::string scene_truth_json(const Scene& scene) {
  nlohmann::ordered_json j;
  j["seed"] = scene.seed;
  const Intrinsics& k = scene.camera.intrinsics();
  j["camera"] = {{"width", k.width}, {"height", k.height}, {"fx", k.fx}, {"fy", k.fy}, {"cx", k.cx}, {"cy", k.cy},
                 {"k1", k.k1}, {"k2", k.k2},
                 {"centre_mm", {scene.camera.centre().x(), scene.camera.centre().y(), scene.camera.centre().z()}},
                 {"mm_per_pixel", scene.camera.mm_per_pixel()}};
  const nlohmann::ordered_json spec = spec_json(scene);
  j["render"] = spec["render"];
  nlohmann::ordered_json objs = nlohmann::ordered_json::array();
  for (const TruthObject& t : ground_truth(scene)) {
    nlohmann::ordered_json o;
    o["shape"] = t.name;
    o["pose"] = {{"x_mm", t.x_mm}, {"y_mm", t.y_mm}, {"theta", t.theta}};
    o["straight_sides"] = t.straight_sides;
    o["min_box"] = {{"cx_mm", t.box_cx}, {"cy_mm", t.box_cy}, {"w_mm", t.box_w}, {"h_mm", t.box_h}, {"angle", t.box_angle}};
    o["footprint_mm"] = polygons_json(t.parts);
    if (!t.holes.empty()) o["holes_mm"] = polygons_json(t.holes);
    objs.push_back(o);
  }
  j["objects"] = objs;
  j["top_object"] = scene.objects.empty() ? -1 : static_cast<int>(scene.objects.size()) - 1;
  // The spec the scene was made from, so the file reads back as a scene (--scene truth.json).
  j["scene"] = spec;
  return j.dump(1) + "\n";
}

std::string scene_spec_json(const Scene& scene) { return spec_json(scene).dump(1) + "\n"; }

ModellerParams modeller_params_for(const Scene& scene) {
  ModellerParams p;
  p.estimate_heights = scene.render.engine != "synthetic";
  return p;
}

}  // namespace graspack::vision
