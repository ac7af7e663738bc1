#include "graspack/vision/shapes.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "graspack/core/prng.hpp"
#include "graspack/vision/modeller.hpp"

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

Polygon2 scaled(const Polygon2& p, double sx, double sy, double dx = 0, double dy = 0) {
  Polygon2 out;
  for (const auto& v : p) out.emplace_back(sx * v.x() + dx, sy * v.y() + dy);
  return out;
}

/// Centres the shape on its minimum-area box and scales it uniformly so the
/// longer side of that box is `length` mm.
void normalise(Shape& s, double length) {
  std::vector<cv::Point2f> pts;
  for (const auto& p : s.parts)
    for (const auto& v : p) pts.emplace_back(static_cast<float>(v.x()), static_cast<float>(v.y()));
  const Box b = min_area_box(pts);
  const double k = length / b.w;
  for (auto* set : {&s.parts, &s.holes})
    for (auto& p : *set) p = scaled(p, k, k, -k * b.cx, -k * b.cy);
}

// Draws of one family's member, in a fixed order (the seed picks the member).
struct Draws {
  core::SplitMix64& rng;
  double U(double a, double b) { return a + (b - a) * rng.uniform(); }
  int count(int lo, int hi) { return lo + static_cast<int>(rng.below(static_cast<std::uint64_t>(hi - lo + 1))); }
};

void make_star(Draws& d, Shape& s) {
  // Alternating outer and inner radii at jittered angles (star-shaped, so simple).
  const int k = d.count(4, 8);
  const double inner = d.U(0.35, 0.7), squash = d.U(0.6, 1.0), turn = d.U(0, kPi);
  Polygon2 p;
  for (int i = 0; i < 2 * k; ++i) {
    const double t = turn + (i + d.U(-0.2, 0.2)) * kPi / k;
    const double r = (i % 2 == 0 ? 1.0 : inner) * d.U(0.9, 1.1);
    p.emplace_back(r * std::cos(t), squash * r * std::sin(t));
  }
  s.parts = {p};
  s.colour = {40, 190, 230};
}

void make_crown(Draws& d, Shape& s) {
  // A band with 3-6 pointed teeth on its upper side.
  const int k = d.count(3, 6);
  const double band = d.U(0.2, 0.4), tooth = d.U(0.3, 0.7);
  Polygon2 p = {{0, 0}, {1, 0}, {1, band}};
  for (int i = k - 1; i >= 0; --i) {
    p.emplace_back((i + d.U(0.35, 0.65)) / k, band + tooth * d.U(0.7, 1.0));
    if (i > 0) p.emplace_back(static_cast<double>(i) / k, band + tooth * d.U(0, 0.15));
  }
  p.emplace_back(0, band);
  s.parts = {p};
  s.colour = {30, 160, 220};
}

void make_comb(Draws& d, Shape& s) {
  // A spine with 5-10 thin teeth hanging from it.
  const int k = d.count(5, 10);
  const double spine = d.U(0.08, 0.16), len = d.U(0.2, 0.45), fill = d.U(0.3, 0.6);
  Polygon2 p = {{1, spine}, {0, spine}};
  for (int i = 0; i < k; ++i) {
    const double a = static_cast<double>(i) / k + (i == 0 ? 0 : (1 - fill) / k / 2);
    const double b = i == k - 1 ? 1.0 : a + fill / k;
    const double l = len * d.U(0.8, 1.0);
    if (i > 0) p.emplace_back(a, 0);
    else p.emplace_back(0, 0);
    p.emplace_back(a, -l);
    p.emplace_back(b, -l);
    if (i < k - 1) p.emplace_back(b, 0);
  }
  p.emplace_back(1, 0);
  s.parts = {p};
  s.colour = {160, 60, 200};
}

void make_fork(Draws& d, Shape& s) {
  // A handle, a widening neck and 2-4 tines (mm before scaling to ~1 = length).
  const int k = d.count(2, 4);
  const double handle_w = d.U(0.09, 0.15), head_w = d.U(0.22, 0.34), neck = d.U(0.5, 0.6), root = neck + d.U(0.08, 0.14);
  const double tine = head_w * d.U(0.35, 0.6) / k, gap = (head_w - k * tine) / std::max(1, k - 1);
  Polygon2 p = {{0, -handle_w / 2}, {neck, -handle_w / 2}, {root, -head_w / 2}};
  for (int i = 0; i < k; ++i) {
    const double y0 = -head_w / 2 + i * (tine + gap), y1 = y0 + tine;
    if (i > 0) p.emplace_back(root, y0);
    p.emplace_back(1, y0);
    p.emplace_back(1, y1);
    if (i < k - 1) p.emplace_back(root, y1);
  }
  p.emplace_back(root, head_w / 2);
  p.emplace_back(neck, handle_w / 2);
  p.emplace_back(0, handle_w / 2);
  s.parts = {p};
  s.colour = {200, 200, 60};
}

void make_fourier(Draws& d, Shape& s) {
  // An organic outline: a radius that is a random Fourier series (terms 2-6).
  double a[7] = {}, ph[7] = {};
  for (int k = 2; k <= 6; ++k) {
    a[k] = d.U(-0.35, 0.35) / std::pow(k - 1, 0.7);
    ph[k] = d.U(0, 2 * kPi);
  }
  const double squash = d.U(0.55, 1.0);
  std::vector<double> r(360);
  double low = 1e9;
  for (int i = 0; i < 360; ++i) {
    const double t = 2 * kPi * i / 360;
    r[static_cast<std::size_t>(i)] = 1;
    for (int k = 2; k <= 6; ++k) r[static_cast<std::size_t>(i)] += a[k] * std::cos(k * t + ph[k]);
    low = std::min(low, r[static_cast<std::size_t>(i)]);
  }
  Polygon2 p;
  for (int i = 0; i < 360; ++i) {
    // Keep the radius at least 0.3 by shrinking the wobble, not clipping it.
    const double w = low < 0.3 ? 0.7 / (1 - low) : 1.0, rr = 1 + w * (r[static_cast<std::size_t>(i)] - 1);
    const double t = 2 * kPi * i / 360;
    p.emplace_back(rr * std::cos(t), squash * rr * std::sin(t));
  }
  s.parts = {p};
  s.straight_sides = false;
  s.colour = {90, 150, 230};
}

void make_ring(Draws& d, Shape& s) {
  // A plate or disc with an off-centre hole (walls at least 8 % of the length).
  const bool round = d.rng.below(2) == 0;
  const double h = d.U(0.5, 1.0), r = d.U(0.05, 0.2) * h;
  const Polygon2 outer = round ? ellipse(0, 0, 0.5, h / 2) : rounded_rect(1, h, r);
  const double f = d.U(0.35, 0.65), wall = 0.08;
  const double dx = d.U(-1, 1) * std::max(0.0, 0.5 * (1 - f) - wall), dy = d.U(-1, 1) * std::max(0.0, h / 2 * (1 - f) - wall);
  s.parts = {outer};
  s.holes = {round ? ellipse(dx, dy, 0.5 * f, h / 2 * f) : scaled(rounded_rect(1, h, r), f, f, dx, dy)};
  s.straight_sides = !round;
  s.colour = {50, 110, 230};
}

void make_wrench(Draws& d, Shape& s) {
  // A thin handle between a ring end (with its hole) and an open jaw.
  const double handle_w = d.U(0.08, 0.12), ring_r = d.U(0.1, 0.14), jaw_r = d.U(0.12, 0.17), opening = d.U(0.35, 0.6);
  const double x0 = ring_r, x1 = 1 - jaw_r;
  Polygon2 jaw;  // an annular sector open towards +x
  const int m = 120;
  for (int i = 0; i <= m; ++i) {
    const double t = opening + (2 * kPi - 2 * opening) * i / m;
    jaw.emplace_back(x1 + jaw_r * std::cos(t), jaw_r * std::sin(t));
  }
  for (int i = m; i >= 0; --i) {
    const double t = opening + (2 * kPi - 2 * opening) * i / m;
    jaw.emplace_back(x1 + 0.5 * jaw_r * std::cos(t), 0.5 * jaw_r * std::sin(t));
  }
  s.parts = {rounded_rect(x1 - x0, handle_w, 0), ellipse(x0, 0, ring_r, ring_r), jaw};
  s.parts[0] = scaled(s.parts[0], 1, 1, (x0 + x1) / 2, 0);
  s.holes = {ellipse(x0, 0, 0.5 * ring_r, 0.5 * ring_r)};
  s.straight_sides = false;
  s.colour = {170, 170, 175};
}

void make_bone(Draws& d, Shape& s) {
  // A thin shaft between two pairs of knuckles (a dog bone).
  const double shaft = d.U(0.1, 0.2), k = d.U(0.09, 0.14), spread = d.U(0.6, 1.0) * k;
  s.parts = {rounded_rect(1 - 2 * k, shaft, 0)};
  for (double x : {-0.5 + k, 0.5 - k})
    for (double y : {-spread, spread}) s.parts.push_back(ellipse(x, y, k, k));
  s.straight_sides = false;
  s.colour = {200, 220, 235};
}

/// The unknown-object families: seeded random outlines of kinds a tidy-up
/// meets and a box-edge planner finds hard (spikes, teeth, thin parts, curved
/// organic outlines, holes). Sizes are in units of the final length, which
/// normalise() sets; the longer side of the box is 60-100 mm unless given.
bool make_family(const std::string& n, core::SplitMix64& rng, Shape& s) {
  using Maker = void (*)(Draws&, Shape&);
  static const std::pair<std::string_view, Maker> kFamilies[] = {
      {"star", make_star},
      {"crown", make_crown},
      {"comb", make_comb},
      {"fork", make_fork},
      {"fourier", make_fourier},
      {"ring", make_ring},
      {"wrench", make_wrench},
      {"bone", make_bone},
  };
  for (const auto& [name, make] : kFamilies)
    if (name == n) {
      Draws d{rng};
      make(d, s);
      return true;
    }
  return false;
}
}  // namespace

const std::vector<std::string>& shape_names() {
  static const std::vector<std::string> names = {
      "rattle", "salt_shaker", "pepper_shaker", "remote_control", "music_player", "box",
      "rectangle", "rounded_rectangle", "ellipse", "l_shape", "convex_polygon", "nonconvex_polygon",
      "star", "crown", "comb", "fork", "fourier", "ring", "wrench", "bone"};
  return names;
}

const std::vector<std::string>& shape_families() {
  static const std::vector<std::string> names = {"convex_polygon", "nonconvex_polygon", "star", "crown", "comb",
                                                 "fork", "fourier", "ring", "wrench", "bone"};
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
  } else if (core::SplitMix64 rng(core::mix_seed(spec.seed, core::fnv1a64(n))); make_family(n, rng, s)) {
    normalise(s, pick(spec.width_mm, 60 + 40 * rng.uniform()));
  } else {
    std::string known;
    for (const auto& x : shape_names()) known += (known.empty() ? "" : ", ") + x;
    throw std::invalid_argument(fmt::format("unknown shape '{}' (known: {})", n, known));
  }
  return s;
}

}  // namespace graspack::vision
