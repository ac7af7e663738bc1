#include "graspack/vision/shapes.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "families.hpp"
#include "graspack/core/prng.hpp"
#include "outline_geometry.hpp"

namespace graspack::vision {
namespace {
constexpr double kPi = std::numbers::pi;
using detail::ellipse;
using detail::rounded_rect;

double pick(double given, double fallback) { return given > 0 ? given : fallback; }

}  // namespace

const std::vector<std::string>& shape_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n = {"rattle",    "salt_shaker", "pepper_shaker",     "remote_control", "music_player",
                                  "box",       "rectangle",   "rounded_rectangle", "ellipse",        "l_shape"};
    for (const auto& f : shape_families()) n.push_back(f);
    return n;
  }();
  return names;
}

const std::vector<std::string>& shape_families() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n = {"convex_polygon", "nonconvex_polygon"};
    for (const auto& f : detail::seeded_families()) n.push_back(f);
    return n;
  }();
  return names;
}

const std::vector<std::string>& paper_objects() {
  static const std::vector<std::string> names = {"rattle", "salt_shaker", "pepper_shaker", "remote_control",
                                                 "music_player", "box"};
  return names;
}

std::string polygon_problem(const Polygon2& in) {
  Polygon2 p;
  for (const auto& v : in) {
    if (!std::isfinite(v.x()) || !std::isfinite(v.y())) return "a coordinate is not a finite number";
    if (p.empty() || v != p.back()) p.push_back(v);
  }
  while (p.size() > 1 && p.front() == p.back()) p.pop_back();
  const std::size_t n = p.size();
  if (n < 3) return fmt::format("{} distinct points; a polygon needs at least 3", n);
  double area2 = 0, scale = 0;
  for (std::size_t i = 0; i < n; ++i) {
    area2 += p[i].x() * p[(i + 1) % n].y() - p[(i + 1) % n].x() * p[i].y();
    scale = std::max(scale, p[i].cwiseAbs().maxCoeff());
  }
  if (std::fabs(area2) <= 1e-12 * std::max(1.0, scale * scale)) return "the polygon has no area";
  const auto orient = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
    const double d = (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
    return (d > 0) - (d < 0);
  };
  const auto on = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
    return std::min(a.x(), b.x()) <= c.x() && c.x() <= std::max(a.x(), b.x()) && std::min(a.y(), b.y()) <= c.y() &&
           c.y() <= std::max(a.y(), b.y());
  };
  for (std::size_t i = 0; i < n; ++i) {
    const auto &a = p[i], &b = p[(i + 1) % n];
    for (std::size_t j = i + 1; j < n; ++j) {
      const bool adjacent = j == i + 1 || (i == 0 && j == n - 1);
      const auto &c = p[j], &d = p[(j + 1) % n];
      const int o1 = orient(a, b, c), o2 = orient(a, b, d), o3 = orient(c, d, a), o4 = orient(c, d, b);
      if (adjacent) {
        // Neighbours share a vertex; they must not fold back over each other.
        const bool wrap = j != i + 1;
        const auto& shared = wrap ? a : b;
        const auto& x = wrap ? b : a;
        const auto& y = wrap ? c : d;
        if (orient(x, shared, y) == 0 && (x - shared).dot(y - shared) > 0)
          return fmt::format("edges {} and {} fold back over each other", i + 1, j + 1);
        continue;
      }
      const bool cross = (o1 * o2 < 0 && o3 * o4 < 0) || (o1 == 0 && on(a, b, c)) || (o2 == 0 && on(a, b, d)) ||
                         (o3 == 0 && on(c, d, a)) || (o4 == 0 && on(c, d, b));
      if (cross) return fmt::format("edges {} and {} cross (the outline intersects itself)", i + 1, j + 1);
    }
  }
  return {};
}

namespace {
bool strictly_inside(const Polygon2& poly, const Eigen::Vector2d& q) {
  bool in = false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const auto &a = poly[i], &b = poly[j];
    if ((a.y() > q.y()) != (b.y() > q.y()) && q.x() < (b.x() - a.x()) * (q.y() - a.y()) / (b.y() - a.y()) + a.x()) in = !in;
  }
  return in;
}

bool segments_meet(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c, const Eigen::Vector2d& d) {
  const auto orient = [](const Eigen::Vector2d& p, const Eigen::Vector2d& q, const Eigen::Vector2d& r) {
    const double v = (q.x() - p.x()) * (r.y() - p.y()) - (q.y() - p.y()) * (r.x() - p.x());
    return (v > 0) - (v < 0);
  };
  const int o1 = orient(a, b, c), o2 = orient(a, b, d), o3 = orient(c, d, a), o4 = orient(c, d, b);
  return o1 * o2 <= 0 && o3 * o4 <= 0 && !(o1 == 0 && o2 == 0 && o3 == 0 && o4 == 0 &&
                                           (std::max(a.x(), b.x()) < std::min(c.x(), d.x()) ||
                                            std::max(c.x(), d.x()) < std::min(a.x(), b.x()) ||
                                            std::max(a.y(), b.y()) < std::min(c.y(), d.y()) ||
                                            std::max(c.y(), d.y()) < std::min(a.y(), b.y())));
}
}  // namespace

std::string hole_problem(const std::vector<Polygon2>& outline, const Polygon2& hole) {
  for (const Polygon2& part : outline) {
    if (!std::all_of(hole.begin(), hole.end(), [&](const auto& v) { return strictly_inside(part, v); })) continue;
    bool touches = false;
    for (std::size_t i = 0; i < hole.size() && !touches; ++i)
      for (std::size_t j = 0; j < part.size() && !touches; ++j)
        touches = segments_meet(hole[i], hole[(i + 1) % hole.size()], part[j], part[(j + 1) % part.size()]);
    if (!touches) return {};
  }
  return "does not lie inside the outline (a hole must be strictly inside one outline polygon)";
}

Polygon2 place(const Polygon2& p, double x, double y, double theta) {
  const double c = std::cos(theta), s = std::sin(theta);
  Polygon2 out;
  out.reserve(p.size());
  for (const auto& v : p) out.emplace_back(x + c * v.x() - s * v.y(), y + s * v.x() + c * v.y());
  return out;
}

Shape make_shape(const std::string& name) {
  ShapeSpec spec;
  spec.name = name;
  return make_shape(spec);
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
  } else if (n == "polygon") {
    if (spec.outline.empty()) throw std::invalid_argument("shape 'polygon': no outline given (points_mm, file or mask)");
    s.parts = spec.outline;
    s.holes = spec.outline_holes;
    if (!spec.label.empty()) s.name = spec.label;
    s.colour = {60, 90, 200};
  } else if (detail::make_family(n, spec.seed, spec.width_mm, s)) {
  } else {
    std::string known;
    for (const auto& x : shape_names()) known += (known.empty() ? "" : ", ") + x;
    throw std::invalid_argument(fmt::format("unknown shape '{}' (known: {})", n, known));
  }
  return s;
}

}  // namespace graspack::vision
