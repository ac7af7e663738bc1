#include "graspack/grasp/planner.hpp"

#include <ceres/ceres.h>
#include <ceres/version.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <optional>

namespace graspack::grasp {
namespace {

constexpr int kThetaBins = 360;         // 1 degree over [0, 2 pi); rho bins are 1 px
constexpr double kTwoPi = 2 * CV_PI;

struct Trig {
  std::array<double, kThetaBins> c{}, s{};
  Trig() {
    for (int i = 0; i < kThetaBins; ++i) {
      c[static_cast<std::size_t>(i)] = std::cos(kTwoPi * i / kThetaBins);
      s[static_cast<std::size_t>(i)] = std::sin(kTwoPi * i / kThetaBins);
    }
  }
};
const Trig& trig() {
  static const Trig t;
  return t;
}

double wrap(double a) {
  a = std::fmod(a, kTwoPi);
  return a < 0 ? a + kTwoPi : a;
}
double angle_diff(double a, double b) {
  const double d = std::fabs(wrap(a - b));
  return std::min(d, kTwoPi - d);
}

/// An edge: a line (outward normal angle theta, distance rho from the
/// centroid) and one run of supporting pixels along it.
struct Edge {
  double theta = 0, rho = 0;
  double s0 = 0, s1 = 0;             ///< extent along d(theta), pixels from the centroid
  std::vector<cv::Point2d> support;  ///< the run's pixels
  int votes = 0;
};

struct Candidate {
  const Edge* a = nullptr;
  const Edge* b = nullptr;
  double theta = 0, rho_a = 0, rho_b = 0;  ///< lines a (normal theta) and b (normal theta + pi)
  double ov0 = 0, ov1 = 0;                 ///< common extent along d(theta)
  double s_jaw = 0;                        ///< jaw centre along d
  Grasp g;
};

struct ParallelLinesCost {
  ParallelLinesCost(double x, double y, bool side_b) : x_(x), y_(y), b_(side_b) {}
  template <typename T>
  bool operator()(const T* phi, const T* rho_a, const T* rho_b, T* r) const {
    const T proj = ceres::cos(phi[0]) * T(x_) + ceres::sin(phi[0]) * T(y_);
    r[0] = b_ ? -proj - rho_b[0] : proj - rho_a[0];
    return true;
  }
  double x_, y_;
  bool b_;
};

/// Stage 1's result: the outline about its centroid with outward normals.
struct Outline {
  cv::Point2d centroid;
  std::vector<cv::Point2d> P;  ///< contour pixels relative to the centroid
  std::vector<double> phi;     ///< outward normal angle of each, [0, 2 pi)
  double R = 1;                ///< largest distance from the centroid
};

/// Stage 1: local outward normals (tangent from the points `step` before and
/// after; "outward" by the sign that points away from the centroid overall).
std::optional<Outline> outline_normals(const std::vector<cv::Point>& C, int step) {
  const int n = static_cast<int>(C.size());
  if (n < 4 * step) return std::nullopt;
  const cv::Moments mo = cv::moments(C);
  if (mo.m00 <= 0) return std::nullopt;
  Outline o;
  o.centroid = cv::Point2d(mo.m10 / mo.m00, mo.m01 / mo.m00);
  const cv::Point2d& c = o.centroid;
  o.phi.resize(static_cast<std::size_t>(n));
  o.P.resize(static_cast<std::size_t>(n));
  double outward = 0;
  std::vector<cv::Point2d> normal(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const cv::Point a = C[static_cast<std::size_t>((i - step + n) % n)], b = C[static_cast<std::size_t>((i + step) % n)];
    const cv::Point2d t(b.x - a.x, b.y - a.y);
    normal[static_cast<std::size_t>(i)] = cv::Point2d(t.y, -t.x);
    o.P[static_cast<std::size_t>(i)] = cv::Point2d(C[static_cast<std::size_t>(i)].x - c.x, C[static_cast<std::size_t>(i)].y - c.y);
    outward += normal[static_cast<std::size_t>(i)].dot(o.P[static_cast<std::size_t>(i)]);
  }
  const double sign = outward >= 0 ? 1 : -1;
  for (int i = 0; i < n; ++i) {
    const cv::Point2d& nv = normal[static_cast<std::size_t>(i)];
    o.phi[static_cast<std::size_t>(i)] = wrap(std::atan2(sign * nv.y, sign * nv.x));
    o.R = std::max(o.R, std::hypot(o.P[static_cast<std::size_t>(i)].x, o.P[static_cast<std::size_t>(i)].y));
  }
  return o;
}

/// Votes over (theta, rho): theta in 1-degree bins, rho in [-R, R] at 1 px.
struct Accumulator {
  int rbins = 0, roff = 0;
  std::vector<int> votes;
  [[nodiscard]] int at(int t, int r) const { return votes[static_cast<std::size_t>(t * rbins + r)]; }
};

/// Stage 2: every pixel votes for the lines through it whose normal lies
/// within +-spread degrees of its own ("the one angle range").
Accumulator hough_accumulate(const Outline& o, int spread) {
  Accumulator acc;
  acc.rbins = 2 * static_cast<int>(std::ceil(o.R)) + 3;
  acc.roff = acc.rbins / 2;
  acc.votes.assign(static_cast<std::size_t>(kThetaBins * acc.rbins), 0);
  const Trig& tr = trig();
  for (std::size_t i = 0; i < o.P.size(); ++i) {
    const int centre = static_cast<int>(std::lround(o.phi[i] * kThetaBins / kTwoPi));
    const cv::Point2d& p = o.P[i];
    for (int k = -spread; k <= spread; ++k) {
      const int t = ((centre + k) % kThetaBins + kThetaBins) % kThetaBins;
      const double rho = p.x * tr.c[static_cast<std::size_t>(t)] + p.y * tr.s[static_cast<std::size_t>(t)];
      const int r = static_cast<int>(std::lround(rho)) + acc.roff;
      if (r >= 0 && r < acc.rbins) ++acc.votes[static_cast<std::size_t>(t * acc.rbins + r)];
    }
  }
  return acc;
}

struct Peak {
  int t, r, v;
};

/// Stage 3: local maxima (long enough to hold the jaws), the strongest first,
/// plus the opposite side of each.
std::vector<Peak> find_peaks(const Accumulator& acc, int min_votes, const PlannerParams& prm) {
  const int rbins = acc.rbins, win = prm.peak_window_bins;
  std::vector<Peak> peaks;
  for (int t = 0; t < kThetaBins; ++t)
    for (int r = 0; r < rbins; ++r) {
      const int v = acc.at(t, r);
      if (v < min_votes) continue;
      bool is_max = true;
      for (int dt = -win; dt <= win && is_max; ++dt)
        for (int dr = -win; dr <= win && is_max; ++dr) {
          if (!dt && !dr) continue;
          const int tt = ((t + dt) % kThetaBins + kThetaBins) % kThetaBins, rr = r + dr;
          if (rr < 0 || rr >= rbins) continue;
          const int w = acc.at(tt, rr);
          // Ties: the earlier bin wins, so plateaus give one peak.
          if (w > v || (w == v && (dt < 0 || (dt == 0 && dr < 0)))) is_max = false;
        }
      if (is_max) peaks.push_back({t, r, v});
    }
  std::sort(peaks.begin(), peaks.end(), [](const Peak& a, const Peak& b) { return a.v > b.v || (a.v == b.v && a.t < b.t); });
  if (peaks.size() > static_cast<std::size_t>(prm.max_peaks)) peaks.resize(static_cast<std::size_t>(prm.max_peaks));
  // The opposite side of every peak, looked up directly: curved outlines
  // (discs, the rattle) give a ridge rather than isolated peaks, so the
  // partner at theta + pi need not be a local maximum of its own.
  const std::size_t own_peaks = peaks.size();
  for (std::size_t i = 0; i < own_peaks; ++i) {
    Peak best{-1, -1, 0};
    const int opposite = (peaks[i].t + kThetaBins / 2) % kThetaBins;
    for (int dt = -prm.opposite_window_deg; dt <= prm.opposite_window_deg; ++dt) {
      const int t = ((opposite + dt) % kThetaBins + kThetaBins) % kThetaBins;
      for (int r = 0; r < rbins; ++r)
        if (const int v = acc.at(t, r); v > best.v) best = {t, r, v};
    }
    if (best.v < min_votes) continue;
    const bool known = std::any_of(peaks.begin(), peaks.end(), [&](const Peak& q) {
      const int dt = std::abs(q.t - best.t);
      return std::min(dt, kThetaBins - dt) <= 1 && std::abs(q.r - best.r) <= 1;
    });
    if (!known) peaks.push_back(best);
  }
  return peaks;
}

/// Stage 4: the runs of supporting pixels along each peak's line (gaps split
/// them); runs shorter than half the minimum contact are dropped.
std::vector<Edge> edge_segments(const Outline& o, const std::vector<Peak>& peaks, int roff, double min_contact_px,
                                const PlannerParams& prm) {
  std::vector<Edge> edges;
  std::vector<std::pair<double, int>> along;
  for (const Peak& pk : peaks) {
    const double theta = kTwoPi * pk.t / kThetaBins, rho = pk.r - roff;
    const double ct = std::cos(theta), st = std::sin(theta);
    along.clear();
    for (std::size_t i = 0; i < o.P.size(); ++i) {
      const cv::Point2d& p = o.P[i];
      if (std::fabs(p.x * ct + p.y * st - rho) > prm.line_tolerance_px) continue;
      if (angle_diff(o.phi[i], theta) > prm.edge_normal_tolerance_deg * CV_PI / 180) continue;
      along.emplace_back(-p.x * st + p.y * ct, static_cast<int>(i));
    }
    std::sort(along.begin(), along.end());
    for (std::size_t a = 0; a < along.size();) {
      std::size_t b = a + 1;
      while (b < along.size() && along[b].first - along[b - 1].first <= prm.gap_px) ++b;
      if (along[b - 1].first - along[a].first >= 0.5 * min_contact_px) {
        Edge e;
        e.theta = theta;
        e.rho = rho;
        e.s0 = along[a].first;
        e.s1 = along[b - 1].first;
        e.votes = pk.v;
        for (std::size_t k = a; k < b; ++k) e.support.push_back(o.P[static_cast<std::size_t>(along[k].second)]);
        edges.push_back(std::move(e));
      }
      a = b;
    }
  }
  return edges;
}

/// The gripper in outline pixels.
struct JawsPx {
  double length, clearance, thickness, min_contact, mm_per_px;
};

/// Whether the open jaws of candidate k come down on the object or an
/// obstacle. Contour pixels sit about half a pixel inside the true edge, so a
/// pixel counts as reaching edge_bias_px further; the jaws' strip is searched
/// jaw_end_margin_px beyond their ends, and a pixel must keep
/// descent_margin_px from the jaw's inner face. Pixels may stick out past the
/// line by the line tolerance where that is inside the clearance (the jaw
/// then closes on them).
bool jaws_blocked(const Candidate& k, const Outline& o, const std::vector<std::vector<cv::Point>>& obstacles, const JawsPx& px,
                  const PlannerParams& prm) {
  const double half = px.length / 2 + prm.jaw_end_margin_mm / px.mm_per_px, clear = px.clearance, thick = px.thickness;
  const double inner = clear - prm.edge_bias_px - prm.descent_margin_px;
  const double ct = std::cos(k.theta), st = std::sin(k.theta);
  const auto blocked = [&](const cv::Point2d& q) {
    const double u = q.x * ct + q.y * st, v = -q.x * st + q.y * ct;
    if (std::fabs(v - k.s_jaw) > half) return false;
    return (u > k.rho_a + inner && u < k.rho_a + clear + thick + prm.edge_bias_px) ||
           (u < -k.rho_b - inner && u > -k.rho_b - clear - thick - prm.edge_bias_px);
  };
  if (std::any_of(o.P.begin(), o.P.end(), blocked)) return true;
  const cv::Point2d& c = o.centroid;
  for (const auto& ob : obstacles)
    for (const cv::Point& q : ob)
      if (blocked(cv::Point2d(q.x - c.x, q.y - c.y))) return true;
  return false;
}

/// Stage 5's result: rated candidates, best first, and why there are none.
struct Pairing {
  std::vector<Candidate> cands;
  bool any_pair = false, any_long = false, any_fits = false;
};

/// Stage 5: pairs of parallel edges on opposite sides whose common length
/// holds the jaws, that fit the opening and where the open jaws touch
/// neither the object nor an obstacle; rated by jaw length, clearance and
/// torque (the supporting line near the centroid).
Pairing pair_edges(const std::vector<Edge>& edges, const Outline& o, const std::vector<std::vector<cv::Point>>& obstacles,
                   const core::Gripper& gripper, const JawsPx& px, const PlannerParams& prm) {
  Pairing out;
  const double jaw_px = px.length, mmpp = px.mm_per_px;
  for (std::size_t i = 0; i < edges.size(); ++i)
    for (std::size_t j = 0; j < edges.size(); ++j) {
      const Edge& A = edges[i];
      const Edge& B = edges[j];
      if (A.theta >= CV_PI + 1e-9 && B.theta >= CV_PI + 1e-9) continue;  // each pair once: A's normal in [0, pi)
      if (A.theta >= CV_PI - 1e-9) continue;
      if (angle_diff(B.theta, A.theta + CV_PI) > prm.parallel_tolerance_deg * CV_PI / 180) continue;
      out.any_pair = true;
      // B's extent along d(A.theta) = -d(B.theta) (approximately).
      const double b0 = -B.s1, b1 = -B.s0;
      Candidate k;
      k.a = &A;
      k.b = &B;
      k.theta = A.theta;
      k.rho_a = A.rho;
      k.rho_b = B.rho;
      k.ov0 = std::max(A.s0, b0);
      k.ov1 = std::min(A.s1, b1);
      const double L = k.ov1 - k.ov0;
      if (L < px.min_contact) continue;
      out.any_long = true;
      const double width_px = A.rho + B.rho;
      if (width_px <= 0) continue;
      if (width_px * mmpp + 2 * gripper.jaw_clearance_mm > gripper.max_opening_mm) continue;
      out.any_fits = true;
      k.s_jaw = L >= jaw_px ? std::clamp(0.0, k.ov0 + jaw_px / 2, k.ov1 - jaw_px / 2) : 0.5 * (k.ov0 + k.ov1);
      // Open jaws must not touch the object or an obstacle.
      if (jaws_blocked(k, o, obstacles, px, prm)) continue;
      k.g.contact_mm = std::min(L, jaw_px) * mmpp;
      k.g.score_length = std::min(1.0, L * mmpp / gripper.jaw_length_mm);
      k.g.score_clearance = std::clamp((gripper.max_opening_mm - (width_px * mmpp + 2 * gripper.jaw_clearance_mm)) /
                                           gripper.max_opening_mm, 0.0, 1.0);
      const double off_mm = std::fabs(k.s_jaw) * mmpp;
      k.g.score_centroid = std::exp(-(off_mm / prm.centroid_sigma_mm) * (off_mm / prm.centroid_sigma_mm));
      k.g.score = prm.weight_length * k.g.score_length + prm.weight_clearance * k.g.score_clearance +
                  prm.weight_centroid * k.g.score_centroid;
      out.cands.push_back(std::move(k));
    }
  std::stable_sort(out.cands.begin(), out.cands.end(),
                   [](const Candidate& x, const Candidate& y) { return x.g.score > y.g.score; });
  return out;
}

/// Stage 6: the chosen pair as two parallel lines sharing one direction,
/// fitted to the supporting pixels with a Huber loss (Ceres).
void refine_pair(Candidate& best, const PlannerParams& prm) {
  double ph = best.theta, ra = best.rho_a, rb = best.rho_b;
  ceres::Problem problem;
  const auto max_support = static_cast<std::size_t>(prm.refine_max_support);
  for (int side = 0; side < 2; ++side) {
    const Edge& e = side ? *best.b : *best.a;
    const std::size_t step = (e.support.size() + max_support - 1) / max_support;
    for (std::size_t i = 0; i < e.support.size(); i += std::max<std::size_t>(step, 1)) {
      const cv::Point2d& q = e.support[i];
      problem.AddResidualBlock(new ceres::AutoDiffCostFunction<ParallelLinesCost, 1, 1, 1, 1>(
                                   new ParallelLinesCost(q.x, q.y, side == 1)),
                               new ceres::HuberLoss(1.0), &ph, &ra, &rb);
    }
  }
  ceres::Solver::Options opt;
  opt.linear_solver_type = ceres::DENSE_QR;
  opt.max_num_iterations = prm.refine_max_iterations;
  opt.num_threads = 1;
  opt.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(opt, &problem, &summary);
  if (summary.IsSolutionUsable() && std::isfinite(ph) && angle_diff(ph, best.theta) < prm.refine_max_turn_deg * CV_PI / 180 &&
      ra + rb > 0) {
    // Least squares puts each line through the mean of its outline pixels,
    // whose centres lie on average half a pixel inside the 50 % edge.
    best.theta = ph;
    best.rho_a = ra + 0.5;
    best.rho_b = rb + 0.5;
    best.g.refined = true;
  }
}

/// Stage 7: gripper configurations on the table, dropping near-duplicates.
void project_grasps(std::vector<Candidate>& cands, const Outline& o, const vision::Camera& cam, const core::Gripper& gripper,
                    double jaw_px, const PlannerParams& prm, PlanResult& res) {
  const cv::Point2d& c = o.centroid;
  for (Candidate& k : cands) {
    const cv::Point2d nv(std::cos(k.theta), std::sin(k.theta)), dv(-std::sin(k.theta), std::cos(k.theta));
    const auto table = [&](const cv::Point2d& q) {
      const Eigen::Vector2d t = cam.pixel_to_table({q.x + c.x, q.y + c.y});
      return cv::Point2d(t.x(), t.y());
    };
    const cv::Point2d on_a = nv * k.rho_a + dv * k.s_jaw, on_b = -nv * k.rho_b + dv * k.s_jaw;
    const cv::Point2d ta = table(on_a), tb = table(on_b), centre = (ta + tb) * 0.5;
    Grasp& g = k.g;
    g.x_mm = centre.x;
    g.y_mm = centre.y;
    g.yaw = std::atan2(ta.y - tb.y, ta.x - tb.x);
    g.width_mm = std::hypot(ta.x - tb.x, ta.y - tb.y);
    g.opening_mm = g.width_mm + 2 * gripper.jaw_clearance_mm;
    const double half = std::min(k.ov1 - k.ov0, jaw_px) / 2;
    const cv::Point2d a0 = on_a - dv * half, a1 = on_a + dv * half, b0 = on_b - dv * half, b1 = on_b + dv * half;
    g.regions_px = {Segment2{a0.x + c.x, a0.y + c.y, a1.x + c.x, a1.y + c.y}, Segment2{b0.x + c.x, b0.y + c.y, b1.x + c.x, b1.y + c.y}};
    const cv::Point2d A0 = table(a0), A1 = table(a1), B0 = table(b0), B1 = table(b1);
    g.regions_mm = {Segment2{A0.x, A0.y, A1.x, A1.y}, Segment2{B0.x, B0.y, B1.x, B1.y}};
    bool duplicate = false;
    for (const Grasp& h : res.grasps) {
      const double dyaw = std::fabs(std::remainder(h.yaw - g.yaw, CV_PI));
      duplicate = duplicate || (dyaw < prm.duplicate_yaw_deg * CV_PI / 180 &&
                                std::hypot(h.x_mm - g.x_mm, h.y_mm - g.y_mm) < prm.duplicate_mm);
    }
    if (!duplicate) res.grasps.push_back(g);
    if (static_cast<int>(res.grasps.size()) >= prm.max_grasps) break;
  }
}

}  // namespace

std::string_view ceres_version() noexcept { return CERES_VERSION_STRING; }

std::string_view name(PlanStatus s) {
  switch (s) {
    case PlanStatus::ok: return "ok";
    case PlanStatus::no_contour: return "no_contour";
    case PlanStatus::no_parallel_pair: return "no_parallel_pair";
    case PlanStatus::edges_too_short: return "edges_too_short";
    case PlanStatus::too_wide: return "too_wide";
    case PlanStatus::collision: return "collision";
  }
  return "?";
}

PlanResult plan_grasps(const vision::ObjectModel& object, const vision::Camera& cam, const Gripper& gripper,
                       const PlannerParams& prm, const std::vector<std::vector<cv::Point>>& obstacles) {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  PlanResult res;
  const std::optional<Outline> outline = outline_normals(object.contour, prm.normal_step_px);
  if (!outline) return res;  // no_contour
  const double mmpp = cam.mm_per_pixel();
  const JawsPx px{gripper.jaw_length_mm / mmpp, gripper.jaw_clearance_mm / mmpp, gripper.jaw_thickness_mm / mmpp,
                  prm.min_contact_mm / mmpp, mmpp};
  const Accumulator acc = hough_accumulate(*outline, prm.vote_spread_deg);
  const int min_votes = std::max(5, static_cast<int>(0.5 * px.min_contact));
  const std::vector<Peak> peaks = find_peaks(acc, min_votes, prm);
  res.peaks = static_cast<int>(peaks.size());
  const std::vector<Edge> edges = edge_segments(*outline, peaks, acc.roff, px.min_contact, prm);
  const auto t1 = Clock::now();
  res.timings.hough_us = std::chrono::duration<double, std::micro>(t1 - t0).count();

  Pairing pairing = pair_edges(edges, *outline, obstacles, gripper, px, prm);
  res.candidates = static_cast<int>(pairing.cands.size());
  const auto t2 = Clock::now();
  res.timings.pairing_us = std::chrono::duration<double, std::micro>(t2 - t1).count();
  if (pairing.cands.empty()) {
    res.status = !pairing.any_pair   ? PlanStatus::no_parallel_pair
                 : !pairing.any_long ? PlanStatus::edges_too_short
                 : !pairing.any_fits ? PlanStatus::too_wide
                                     : PlanStatus::collision;
    return res;
  }
  if (prm.refine) {
    // The refined pair moves the jaws: check them again, and keep the
    // unrefined pair when the refined one would come down on something.
    const Candidate before = pairing.cands.front();
    refine_pair(pairing.cands.front(), prm);
    if (pairing.cands.front().g.refined && jaws_blocked(pairing.cands.front(), *outline, obstacles, px, prm)) {
      pairing.cands.front() = before;
      res.refine_rejected = true;
    }
  }
  res.timings.refine_us = std::chrono::duration<double, std::micro>(Clock::now() - t2).count();
  project_grasps(pairing.cands, *outline, cam, gripper, px.length, prm, res);
  res.status = PlanStatus::ok;
  return res;
}

}  // namespace graspack::grasp
