// The grasp evaluator is the judge of every grasp experiment, so it is
// checked against an independent reference: a brute-force scanline
// evaluation that shares no geometry code with it (no clipping, no CGAL),
// on random grasps of random non-convex family members, with neighbours.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "graspack/core/prng.hpp"
#include "graspack/grasp/evaluate.hpp"
#include "graspack/vision/scene.hpp"

using namespace graspack;
using grasp::Outcome;

namespace {

grasp::Grasp at(double x, double y, double yaw, double opening) {
  grasp::Grasp g;
  g.x_mm = x;
  g.y_mm = y;
  g.yaw = yaw;
  g.opening_mm = opening;
  return g;
}

vision::TruthObject truth_of(const vision::Polygon2& p) {
  vision::TruthObject t;
  t.parts = {p};
  return t;
}

// --- the reference -------------------------------------------------------

struct UV {
  double u, v;
};
using Loop = std::vector<UV>;
using Spans = std::vector<std::pair<double, double>>;

struct Body {
  std::vector<Loop> parts, holes;
};

Body in_frame(const vision::TruthObject& t, const grasp::Grasp& g) {
  const double c = std::cos(g.yaw), s = std::sin(g.yaw);
  const auto tf = [&](const std::vector<vision::Polygon2>& in) {
    std::vector<Loop> out;
    for (const auto& p : in) {
      Loop l;
      for (const auto& q : p) {
        const double x = q.x() - g.x_mm, y = q.y() - g.y_mm;
        l.push_back({x * c + y * s, -x * s + y * c});
      }
      out.push_back(l);
    }
    return out;
  };
  return {tf(t.parts), tf(t.holes)};
}

Spans merged(Spans s) {
  std::sort(s.begin(), s.end());
  Spans out;
  for (const auto& x : s)
    if (!out.empty() && x.first <= out.back().second) out.back().second = std::max(out.back().second, x.second);
    else out.push_back(x);
  return out;
}

Spans on_line(const std::vector<Loop>& loops, double v) {
  Spans all;
  for (const Loop& p : loops) {
    std::vector<double> xs;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const UV& a = p[i];
      const UV& b = p[(i + 1) % p.size()];
      if ((a.v <= v) != (b.v <= v)) xs.push_back(a.u + (v - a.v) * (b.u - a.u) / (b.v - a.v));
    }
    std::sort(xs.begin(), xs.end());
    for (std::size_t i = 0; i + 1 < xs.size(); i += 2) all.emplace_back(xs[i], xs[i + 1]);
  }
  return merged(all);
}

/// Where the line v = const lies inside the body: parts less holes.
Spans inside(const Body& b, double v) {
  const Spans in = on_line(b.parts, v), out = on_line(b.holes, v);
  Spans r;
  for (auto [a, e] : in) {
    for (const auto& [h0, h1] : out) {
      if (h1 <= a || h0 >= e) continue;
      if (h0 > a) r.emplace_back(a, h0);
      a = std::max(a, h1);
    }
    if (e > a) r.emplace_back(a, e);
  }
  return r;
}

/// Scanlines over [v0, v1]: a 0.01 mm grid plus lines just beside every
/// vertex (where extremes sit) and just inside both ends.
std::vector<double> lines(const std::vector<Body>& bodies, double v0, double v1) {
  std::vector<double> l;
  const int n = static_cast<int>(std::ceil((v1 - v0) / 0.01));
  for (int k = 0; k < n; ++k) l.push_back(v0 + (v1 - v0) * (k + 0.5) / n);
  l.push_back(v0 + 1e-9);
  l.push_back(v1 - 1e-9);
  for (const Body& b : bodies)
    for (const auto* set : {&b.parts, &b.holes})
      for (const Loop& p : *set)
        for (const UV& q : p)
          for (double d : {-1e-7, 1e-7})
            if (q.v + d > v0 && q.v + d < v1) l.push_back(q.v + d);
  return l;
}

/// Strictly inside a loop (even-odd crossings).
bool inside_loop(const Loop& p, const UV& q) {
  bool in = false;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const UV& a = p[i];
    const UV& b = p[(i + 1) % p.size()];
    if ((a.v <= q.v) != (b.v <= q.v) && q.u < a.u + (q.v - a.v) * (b.u - a.u) / (b.v - a.v)) in = !in;
  }
  return in;
}

/// The body's vertices that are points of it: a part's vertex not inside a
/// hole, a hole's vertex inside a part. A scanline beside a vertex whose edge
/// runs almost along the line misses the vertex's reach by far more than the
/// line's offset, so extremes also look at these directly.
std::vector<UV> own_vertices(const Body& b) {
  std::vector<UV> out;
  for (const Loop& p : b.parts)
    for (const UV& q : p)
      if (std::none_of(b.holes.begin(), b.holes.end(), [&](const Loop& h) { return inside_loop(h, q); })) out.push_back(q);
  for (const Loop& h : b.holes)
    for (const UV& q : h)
      if (std::any_of(b.parts.begin(), b.parts.end(), [&](const Loop& p) { return inside_loop(p, q); })) out.push_back(q);
  return out;
}

constexpr double kLen = 1e-7;  // overlaps shorter than this along a line are touches

bool overlaps(const Body& b, double u0, double u1, double v0, double v1) {
  for (double v : lines({b}, v0, v1))
    for (const auto& [a, e] : inside(b, v))
      if (std::min(e, u1) - std::max(a, u0) > kLen) return true;
  return false;
}

struct Reference {
  Outcome outcome = Outcome::no_contact;
  double width = 0, contact[2] = {0, 0}, gap = 0;
};

/// The evaluator's rules (see evaluate.hpp), by scanlines.
Reference reference(const grasp::Grasp& g, const std::vector<vision::TruthObject>& objects, int target,
                    const core::Gripper& gr = {}, const grasp::EvalParams& ep = {}) {
  Reference r;
  std::vector<Body> bodies;
  for (const auto& o : objects) bodies.push_back(in_frame(o, g));
  const auto t = static_cast<std::size_t>(target);
  const double half = g.opening_mm / 2, T = gr.jaw_thickness_mm, hl = gr.jaw_length_mm / 2;
  double tu0 = 1e9, tu1 = -1e9, tv0 = 1e9, tv1 = -1e9;
  for (const Loop& p : bodies[t].parts)
    for (const UV& q : p) {
      tu0 = std::min(tu0, q.u);
      tu1 = std::max(tu1, q.u);
      tv0 = std::min(tv0, q.v);
      tv1 = std::max(tv1, q.v);
    }
  std::vector<bool> below(bodies.size(), false);
  for (std::size_t i = 0; i < t; ++i) below[i] = overlaps(bodies[i], tu0, tu1, tv0, tv1);
  for (std::size_t i = 0; i < bodies.size(); ++i)
    if (!below[i] && (overlaps(bodies[i], half, half + T, -hl, hl) || overlaps(bodies[i], -half - T, -half, -hl, hl))) {
      r.outcome = Outcome::collision_on_descent;
      return r;
    }
  double face[2];
  for (int side = 0; side < 2; ++side) {
    const int s = side == 0 ? 1 : -1;
    double first = -1e9;
    int who = -1;
    for (std::size_t i = 0; i < bodies.size(); ++i) {
      if (below[i]) continue;
      for (double v : lines(bodies, -hl, hl))
        for (const auto& [a, e] : inside(bodies[i], v)) {
          // The part of the span the jaw can reach: s * u <= half.
          const double reach = s > 0 ? std::min(e, half) : std::min(-a, half);
          const double from = s > 0 ? a : -e;
          if (reach - from > kLen && reach > first) {
            first = reach;
            who = static_cast<int>(i);
          }
        }
    }
    for (std::size_t i = 0; i < bodies.size(); ++i)
      if (!below[i] && who >= 0)
        for (const UV& q : own_vertices(bodies[i]))
          if (std::fabs(q.v) <= hl && s * q.u <= half && s * q.u > first) {
            first = s * q.u;
            who = static_cast<int>(i);
          }
    if (who < 0) return r;
    if (who != target) {
      r.outcome = Outcome::collision_on_descent;
      return r;
    }
    face[side] = s * first;
  }
  r.width = face[0] - face[1];
  if (r.width > gr.max_opening_mm) {
    r.outcome = Outcome::too_wide;
    return r;
  }
  double lo[2] = {1e9, 1e9}, hi[2] = {-1e9, -1e9};
  for (int side = 0; side < 2; ++side) {
    const double b0 = side == 0 ? face[0] - ep.compliance_mm : face[1], b1 = side == 0 ? face[0] : face[1] + ep.compliance_mm;
    for (double v : lines(bodies, -hl, hl))
      for (const auto& [a, e] : inside(bodies[t], v))
        if (std::min(e, b1) - std::max(a, b0) > kLen) {
          lo[side] = std::min(lo[side], v);
          hi[side] = std::max(hi[side], v);
        }
    for (const UV& q : own_vertices(bodies[t]))
      if (std::fabs(q.v) <= hl && q.u >= b0 && q.u <= b1) {
        lo[side] = std::min(lo[side], q.v);
        hi[side] = std::max(hi[side], q.v);
      }
    r.contact[side] = std::max(0.0, hi[side] - lo[side]);
  }
  r.gap = std::max({0.0, lo[0] - hi[1], lo[1] - hi[0]});
  if (r.gap > gr.friction * r.width) r.outcome = Outcome::not_antipodal;
  else if (std::min(r.contact[0], r.contact[1]) < ep.min_contact_mm) r.outcome = Outcome::contact_too_short;
  else r.outcome = Outcome::success;
  return r;
}

}  // namespace

// Two lobes on the closing side, one inside the jaw strip (3 mm along the
// jaw) and one beyond its end. A Sutherland-Hodgman clip joins them with a
// bridge along the pad's inner line that crosses the strip's end, and counts
// the bridge's crossing as contact (11.5 mm: "success"); the exact contact
// is the 3 mm lobe, too short to hold.
TEST(ExactEvaluator, ALobeBeyondTheJawEndDoesNotLengthenTheContact) {
  const vision::Polygon2 p = {{-10, -3}, {5, -3}, {5, -1.5}, {10, -1.5}, {10, 1.5}, {5, 1.5},
                              {5, 15},   {10, 15}, {10, 20}, {-10, 20}};
  const grasp::Evaluation ev = grasp::evaluate_grasp(at(0, 0, 0, 24), {truth_of(p)}, 0);
  EXPECT_EQ(ev.outcome, Outcome::contact_too_short);
  EXPECT_NEAR(ev.contact_mm[0], 3.0, 1e-9);
  EXPECT_NEAR(ev.contact_mm[1], 13.0, 1e-9);  // the left edge from v = -3 to the strip's end at 10
}

// A hook round the closing jaw: the grasped block is joined, past the jaw's
// end, to an arm that comes back below it. Cut at the open jaw's line the
// object falls into two pieces; a clip joins them with a bridge along that
// line across the whole strip, so the strip's corners look like the first
// contact and the jaw's pads touch nothing ("not_antipodal"). The jaw really
// closes on the block's face at u = 10 and the grasp holds.
TEST(ExactEvaluator, AnArmComingBackPastTheJawIsNotTheFirstContact) {
  const vision::Polygon2 p = {{-10, -5}, {10, -5}, {10, 5},   {-5, 5},   {-5, 13}, {30, 13},
                              {30, -13}, {5, -13}, {5, -18}, {35, -18}, {35, 18}, {-10, 18}};
  const grasp::Evaluation ev = grasp::evaluate_grasp(at(0, 0, 0, 24), {truth_of(p)}, 0);
  EXPECT_EQ(ev.outcome, Outcome::success);
  EXPECT_NEAR(ev.final_width_mm, 20, 1e-9);
  EXPECT_NEAR(ev.contact_mm[0], 10, 1e-9);
  EXPECT_NEAR(ev.contact_mm[1], 15, 1e-9);
}

// A frame grasped by its wall, one jaw lowered into the hole: a hole is room
// for a jaw (and without the hole the same grasp collides).
TEST(ExactEvaluator, AJawFitsIntoAHole) {
  vision::TruthObject frame = truth_of({{-20, -20}, {20, -20}, {20, 20}, {-20, 20}});
  frame.holes = {{{-15, -15}, {15, -15}, {15, 15}, {-15, 15}}};
  const grasp::Grasp wall = at(17.5, 0, 0, 9);  // jaws at x 22..30 and 5..13
  const grasp::Evaluation ev = grasp::evaluate_grasp(wall, {frame}, 0);
  EXPECT_EQ(ev.outcome, Outcome::success);
  EXPECT_NEAR(ev.final_width_mm, 5, 1e-9);
  EXPECT_NEAR(ev.contact_mm[1], 20, 1e-9);  // the hole's edge along the whole jaw
  EXPECT_EQ(grasp::evaluate_grasp(wall, {truth_of(frame.parts[0])}, 0).outcome, Outcome::collision_on_descent);
}

TEST(ExactEvaluator, AgreesWithABruteForceScanlineReference) {
  core::SplitMix64 rng(2026);
  const std::vector<std::string> families = {"nonconvex_polygon", "star", "crown", "comb", "fork", "wrench", "ring", "bone"};
  std::map<Outcome, int> seen;
  int compared = 0, borderline = 0;
  const core::Gripper gr;
  const grasp::EvalParams ep;
  for (int k = 0; k < 400; ++k) {
    vision::Scene scene;
    vision::SceneObject o;
    o.spec.name = families[static_cast<std::size_t>(k) % families.size()];
    o.spec.seed = rng.next();
    o.theta = 2 * CV_PI * rng.uniform();
    scene.objects = {o};
    const bool neighbour = rng.uniform() < 0.3;
    if (neighbour) {  // a second object nearby, under or beside the target
      vision::SceneObject n;
      n.spec.name = "rectangle";
      n.spec.width_mm = 20 + 30 * rng.uniform();
      n.spec.height_mm = 10 + 20 * rng.uniform();
      n.x_mm = -50 + 100 * rng.uniform();
      n.y_mm = -50 + 100 * rng.uniform();
      n.theta = CV_PI * rng.uniform();
      scene.objects.insert(rng.uniform() < 0.5 ? scene.objects.begin() : scene.objects.end(), n);
    }
    const auto truth = vision::ground_truth(scene);
    const int target = neighbour && scene.objects.front().spec.name == o.spec.name ? 0 : static_cast<int>(truth.size()) - 1;
    grasp::Grasp g = at(-12 + 24 * rng.uniform(), -12 + 24 * rng.uniform(), CV_PI * rng.uniform(), 0);
    // Open just wider than the target's reach across the strip, mostly.
    const Body b = in_frame(truth[static_cast<std::size_t>(target)], g);
    double reach = 0;
    for (const Loop& p : b.parts)
      for (const UV& q : p)
        if (std::fabs(q.v) <= gr.jaw_length_mm / 2) reach = std::max(reach, std::fabs(q.u));
    g.opening_mm = rng.uniform() < 0.85 ? 2 * reach + 6 * rng.uniform() : 20 + 90 * rng.uniform();
    const grasp::Evaluation ev = grasp::evaluate_grasp(g, truth, target, gr, ep);
    const Reference ref = reference(g, truth, target, gr, ep);
    // Where the reference sits within its grid's error of a threshold, either verdict is right.
    const bool near_threshold =
        ref.width > 0 && (std::fabs(ref.width - gr.max_opening_mm) < 0.05 || std::fabs(ref.gap - gr.friction * ref.width) < 0.05 ||
                          std::fabs(std::min(ref.contact[0], ref.contact[1]) - ep.min_contact_mm) < 0.05);
    if (near_threshold) {
      ++borderline;
      continue;
    }
    ++compared;
    ++seen[ref.outcome];
    ASSERT_EQ(ev.outcome, ref.outcome) << "case " << k << ": " << o.spec.name << " seed " << o.spec.seed << ", evaluator "
                                       << grasp::name(ev.outcome) << ", reference " << grasp::name(ref.outcome);
    if (ref.width > 0) {
      EXPECT_NEAR(ev.final_width_mm, ref.width, 1e-6) << "case " << k << " " << o.spec.name << " n=" << truth.size() << " t=" << target << " open " << g.opening_mm;
      if (ref.outcome != Outcome::too_wide) {
        for (int s = 0; s < 2; ++s) EXPECT_NEAR(ev.contact_mm[s], ref.contact[s], 0.03) << "case " << k << " side " << s;
      }
    }
  }
  // The cases reach every verdict the rules can give (except too_wide, which
  // these sizes rarely reach), so the agreement means something.
  EXPECT_GE(compared, 380);
  for (Outcome x : {Outcome::success, Outcome::collision_on_descent, Outcome::contact_too_short, Outcome::not_antipodal})
    EXPECT_GE(seen[x], 10) << grasp::name(x) << " (borderline skipped: " << borderline << ")";
}
