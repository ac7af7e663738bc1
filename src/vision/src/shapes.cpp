#include "graspack/vision/shapes.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "graspack/core/prng.hpp"

namespace graspack::vision {
namespace {
constexpr double kPi = std::numbers::pi;

Polygon2 ellipse(double cx, double cy, double a, double b, int n = 240) {
  Polygon2 p;
  for (int i = 0; i < n; ++i) {
    const double t = 2 * kPi * i / n;
    p.emplace_back(cx + a * std::cos(t), cy + b * std::sin(t));
  }
  return p;
}

Polygon2 rounded_rect(double w, double h, double r, int per_corner = 24) {
  r = std::min({r, w / 2, h / 2});
  if (r <= 0) return {{-w / 2, -h / 2}, {w / 2, -h / 2}, {w / 2, h / 2}, {-w / 2, h / 2}};
  Polygon2 p;
  const double cx[4] = {w / 2 - r, -w / 2 + r, -w / 2 + r, w / 2 - r};
  const double cy[4] = {h / 2 - r, h / 2 - r, -h / 2 + r, -h / 2 + r};
  for (int c = 0; c < 4; ++c)
    for (int i = 0; i <= per_corner; ++i) {
      const double t = kPi / 2 * (c + static_cast<double>(i) / per_corner);
      p.emplace_back(cx[c] + r * std::cos(t), cy[c] + r * std::sin(t));
    }
  // Rotate the start so the polygon begins on a straight side (cosmetic).
  return p;
}

double pick(double given, double fallback) { return given > 0 ? given : fallback; }
}  // namespace

const std::vector<std::string>& shape_names() {
  static const std::vector<std::string> names = {
      "rattle", "salt_shaker", "pepper_shaker", "remote_control", "music_player", "box",
      "rectangle", "rounded_rectangle", "ellipse", "l_shape", "convex_polygon", "nonconvex_polygon"};
  return names;
}

const std::vector<std::string>& paper_objects() {
  static const std::vector<std::string> names = {"rattle", "salt_shaker", "pepper_shaker", "remote_control",
                                                 "music_player", "box"};
  return names;
}

Polygon2 place(const Polygon2& p, double x, double y, double theta) {
  const double c = std::cos(theta), s = std::sin(theta);
  Polygon2 out;
  out.reserve(p.size());
  for (const auto& v : p) out.emplace_back(x + c * v.x() - s * v.y(), y + s * v.x() + c * v.y());
  return out;
}

Shape make_shape(const ShapeSpec& spec) {
  for (double v : {spec.width_mm, spec.height_mm, spec.radius_mm})
    if (!std::isfinite(v) || v < 0 || v > 1000)
      throw std::invalid_argument(fmt::format("shape '{}': sizes must be numbers in 0..1000 mm (0 = default)", spec.name));
  Shape s;
  s.name = spec.name;
  const std::string& n = spec.name;
  if (n == "rattle") {
    // A disc with a handle; neither has a straight edge (paper, Figure 5a).
    const double r = pick(spec.radius_mm, 30);
    s.parts = {ellipse(0, 0, r, r), ellipse(r + 0.9 * r, 0, 1.25 * r, 0.3 * r)};
    s.straight_sides = false;
    s.colour = {60, 200, 235};
  } else if (n == "salt_shaker") {
    const double r = pick(spec.radius_mm, 21);
    s.parts = {ellipse(0, 0, r, r)};
    s.straight_sides = false;
    s.colour = {235, 235, 232};
  } else if (n == "pepper_shaker") {
    s.parts = {rounded_rect(pick(spec.width_mm, 40), pick(spec.height_mm, 40), pick(spec.radius_mm, 8))};
    s.colour = {40, 38, 36};
  } else if (n == "remote_control") {
    s.parts = {rounded_rect(pick(spec.width_mm, 170), pick(spec.height_mm, 48), pick(spec.radius_mm, 6))};
    s.colour = {120, 60, 40};
  } else if (n == "music_player") {
    s.parts = {rounded_rect(pick(spec.width_mm, 95), pick(spec.height_mm, 58), pick(spec.radius_mm, 5))};
    s.colour = {32, 30, 30};
  } else if (n == "box") {
    s.parts = {rounded_rect(pick(spec.width_mm, 90), pick(spec.height_mm, 60), 0)};
    s.colour = {70, 125, 180};
  } else if (n == "rectangle") {
    s.parts = {rounded_rect(pick(spec.width_mm, 80), pick(spec.height_mm, 50), 0)};
    s.colour = {50, 50, 200};
  } else if (n == "rounded_rectangle") {
    s.parts = {rounded_rect(pick(spec.width_mm, 80), pick(spec.height_mm, 50), pick(spec.radius_mm, 10))};
    s.colour = {200, 90, 40};
  } else if (n == "ellipse") {
    s.parts = {ellipse(0, 0, pick(spec.width_mm, 90) / 2, pick(spec.height_mm, 56) / 2)};
    s.straight_sides = false;
    s.colour = {30, 140, 240};
  } else if (n == "l_shape") {
    const double w = pick(spec.width_mm, 80), h = pick(spec.height_mm, 60), t = pick(spec.radius_mm, 25);
    if (t >= w || t >= h) throw std::invalid_argument("l_shape: the arm thickness (radius_mm) must be below width and height");
    s.parts = {{{-w / 2, -h / 2}, {w / 2, -h / 2}, {w / 2, -h / 2 + t}, {-w / 2 + t, -h / 2 + t}, {-w / 2 + t, h / 2}, {-w / 2, h / 2}}};
    s.colour = {150, 60, 130};
  } else if (n == "convex_polygon" || n == "nonconvex_polygon") {
    core::SplitMix64 rng(core::mix_seed(spec.seed, core::fnv1a64(n)));
    const bool convex = n == "convex_polygon";
    const int k = convex ? 5 + static_cast<int>(rng.below(5)) : 10 + 2 * static_cast<int>(rng.below(3));
    const double a = pick(spec.width_mm, 80) / 2, b = pick(spec.height_mm, 60) / 2;
    // Convex: points on an ellipse at sorted random angles (each gap < pi).
    // Non-convex: a star whose inner radii dip to 45-70 % of the outer ones.
    std::vector<double> angles;
    for (int i = 0; i < k; ++i) angles.push_back((i + (convex ? 0.8 * rng.uniform() : 0.5)) * 2 * kPi / k);
    Polygon2 p;
    for (int i = 0; i < k; ++i) {
      const double f = convex || i % 2 == 0 ? 1.0 : 0.45 + 0.25 * rng.uniform();
      p.emplace_back(f * a * std::cos(angles[static_cast<std::size_t>(i)]), f * b * std::sin(angles[static_cast<std::size_t>(i)]));
    }
    s.parts = {p};
    s.colour = convex ? std::array<int, 3>{40, 170, 60} : std::array<int, 3>{180, 40, 160};
  } else {
    std::string known;
    for (const auto& x : shape_names()) known += (known.empty() ? "" : ", ") + x;
    throw std::invalid_argument(fmt::format("unknown shape '{}' (known: {})", n, known));
  }
  return s;
}

}  // namespace graspack::vision
