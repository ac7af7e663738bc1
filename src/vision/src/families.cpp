// The seeded random shape families (see shapes.hpp): each maker draws one
// member from its seed, in units of the final length.
#include "families.hpp"

#include <cmath>
#include <numbers>
#include <string_view>
#include <utility>

#include "graspack/core/prng.hpp"
#include "graspack/vision/modeller.hpp"
#include "outline_geometry.hpp"

namespace graspack::vision::detail {
namespace {
constexpr double kPi = std::numbers::pi;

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

void make_insect(Draws& d, Shape& s) {
  // A segmented body with 3-4 pairs of thin jointed legs and two antennae
  // (a beetle, an ant, a fly seen from above): thin appendages everywhere.
  const double abdomen = d.U(0.14, 0.22), thorax = d.U(0.06, 0.1), head = d.U(0.035, 0.06);
  const double xt = abdomen * 0.8 + thorax, xh = xt + thorax + head * 0.8;
  s.parts = {ellipse(0, 0, abdomen, abdomen * d.U(0.45, 0.75), 120), ellipse(xt, 0, thorax, thorax * d.U(0.6, 0.9), 80),
             ellipse(xh, 0, head, head * d.U(0.8, 1.0), 60)};
  const int pairs = d.count(3, 4);
  const double r = d.U(0.006, 0.018);
  for (int i = 0; i < pairs; ++i) {
    const double x = xt + thorax * (2.0 * i / std::max(1, pairs - 1) - 1) * 0.7;
    const double kx = d.U(-0.12, 0.12), ky = d.U(0.1, 0.2), fx = d.U(-0.15, 0.15), fy = d.U(0.2, 0.36);
    for (double side : {-1.0, 1.0})
      for (auto& p : limb({{x, 0}, {x + kx, side * ky}, {x + kx + fx, side * fy}}, r)) s.parts.push_back(std::move(p));
  }
  const double ax = d.U(0.05, 0.15), ay = d.U(0.04, 0.12), bx = d.U(0.02, 0.12), by = d.U(0.04, 0.14);
  for (double side : {-1.0, 1.0})
    for (auto& p : limb({{xh, side * head * 0.3}, {xh + ax, side * ay}, {xh + ax + bx, side * (ay + by)}}, r * 0.7))
      s.parts.push_back(std::move(p));
  s.straight_sides = false;
  s.colour = {30, 60, 90};
}

void make_lobes(Draws& d, Shape& s) {
  // A disc edged with 6-16 small round lobes (a cloud, a flower, a cog
  // with round teeth): no straight stretch, many shallow pockets.
  const double squash = d.U(0.6, 1.0);
  const int k = d.count(6, 16);
  s.parts = {ellipse(0, 0, 1, squash, 240)};
  for (int i = 0; i < k; ++i) {
    const double t = 2 * kPi * (i + d.U(-0.2, 0.2)) / k, lobe = d.U(0.12, 0.3) * 6 / (k + 2) * 2;
    const double reach = 1 - lobe * d.U(0.1, 0.5);
    s.parts.push_back(ellipse(reach * std::cos(t), squash * reach * std::sin(t), lobe, lobe, 72));
  }
  s.straight_sides = false;
  s.colour = {140, 200, 240};
}

void make_neck(Draws& d, Shape& s) {
  // Two or three blobs joined by narrow necks (a dumbbell, a gourd, a
  // bottle): the wide parts are where the grasp is, the necks are not.
  const int k = d.count(2, 3);
  double x = 0, y = 0;
  Eigen::Vector2d last;
  for (int i = 0; i < k; ++i) {
    const double a = d.U(0.12, 0.26), b = d.U(0.1, 0.28), turn = d.U(0, kPi);
    const Eigen::Vector2d c(x + a, y);
    s.parts.push_back(ellipse(c.x(), c.y(), a, b, 120, turn));
    if (i > 0) s.parts.push_back(capsule(last, c, d.U(0.025, 0.07)));
    last = c;
    x += 2 * a + d.U(0.08, 0.3);
    y += d.U(-0.12, 0.12);
  }
  s.straight_sides = false;
  s.colour = {80, 180, 120};
}

void make_notch(Draws& d, Shape& s) {
  // A plate with 2-6 narrow slots cut into its long sides, walls nearly
  // parallel (a key blank, a bracket, a heat sink): a jaw that reaches into
  // a slot finds two walls a few degrees apart.
  const double h = d.U(0.3, 0.7);
  Polygon2 p;
  for (double side : {-1.0, 1.0}) {  // bottom edge left to right, then top edge right to left
    const int k = d.count(1, 3);
    const double slot = 0.8 / k;
    for (int j = 0; j < k; ++j) {
      const int i = side < 0 ? j : k - 1 - j;
      const double mid = -0.4 + slot * (i + 0.5) + d.U(-0.1, 0.1) * slot, w = d.U(0.03, 0.1) * slot / 0.4;
      const double depth = d.U(0.15, 0.4) * h, lean = d.U(-1, 1) * std::min(0.4, slot / 4 / depth);
      const double lean2 = lean + std::tan(d.U(-5, 5) * kPi / 180);
      const double y0 = side * h / 2, y1 = y0 - side * depth;
      const double a = mid + side * w / 2, b = mid - side * w / 2;
      if (j == 0) p.emplace_back(side * 0.5, y0);
      p.emplace_back(a, y0);
      p.emplace_back(a + lean * depth, y1);
      p.emplace_back(b + lean2 * depth, y1);
      p.emplace_back(b, y0);
    }
    p.emplace_back(-side * 0.5, side * h / 2);
  }
  s.parts = {p};
  s.colour = {150, 150, 150};
}

void make_truncated_triangle(Draws& d, Shape& s) {
  // A triangle (angles 15-150 degrees) with each tip cut off straight: the
  // cut faces are short, so grasps need a cut against the opposite side.
  const double A = d.U(15, 120), B = d.U(15, 165 - A), C = 180 - A - B;
  const double rad = kPi / 180, side = std::sin(B * rad) / std::sin(C * rad);
  const Eigen::Vector2d v[3] = {{0, 0}, {1, 0}, {side * std::cos(A * rad), side * std::sin(A * rad)}};
  Polygon2 p;
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector2d& prev = v[(i + 2) % 3];
    const Eigen::Vector2d& next = v[(i + 1) % 3];
    const double cut = d.U(0.04, 0.2) * std::min((prev - v[i]).norm(), (next - v[i]).norm());
    p.push_back(v[i] + cut * (prev - v[i]).normalized());
    p.push_back(v[i] + cut * (next - v[i]).normalized());
  }
  s.parts = {p};
  s.colour = {60, 200, 200};
}

void make_animal(Draws& d, Shape& s) {
  // A four-legged animal from the side, drawn from ellipses and limbs
  // (body, neck, head, thin legs, a tail, maybe ears or horns): the
  // silhouettes of toy animals on a table.
  const double a = d.U(0.22, 0.32), b = d.U(0.08, 0.15);
  s.parts = {ellipse(0, 0, a, b, 120)};
  const Eigen::Vector2d head(a + d.U(0.04, 0.16), b + d.U(0.02, 0.2));
  s.parts.push_back(capsule({a * 0.75, b * 0.3}, head, d.U(0.03, 0.06)));
  s.parts.push_back(ellipse(head.x(), head.y(), d.U(0.05, 0.09), d.U(0.035, 0.06), 60, d.U(-0.6, 0.3)));
  const double leg = d.U(0.14, 0.34), r = d.U(0.012, 0.035);
  for (double x : {-0.75 * a, -0.5 * a, 0.5 * a, 0.75 * a}) {
    const double kx = x + d.U(-0.04, 0.04), fx = kx + d.U(-0.06, 0.06);
    for (auto& p : limb({{x, -0.4 * b}, {kx, -b - leg / 2}, {fx, -b - leg}}, r)) s.parts.push_back(std::move(p));
  }
  const Eigen::Vector2d root(-0.95 * a, 0.2 * b), mid = root + Eigen::Vector2d(-d.U(0.05, 0.15), d.U(-0.1, 0.1));
  for (auto& p : limb({root, mid, mid + Eigen::Vector2d(-d.U(0.02, 0.12), d.U(-0.15, 0.05))}, d.U(0.006, 0.02)))
    s.parts.push_back(std::move(p));
  if (d.rng.below(2) == 0)
    for (double dx : {-0.02, 0.02})
      s.parts.push_back(capsule(head + Eigen::Vector2d(dx, 0.02), head + Eigen::Vector2d(dx + d.U(-0.05, 0.05), d.U(0.06, 0.14)), r * 0.5));
  s.straight_sides = false;
  s.colour = {70, 110, 160};
}

void make_tool(Draws& d, Shape& s) {
  // A handle and a head: a hammer, a spoon, a key (a ring with its hole and
  // a toothed bit) or a spatula.
  const int kind = d.count(0, 3);
  const double r = d.U(0.03, 0.06);
  s.parts = {capsule({0, 0}, {0.65, 0}, r)};
  if (kind == 0) {
    s.parts.push_back(scaled(rounded_rect(d.U(0.08, 0.14), d.U(0.3, 0.45), 0.01), 1, 1, 0.7, d.U(-0.05, 0.05)));
  } else if (kind == 1) {
    s.parts.push_back(ellipse(0.65 + d.U(0.1, 0.18), 0, d.U(0.12, 0.2), d.U(0.07, 0.12), 120));
  } else if (kind == 2) {
    const double ring = d.U(0.12, 0.18);
    s.parts.push_back(ellipse(-ring * 0.6, 0, ring, ring, 120));
    s.holes = {ellipse(-ring * 0.6, 0, ring * 0.45, ring * 0.45, 60)};
    const int teeth = d.count(2, 4);
    for (int i = 0; i < teeth; ++i)
      s.parts.push_back(scaled(rounded_rect(d.U(0.025, 0.05), d.U(0.06, 0.12), 0), 1, 1, 0.62 - 0.06 * i, -r - 0.02));
  } else {
    s.parts.push_back(scaled(rounded_rect(d.U(0.2, 0.3), d.U(0.15, 0.25), 0.02), 1, 1, 0.72, 0));
  }
  s.straight_sides = kind == 0 || kind == 3;
  s.colour = {40, 90, 200};
}

/// The unknown-object families: seeded random outlines of kinds a tidy-up
/// meets and a box-edge planner finds hard (spikes, teeth, thin parts, curved
/// organic outlines, holes, thin appendages, lobes, necks, slots, cut tips,
/// animal and tool silhouettes). Sizes are in units of the final length,
/// which normalise() sets; the longer side of the box is 60-100 mm unless given.
using Maker = void (*)(Draws&, Shape&);
constexpr std::pair<std::string_view, Maker> kFamilies[] = {
    {"star", make_star},       {"crown", make_crown},     {"comb", make_comb},
    {"fork", make_fork},       {"fourier", make_fourier}, {"ring", make_ring},
    {"wrench", make_wrench},   {"bone", make_bone},       {"insect", make_insect},
    {"lobes", make_lobes},     {"neck", make_neck},       {"notch", make_notch},
    {"truncated_triangle", make_truncated_triangle},      {"animal", make_animal},
    {"tool", make_tool},
};

}  // namespace

const std::vector<std::string>& seeded_families() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const auto& [name, make] : kFamilies) n.emplace_back(name);
    return n;
  }();
  return names;
}

bool make_family(const std::string& name, std::uint64_t seed, double length_mm, Shape& s) {
  for (const auto& [n, make] : kFamilies)
    if (n == name) {
      core::SplitMix64 rng(core::mix_seed(seed, core::fnv1a64(name)));
      Draws d{rng};
      make(d, s);
      normalise(s, length_mm > 0 ? length_mm : 60 + 40 * rng.uniform());
      return true;
    }
  return false;
}

}  // namespace graspack::vision::detail
