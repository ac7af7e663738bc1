#include "graspack/grasp/planner.hpp"

#include <ceres/ceres.h>
#include <ceres/version.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace graspack::grasp {
namespace {

constexpr int kThetaBins = 360;         // 1 degree over [0, 2 pi)
constexpr int kVoteSpread = 8;          // +-8 degrees around the local normal
constexpr int kNormalStep = 4;          // tangent from the points 4 before and after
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
  const std::vector<cv::Point>& C = object.contour;
  const int n = static_cast<int>(C.size());
  if (n < 4 * kNormalStep) return res;
  const cv::Moments mo = cv::moments(C);
  if (mo.m00 <= 0) return res;
  const cv::Point2d c(mo.m10 / mo.m00, mo.m01 / mo.m00);
  const double mmpp = cam.mm_per_pixel();

  // Local outward normals.
  std::vector<double> phi(static_cast<std::size_t>(n));
  std::vector<cv::Point2d> P(static_cast<std::size_t>(n));
  double outward = 0;
  std::vector<cv::Point2d> normal(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const cv::Point a = C[static_cast<std::size_t>((i - kNormalStep + n) % n)], b = C[static_cast<std::size_t>((i + kNormalStep) % n)];
    const cv::Point2d t(b.x - a.x, b.y - a.y);
    normal[static_cast<std::size_t>(i)] = cv::Point2d(t.y, -t.x);
    P[static_cast<std::size_t>(i)] = cv::Point2d(C[static_cast<std::size_t>(i)].x - c.x, C[static_cast<std::size_t>(i)].y - c.y);
    outward += normal[static_cast<std::size_t>(i)].dot(P[static_cast<std::size_t>(i)]);
  }
  const double sign = outward >= 0 ? 1 : -1;
  double R = 1;
  for (int i = 0; i < n; ++i) {
    const cv::Point2d& nv = normal[static_cast<std::size_t>(i)];
    phi[static_cast<std::size_t>(i)] = wrap(std::atan2(sign * nv.y, sign * nv.x));
    R = std::max(R, std::hypot(P[static_cast<std::size_t>(i)].x, P[static_cast<std::size_t>(i)].y));
  }

  // Accumulator over (theta, rho), rho in [-R, R] at 1 px.
  const int rbins = 2 * static_cast<int>(std::ceil(R)) + 3, roff = rbins / 2;
  std::vector<int> acc(static_cast<std::size_t>(kThetaBins * rbins), 0);
  const Trig& tr = trig();
  for (int i = 0; i < n; ++i) {
    const int centre = static_cast<int>(std::lround(phi[static_cast<std::size_t>(i)] * kThetaBins / kTwoPi));
    const cv::Point2d& p = P[static_cast<std::size_t>(i)];
    for (int k = -kVoteSpread; k <= kVoteSpread; ++k) {
      const int t = ((centre + k) % kThetaBins + kThetaBins) % kThetaBins;
      const double rho = p.x * tr.c[static_cast<std::size_t>(t)] + p.y * tr.s[static_cast<std::size_t>(t)];
      const int r = static_cast<int>(std::lround(rho)) + roff;
      if (r >= 0 && r < rbins) ++acc[static_cast<std::size_t>(t * rbins + r)];
    }
  }
  // Peaks: local maxima over +-3 bins in both directions, long enough to hold the jaws.
  const double min_contact_px = prm.min_contact_mm / mmpp;
  const int min_votes = std::max(5, static_cast<int>(0.5 * min_contact_px));
  struct Peak {
    int t, r, v;
  };
  std::vector<Peak> peaks;
  for (int t = 0; t < kThetaBins; ++t)
    for (int r = 0; r < rbins; ++r) {
      const int v = acc[static_cast<std::size_t>(t * rbins + r)];
      if (v < min_votes) continue;
      bool is_max = true;
      for (int dt = -3; dt <= 3 && is_max; ++dt)
        for (int dr = -3; dr <= 3 && is_max; ++dr) {
          if (!dt && !dr) continue;
          const int tt = ((t + dt) % kThetaBins + kThetaBins) % kThetaBins, rr = r + dr;
          if (rr < 0 || rr >= rbins) continue;
          const int w = acc[static_cast<std::size_t>(tt * rbins + rr)];
          // Ties: the earlier bin wins, so plateaus give one peak.
          if (w > v || (w == v && (dt < 0 || (dt == 0 && dr < 0)))) is_max = false;
        }
      if (is_max) peaks.push_back({t, r, v});
    }
  std::sort(peaks.begin(), peaks.end(), [](const Peak& a, const Peak& b) { return a.v > b.v || (a.v == b.v && a.t < b.t); });
  if (peaks.size() > 40) peaks.resize(40);
  // The opposite side of every peak, looked up directly: curved outlines
  // (discs, the rattle) give a ridge rather than isolated peaks, so the
  // partner at theta + pi need not be a local maximum of its own.
  const std::size_t own_peaks = peaks.size();
  for (std::size_t i = 0; i < own_peaks; ++i) {
    Peak best{-1, -1, 0};
    const int opposite = (peaks[i].t + kThetaBins / 2) % kThetaBins;
    for (int dt = -2; dt <= 2; ++dt) {
      const int t = ((opposite + dt) % kThetaBins + kThetaBins) % kThetaBins;
      for (int r = 0; r < rbins; ++r)
        if (const int v = acc[static_cast<std::size_t>(t * rbins + r)]; v > best.v) best = {t, r, v};
    }
    if (best.v < min_votes) continue;
    const bool known = std::any_of(peaks.begin(), peaks.end(), [&](const Peak& q) {
      const int dt = std::abs(q.t - best.t);
      return std::min(dt, kThetaBins - dt) <= 1 && std::abs(q.r - best.r) <= 1;
    });
    if (!known) peaks.push_back(best);
  }
  res.peaks = static_cast<int>(peaks.size());

  // Edge segments of every peak.
  std::vector<Edge> edges;
  std::vector<std::pair<double, int>> along;
  for (const Peak& pk : peaks) {
    const double theta = kTwoPi * pk.t / kThetaBins, rho = pk.r - roff;
    const double ct = std::cos(theta), st = std::sin(theta);
    along.clear();
    for (int i = 0; i < n; ++i) {
      const cv::Point2d& p = P[static_cast<std::size_t>(i)];
      if (std::fabs(p.x * ct + p.y * st - rho) > prm.line_tolerance_px) continue;
      if (angle_diff(phi[static_cast<std::size_t>(i)], theta) > 20 * CV_PI / 180) continue;
      along.emplace_back(-p.x * st + p.y * ct, i);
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
        for (std::size_t k = a; k < b; ++k) e.support.push_back(P[static_cast<std::size_t>(along[k].second)]);
        edges.push_back(std::move(e));
      }
      a = b;
    }
  }
  const auto t1 = Clock::now();
  res.timings.hough_us = std::chrono::duration<double, std::micro>(t1 - t0).count();

  // Pairs of parallel edges on opposite sides.
  const double jaw_px = gripper.jaw_length_mm / mmpp, clear_px = gripper.jaw_clearance_mm / mmpp,
               thick_px = gripper.jaw_thickness_mm / mmpp;
  bool any_pair = false, any_long = false, any_fits = false;
  std::vector<Candidate> cands;
  for (std::size_t i = 0; i < edges.size(); ++i)
    for (std::size_t j = 0; j < edges.size(); ++j) {
      const Edge& A = edges[i];
      const Edge& B = edges[j];
      if (A.theta >= CV_PI + 1e-9 && B.theta >= CV_PI + 1e-9) continue;  // each pair once: A's normal in [0, pi)
      if (A.theta >= CV_PI - 1e-9) continue;
      if (angle_diff(B.theta, A.theta + CV_PI) > prm.parallel_tolerance_deg * CV_PI / 180) continue;
      any_pair = true;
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
      if (L < min_contact_px) continue;
      any_long = true;
      const double width_px = A.rho + B.rho;
      if (width_px <= 0) continue;
      if (width_px * mmpp + 2 * gripper.jaw_clearance_mm > gripper.max_opening_mm) continue;
      any_fits = true;
      k.s_jaw = L >= jaw_px ? std::clamp(0.0, k.ov0 + jaw_px / 2, k.ov1 - jaw_px / 2) : 0.5 * (k.ov0 + k.ov1);
      // Open jaws must not touch the object or an obstacle.
      const double ct = std::cos(k.theta), st = std::sin(k.theta);
      const auto blocked = [&](const cv::Point2d& q) {
        const double u = q.x * ct + q.y * st, v = -q.x * st + q.y * ct;
        if (std::fabs(v - k.s_jaw) > jaw_px / 2) return false;
        // Contour noise may stick out by the line tolerance; beyond that, a
        // point between the jaw's inner face and its back is a collision.
        const double inner = std::max(0.5 * clear_px, prm.line_tolerance_px + 0.5);
        return (u > k.rho_a + inner && u < k.rho_a + clear_px + thick_px) ||
               (u < -k.rho_b - inner && u > -k.rho_b - clear_px - thick_px);
      };
      bool hit = std::any_of(P.begin(), P.end(), blocked);
      for (const auto& ob : obstacles)
        for (const cv::Point& q : ob)
          hit = hit || blocked(cv::Point2d(q.x - c.x, q.y - c.y));
      if (hit) continue;
      k.g.contact_mm = std::min(L, jaw_px) * mmpp;
      k.g.score_length = std::min(1.0, L * mmpp / gripper.jaw_length_mm);
      k.g.score_clearance = std::clamp((gripper.max_opening_mm - (width_px * mmpp + 2 * gripper.jaw_clearance_mm)) /
                                           gripper.max_opening_mm, 0.0, 1.0);
      const double off_mm = std::fabs(k.s_jaw) * mmpp;
      k.g.score_centroid = std::exp(-(off_mm / prm.centroid_sigma_mm) * (off_mm / prm.centroid_sigma_mm));
      k.g.score = prm.weight_length * k.g.score_length + prm.weight_clearance * k.g.score_clearance +
                  prm.weight_centroid * k.g.score_centroid;
      cands.push_back(std::move(k));
    }
  res.candidates = static_cast<int>(cands.size());
  std::stable_sort(cands.begin(), cands.end(), [](const Candidate& x, const Candidate& y) { return x.g.score > y.g.score; });
  const auto t2 = Clock::now();
  res.timings.pairing_us = std::chrono::duration<double, std::micro>(t2 - t1).count();
  if (cands.empty()) {
    res.status = !any_pair ? PlanStatus::no_parallel_pair
                 : !any_long ? PlanStatus::edges_too_short
                 : !any_fits ? PlanStatus::too_wide
                             : PlanStatus::collision;
    return res;
  }

  // Refine the chosen pair: two parallel lines, one direction, Huber loss.
  if (prm.refine) {
    Candidate& best = cands.front();
    double ph = best.theta, ra = best.rho_a, rb = best.rho_b;
    ceres::Problem problem;
    // At most 64 evenly spaced pixels per edge: more add time, not accuracy.
    constexpr std::size_t kMaxSupport = 64;
    for (int side = 0; side < 2; ++side) {
      const Edge& e = side ? *best.b : *best.a;
      const std::size_t step = (e.support.size() + kMaxSupport - 1) / kMaxSupport;
      for (std::size_t i = 0; i < e.support.size(); i += std::max<std::size_t>(step, 1)) {
        const cv::Point2d& q = e.support[i];
        problem.AddResidualBlock(new ceres::AutoDiffCostFunction<ParallelLinesCost, 1, 1, 1, 1>(
                                     new ParallelLinesCost(q.x, q.y, side == 1)),
                                 new ceres::HuberLoss(1.0), &ph, &ra, &rb);
      }
    }
    ceres::Solver::Options opt;
    opt.linear_solver_type = ceres::DENSE_QR;
    opt.max_num_iterations = 20;
    opt.num_threads = 1;
    opt.logging_type = ceres::SILENT;
    ceres::Solver::Summary summary;
    ceres::Solve(opt, &problem, &summary);
    if (summary.IsSolutionUsable() && std::isfinite(ph) && angle_diff(ph, best.theta) < 5 * CV_PI / 180 &&
        ra + rb > 0) {
      // Least squares puts each line through the mean of its outline pixels,
      // whose centres lie on average half a pixel inside the 50 % edge.
      best.theta = ph;
      best.rho_a = ra + 0.5;
      best.rho_b = rb + 0.5;
      best.g.refined = true;
    }
  }
  res.timings.refine_us = std::chrono::duration<double, std::micro>(Clock::now() - t2).count();

  // Gripper configurations on the table, dropping near-duplicates.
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
      duplicate = duplicate || (dyaw < 3 * CV_PI / 180 && std::hypot(h.x_mm - g.x_mm, h.y_mm - g.y_mm) < 3);
    }
    if (!duplicate) res.grasps.push_back(g);
    if (static_cast<int>(res.grasps.size()) >= prm.max_grasps) break;
  }
  res.status = PlanStatus::ok;
  return res;
}

}  // namespace graspack::grasp
