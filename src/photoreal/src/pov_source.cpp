// The POV-Ray scene of a vision::Scene. World (table) coordinates are
// right-handed with z up; POV-Ray's are left-handed with y up, so a world
// point (x, y, z) is POV-Ray's <x, z, y> (the swap is the change of hand).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <opencv2/core/types.hpp>
#include <string>

#include "canvas.hpp"
#include "graspack/core/prng.hpp"
#include "graspack/photoreal/photoreal.hpp"
#include "graspack/vision/shapes.hpp"

namespace graspack::photoreal {
namespace {

using vision::Polygon2;

std::string pov(const Eigen::Vector3d& w) { return fmt::format("<{:.6f}, {:.6f}, {:.6f}>", w.x(), w.z(), w.y()); }

/// sRGB of an 8-bit BGR colour, as POV-Ray's srgb keyword takes it.
std::string srgb(const std::array<int, 3>& bgr) {
  return fmt::format("srgb <{:.4f}, {:.4f}, {:.4f}>", bgr[2] / 255.0, bgr[1] / 255.0, bgr[0] / 255.0);
}

/// The camera as POV-Ray's direction, right and up vectors: the image plane
/// at unit distance spans the canvas's pixels at the camera's focal lengths.
std::string camera_block(const vision::Camera& cam, const Canvas& canvas) {
  const Eigen::Matrix3d& R = cam.rotation();  // rows: the camera's x, y, z axes in the world
  const vision::Intrinsics& k = cam.intrinsics();
  const Eigen::Vector3d right = R.row(0).transpose() * (canvas.width / k.fx);
  const Eigen::Vector3d up = -R.row(1).transpose() * (canvas.height / k.fy);
  return fmt::format("camera {{ perspective location {} direction {} right {} up {} }}\n", pov(cam.centre()),
                     pov(R.row(2).transpose()), pov(right), pov(up));
}

/// One key light with soft shadows (an area light 250 mm across, up and to
/// the side) and a weak fill from the other side, both fading with distance
/// like real lamps; a sky of a dim room for the metal to reflect.
std::string lights_block(std::uint64_t seed) {
  core::SplitMix64 rng(core::mix_seed(seed, 0x119a7));
  const double a = 2 * M_PI * rng.uniform();
  const Eigen::Vector3d key(350 * std::cos(a), 350 * std::sin(a), 900), fill(-250 * std::cos(a), -250 * std::sin(a), 700);
  return fmt::format(
      "light_source {{ {} color rgb 1.0 area_light <250, 0, 0>, <0, 0, 250>, 9, 9 adaptive 1 circular orient\n"
      "  fade_distance 900 fade_power 2 }}\n"
      "light_source {{ {} color rgb 0.3 shadowless fade_distance 800 fade_power 2 }}\n"
      "sky_sphere {{ pigment {{ gradient y color_map {{ [0 rgb 0.55] [0.3 rgb 0.35] [0.8 rgb 0.7] [1 rgb 0.5] }} }} }}\n",
      pov(key), pov(fill));
}

std::string table_texture(const vision::Scene& scene, core::SplitMix64& rng) {
  const std::string& t = scene.render.table;
  const std::string place = fmt::format("rotate <0, {:.3f}, 0> translate <{:.3f}, 0, {:.3f}>", 360 * rng.uniform(),
                                        400 * rng.uniform(), 400 * rng.uniform());
  const std::string matte = "finish { ambient 0 diffuse 0.8 specular 0.05 roughness 0.05 }";
  if (t == "wood")
    return fmt::format("pigment {{ wood turbulence 0.12 color_map {{ [0 srgb <0.78, 0.60, 0.42>] [0.6 srgb <0.70, 0.52, 0.35>] "
                       "[1 srgb <0.58, 0.41, 0.26>] }} scale <14, 14, 60> rotate <0, 90, 0> {} }} {}",
                       place, matte);
  if (t == "granite")
    return fmt::format("pigment {{ granite color_map {{ [0 srgb 0.42] [0.45 srgb 0.58] [0.7 srgb 0.66] [1 srgb 0.8] }} scale 40 {} }} {}",
                       place, matte);
  std::array<int, 3> c = {163, 168, 168};  // grey: a light grey board
  if (t == "low_contrast" && !scene.objects.empty()) {
    const vision::SceneObject& o = scene.objects.front();
    const std::array<int, 3> own = o.has_colour ? o.colour : vision::make_shape(o.spec).colour;
    const int grey = (own[0] + own[1] + own[2]) / 3;
    for (std::size_t i = 0; i < 3; ++i) c[i] = (own[i] + grey) / 2;
  }
  return fmt::format("pigment {{ {} }} normal {{ granite 0.04 scale 12 {} }} {}", srgb(c), place, matte);
}

/// Black and white squares from the corner of the footprint's box, turned
/// and moved with the object (POV-Ray turns about its y axis the other way).
std::string chessboard_texture(const vision::SceneObject& o) {
  double x0 = 1e18, y0 = 1e18;
  for (const auto& p : vision::make_shape(o.spec).parts)
    for (const auto& v : p) x0 = std::min(x0, v.x()), y0 = std::min(y0, v.y());
  return fmt::format("pigment {{ checker color rgb 0.02 color rgb 0.85 scale {:.4f} translate <{:.4f}, 0, {:.4f}> "
                     "rotate <0, {:.6f}, 0> translate <{:.4f}, 0, {:.4f}> }} finish {{ ambient 0 diffuse 0.85 }}",
                     o.square_mm, x0, y0, -o.theta * 180 / M_PI, o.x_mm, o.y_mm);
}

std::string material_texture(const vision::SceneObject& o, const std::array<int, 3>& colour, core::SplitMix64& rng) {
  if (o.material == "chessboard") return chessboard_texture(o);
  if (o.material == "metal")
    return "pigment { srgb <0.78, 0.78, 0.80> } normal { bumps 0.04 scale <30, 0.2, 0.2> } "
           "finish { ambient 0 diffuse 0.12 specular 0.9 roughness 0.004 metallic brilliance 3 reflection { 0.55 metallic } }";
  if (o.material == "wood")
    return fmt::format("pigment {{ wood turbulence 0.08 color_map {{ [0 srgb <0.82, 0.62, 0.40>] [0.7 srgb <0.68, 0.47, 0.28>] "
                       "[1 srgb <0.52, 0.34, 0.19>] }} scale <5, 5, 40> rotate <0, {:.3f}, 0> }} "
                       "finish {{ ambient 0 diffuse 0.75 specular 0.1 roughness 0.05 }}",
                       360 * rng.uniform());
  if (o.material == "paper")
    return "pigment { srgb <0.94, 0.93, 0.90> } normal { bumps 0.05 scale 0.4 } finish { ambient 0 diffuse 0.9 }";
  return fmt::format("pigment {{ {} }} finish {{ ambient 0 diffuse 0.8 specular 0.12 roughness 0.03 }}", srgb(colour));
}

/// A footprint polygon extruded from `z0` to `z1` (POV-Ray sweeps prisms
/// along its y axis, the world's z, over the points' x and world y).
std::string prism(const Polygon2& p, double z0, double z1) {
  std::string s = fmt::format("prism {{ linear_sweep linear_spline {:.4f}, {:.4f}, {}", z0, z1, p.size() + 1);
  for (std::size_t i = 0; i <= p.size(); ++i) s += fmt::format(", <{:.4f}, {:.4f}>", p[i % p.size()].x(), p[i % p.size()].y());
  return s + " }\n";
}

/// Where each object rests: on the table, or on the highest earlier object
/// whose box its own box overlaps (the synthetic scenes' later objects lie
/// on top of earlier ones).
std::vector<double> base_heights(const vision::Scene& scene, const std::vector<vision::TruthObject>& truth) {
  std::vector<cv::Rect2d> boxes;
  for (const auto& t : truth) {
    double x0 = 1e18, y0 = 1e18, x1 = -1e18, y1 = -1e18;
    for (const auto& p : t.parts)
      for (const auto& v : p) {
        x0 = std::min(x0, v.x()), y0 = std::min(y0, v.y()), x1 = std::max(x1, v.x()), y1 = std::max(y1, v.y());
      }
    boxes.emplace_back(x0, y0, x1 - x0, y1 - y0);
  }
  std::vector<double> base(truth.size(), 0.0);
  for (std::size_t i = 0; i < truth.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if ((boxes[i] & boxes[j]).area() > 0) base[i] = std::max(base[i], base[j] + scene.objects[j].thickness_mm);
  return base;
}

std::string object_block(const vision::SceneObject& o, const vision::TruthObject& t, double base, core::SplitMix64& rng) {
  const double top = base + o.thickness_mm;
  std::string solid = "union {\n";
  for (const auto& p : t.parts) solid += prism(p, base, top);
  solid += "}\n";
  if (!t.holes.empty()) {
    std::string cut = "difference {\n" + solid;
    for (const auto& h : t.holes) cut += prism(h, base - 1, top + 1);
    solid = cut + "}\n";
  }
  const std::array<int, 3> colour = o.has_colour ? o.colour : vision::make_shape(o.spec).colour;
  // The object's own block: its texture follows it (wood's grain, say).
  solid.insert(solid.size() - 2, "texture { " + material_texture(o, colour, rng) + " }\n");
  return solid;
}

}  // namespace

std::string pov_source(const vision::Scene& scene) {
  const Canvas canvas = canvas_of(scene.camera);
  core::SplitMix64 rng(core::mix_seed(scene.seed, 0x90f));
  std::string s = "#version 3.7;\nglobal_settings { assumed_gamma 1.0 max_trace_level 6 }\n";
  s += camera_block(scene.camera, canvas);
  s += lights_block(scene.seed);
  // The table, 2 m by 2 m and 30 mm thick, top at z = 0, on a dark floor 750 mm below.
  s += "box { <-1000, -30, -1000>, <1000, 0, 1000> texture { " + table_texture(scene, rng) + " } }\n";
  s += "plane { y, -750 pigment { srgb <0.25, 0.24, 0.22> } finish { ambient 0 diffuse 0.6 } }\n";
  const std::vector<vision::TruthObject> truth = vision::ground_truth(scene);
  const std::vector<double> base = base_heights(scene, truth);
  for (std::size_t i = 0; i < truth.size(); ++i) s += object_block(scene.objects[i], truth[i], base[i], rng);
  return s;
}

}  // namespace graspack::photoreal
