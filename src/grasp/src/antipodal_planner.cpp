#include "graspack/grasp/antipodal_planner.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <iterator>
#include <limits>
#include <opencv2/imgproc.hpp>

#include "fitted_outline.hpp"
#include "strip_profile.hpp"

namespace graspack::grasp {
namespace {

using detail::Dir;
using detail::kInf;
using detail::Profile;
using detail::Pt;
using detail::window_max;
using detail::window_min;
constexpr double kDeg = CV_PI / 180;

struct Candidate {
  double theta = 0;
  double uc = 0, vc = 0;  ///< gripper centre in the direction's (u, v) frame
  double opening = 0, width = 0;
  double face_hi = 0, face_lo = 0;  ///< faces (u) where the jaws stop
  double c_hi[2] = {0, 0}, c_lo[2] = {0, 0};  ///< contact intervals along v: [c_lo, c_hi] on the + and - side
  double contact = 0, score = 0, robustness = 0;
};

/// The judge's rules on the model (the grown outline, sampled densely): does a
/// grasp at centre (x, y), closing along theta with this opening, hold?
struct Check {
  bool holds = false;
  double width = 0, contact[2] = {0, 0}, lo[2] = {0, 0}, hi[2] = {0, 0}, face[2] = {0, 0};
};

/// `strip` is scratch space: the outline's points under the jaws, (u, v) in the grasp's frame.
Check check_on_model(const std::vector<Pt>& P, const std::vector<Pt>& Q, double x, double y, double theta, double opening,
                     const core::Gripper& gr, double pads, double hold, std::vector<Pt>& strip) {
  Check r;
  const Dir d(theta);
  const Pt o{x, y};
  const double uo = d.u(o), vo = d.v(o);
  const double half = opening / 2, T = gr.jaw_thickness_mm, hl = gr.jaw_length_mm / 2;
  double fmax = -kInf, fmin = kInf;
  strip.clear();
  for (const Pt& p : P) {
    const double u = d.u(p) - uo, v = d.v(p) - vo;
    if (std::fabs(v) > hl) continue;
    if ((u > half && u < half + T) || (u < -half && u > -half - T)) return r;  // descent
    if (u <= half) fmax = std::max(fmax, u);
    if (u >= -half) fmin = std::min(fmin, u);
    strip.push_back({u, v});
  }
  if (!(fmax > fmin)) return r;
  for (const Pt& q : Q) {
    const double u = d.u(q) - uo, v = d.v(q) - vo;
    if (std::fabs(v) <= hl && u > -half - T && u < half + T) return r;
  }
  r.width = fmax - fmin;
  r.face[0] = fmax;
  r.face[1] = fmin;
  if (r.width > gr.max_opening_mm) return r;
  const double kPads = pads, kHold = hold;
  r.lo[0] = r.lo[1] = kInf;
  r.hi[0] = r.hi[1] = -kInf;
  for (const auto& [u, v] : strip) {
    for (int s = 0; s < 2; ++s)
      if (s == 0 ? u >= fmax - kPads && u <= half : u <= fmin + kPads && u >= -half) {
        r.lo[s] = std::min(r.lo[s], v);
        r.hi[s] = std::max(r.hi[s], v);
      }
  }
  for (int s = 0; s < 2; ++s) r.contact[s] = std::max(0.0, r.hi[s] - r.lo[s]);
  const double gap = std::max({0.0, r.lo[0] - r.hi[1], r.lo[1] - r.hi[0]});
  r.holds = gap <= gr.friction * r.width && std::min(r.contact[0], r.contact[1]) >= kHold;
  return r;
}

struct Search {
  std::vector<Candidate> cands;
  std::vector<std::pair<double, double>> near_miss;  ///< per direction scanned: (longest contact that fits, theta)
  bool any_fits = false, any_long = false, any_antipodal = false;
  bool whole_fits = false;  ///< some direction's whole width fits the opening
  // Scratch space, reused by every direction.
  Profile pr;
  std::vector<double> u, v, core_hi, core_lo, ext_hi, ext_lo, prefix, suffix;
  std::vector<Pt> q;
};

/// Whether the profile's whole width, with clearance, fits the opening.
bool whole_width_fits(const Profile& pr, const core::Gripper& gr) {
  double top = -kInf, bottom = kInf;
  for (int j = 0; j < pr.n; ++j) {
    top = std::max(top, pr.hi[static_cast<std::size_t>(j)]);
    bottom = std::min(bottom, pr.lo[static_cast<std::size_t>(j)]);
  }
  return top - bottom + 2 * gr.jaw_clearance_mm <= gr.max_opening_mm;
}

/// A candidate's rating in [0, 1]: contact length, friction reserve,
/// nearness to the centroid (cu, cv) and room left in the opening.
double rate(const Candidate& c, double gap, double cu, double cv, const core::Gripper& gr, const AntipodalParams& prm) {
  const double along = (c.vc - cv) / prm.centroid_sigma_mm, across = (c.uc - cu) / prm.centroid_sigma_mm;
  return 0.4 * std::min(1.0, c.contact / gr.jaw_length_mm) + 0.2 * (1 - gap / (gr.friction * c.width + 1e-9)) +
         0.2 / (1 + along * along + across * across) +
         0.2 * std::clamp((gr.max_opening_mm - c.opening) / gr.max_opening_mm, 0.0, 1.0);
}

/// The best rating a candidate at c's place and opening can get: contact
/// along the whole jaw and no gap.
double rate_bound(Candidate c, double cu, double cv, const core::Gripper& gr, const AntipodalParams& prm) {
  c.contact = gr.jaw_length_mm;
  return rate(c, 0, cu, cv, gr, prm);
}

/// Keeps a direction's best `keep` candidates (those from `first` on), best
/// first: the rest never reach the robustness checks.
void keep_best(std::vector<Candidate>& cands, std::size_t first, const Candidate& c, int keep) {
  auto pos = cands.end();
  while (pos != cands.begin() + static_cast<std::ptrdiff_t>(first) && (pos - 1)->score < c.score) --pos;
  if (pos - cands.begin() - static_cast<std::ptrdiff_t>(first) >= keep) return;
  cands.insert(pos, c);
  if (cands.size() - first > static_cast<std::size_t>(keep)) cands.pop_back();
}

/// One closing direction: every jaw position along the jaws.
void scan_direction(double theta, const std::vector<Pt>& P, const std::vector<Pt>& Q, const Pt& centroid,
                    const core::Gripper& gr, const AntipodalParams& prm, Search& out) {
  const Dir d(theta);
  Profile& pr = out.pr;
  detail::build_profile(&P, 1, d, prm.bin_mm, pr, out.u, out.v);
  const int H = std::max(1, static_cast<int>(std::lround(gr.jaw_length_mm / 2 / prm.bin_mm)));
  const int E = std::max(0, static_cast<int>(std::ceil(prm.jaw_end_margin_mm / prm.bin_mm)));
  window_max(pr.hi, H, out.core_hi, out.prefix, out.suffix);
  window_min(pr.lo, H, out.core_lo, out.prefix, out.suffix);
  // The reach E bins beyond the jaws' ends: for E < H the strip of 2(H + E)
  // bins is the union of the strips at k - E and k + E, both inside the
  // profile since H <= k <= n - H; only a margin as long as half a jaw needs
  // windows of its own.
  const bool union_of_strips = E < H;
  if (!union_of_strips) {
    window_max(pr.hi, H + E, out.ext_hi, out.prefix, out.suffix);
    window_min(pr.lo, H + E, out.ext_lo, out.prefix, out.suffix);
  }
  const auto UE = static_cast<std::size_t>(E);
  out.q.clear();  // neighbours in this direction's frame
  for (const Pt& p : Q) out.q.push_back({d.u(p), d.v(p)});
  const double cu = d.u(centroid), cv = d.v(centroid);
  const int step = std::max(1, static_cast<int>(std::lround(prm.offset_step_mm / prm.bin_mm)));
  const std::size_t first = out.cands.size();
  double longest = -kInf;
  out.whole_fits = out.whole_fits || whole_width_fits(pr, gr);
  for (int k = H; k + H <= pr.n; k += step) {
    const auto K = static_cast<std::size_t>(k);
    if (!std::isfinite(out.core_hi[K]) || !std::isfinite(out.core_lo[K])) continue;
    Candidate c;
    c.theta = theta;
    c.face_hi = out.core_hi[K], c.face_lo = out.core_lo[K], c.width = c.face_hi - c.face_lo;
    const double a = union_of_strips ? std::max(out.core_hi[K - UE], out.core_hi[K + UE]) : out.ext_hi[K];
    const double b = union_of_strips ? std::min(out.core_lo[K - UE], out.core_lo[K + UE]) : out.ext_lo[K];
    c.opening = a - b + 2 * gr.jaw_clearance_mm;
    if (c.opening > gr.max_opening_mm) continue;
    out.any_fits = true;
    c.uc = (a + b) / 2, c.vc = pr.v_at(k);
    // A position that could not enter the direction's best even with a
    // contact along the whole jaw and no gap is not looked at further.
    if (out.cands.size() - first >= static_cast<std::size_t>(prm.per_direction) &&
        rate_bound(c, cu, cv, gr, prm) <= out.cands.back().score)
      continue;
    if (!detail::contact_interval(pr, k - H, k + H, true, c.face_hi, prm.compliance_mm, c.c_lo[0], c.c_hi[0]) ||
        !detail::contact_interval(pr, k - H, k + H, false, c.face_lo, prm.compliance_mm, c.c_lo[1], c.c_hi[1]))
      continue;
    // Bins are counted whole; the contact is at least one bin shorter.
    c.contact = std::min(c.c_hi[0] - c.c_lo[0], c.c_hi[1] - c.c_lo[1]) - prm.bin_mm;
    longest = std::max(longest, c.contact);
    if (c.contact < prm.min_contact_mm) continue;
    out.any_long = true;
    const double gap = std::max({0.0, c.c_lo[0] - c.c_hi[1], c.c_lo[1] - c.c_hi[0]});
    if (gap > prm.friction_share * gr.friction * c.width) continue;
    out.any_antipodal = true;
    const double reach_v = gr.jaw_length_mm / 2 + prm.jaw_end_margin_mm + prm.obstacle_margin_mm;
    const double reach_u = c.opening / 2 + gr.jaw_thickness_mm + prm.obstacle_margin_mm;
    const bool blocked = std::any_of(out.q.begin(), out.q.end(), [&](const Pt& p) {
      return std::fabs(p.y - c.vc) <= reach_v && std::fabs(p.x - c.uc) <= reach_u;
    });
    if (blocked) continue;
    c.score = rate(c, gap, cu, cv, gr, prm);
    keep_best(out.cands, first, c, prm.per_direction);
  }
  out.near_miss.emplace_back(longest, theta);
}

bool near(const Candidate& a, const Candidate& b, double yaw_tol, double mm_tol) {
  const double dyaw = std::fabs(std::remainder(a.theta - b.theta, CV_PI));
  if (dyaw >= yaw_tol) return false;
  const Dir da(a.theta), db(b.theta);
  const double ax = a.uc * da.c - a.vc * da.s, ay = a.uc * da.s + a.vc * da.c;
  const double bx = b.uc * db.c - b.vc * db.s, by = b.uc * db.s + b.vc * db.c;
  return std::hypot(ax - bx, ay - by) < mm_tol;
}

/// Closing directions already scanned, in buckets of a quarter degree: a
/// direction within a bucket of one scanned is not scanned again.
class ScannedDirections {
 public:
  static constexpr int kBuckets = 720;
  static int bucket(double t) {
    const int b = static_cast<int>(std::lround(t / CV_PI * kBuckets)) % kBuckets;
    return b < 0 ? b + kBuckets : b;
  }
  [[nodiscard]] bool near(double t) const {
    const int b = bucket(t);
    return seen_[static_cast<std::size_t>(b)] || seen_[static_cast<std::size_t>((b + 1) % kBuckets)] ||
           seen_[static_cast<std::size_t>((b + kBuckets - 1) % kBuckets)];
  }
  void add(double t) { seen_[static_cast<std::size_t>(bucket(t))] = true; }

 private:
  std::vector<bool> seen_ = std::vector<bool>(kBuckets, false);
};

}  // namespace

namespace {

/// The contact lengths of a grasp at centre (x, y), closing along theta, on
/// the raw contour `R` pushed out by `bias` along the closing direction:
/// each jaw's face is the outermost pixel inside its opening, and its
/// contact the extent along the jaw of the pixels within `pads` of it.
std::array<double, 2> raw_contact(const std::vector<Pt>& R, double x, double y, double theta, double opening,
                                  const core::Gripper& gr, double bias, double pads) {
  const Dir d(theta);
  const double uo = d.u(Pt{x, y}), vo = d.v(Pt{x, y});
  const double half = opening / 2, hl = gr.jaw_length_mm / 2;
  double face[2] = {-kInf, kInf};  // + side, - side
  for (const Pt& p : R) {
    const double u = d.u(p) - uo;
    if (std::fabs(d.v(p) - vo) > hl) continue;
    if (u + bias <= half) face[0] = std::max(face[0], u + bias);
    if (u - bias >= -half) face[1] = std::min(face[1], u - bias);
  }
  double lo[2] = {kInf, kInf}, hi[2] = {-kInf, -kInf};
  for (const Pt& p : R) {
    const double u = d.u(p) - uo, v = d.v(p) - vo;
    if (std::fabs(v) > hl) continue;
    const bool on[2] = {u + bias >= face[0] - pads && u + bias <= half, u - bias <= face[1] + pads && u - bias >= -half};
    for (int s = 0; s < 2; ++s)
      if (on[s]) lo[s] = std::min(lo[s], v), hi[s] = std::max(hi[s], v);
  }
  return {std::max(0.0, hi[0] - lo[0]), std::max(0.0, hi[1] - lo[1])};
}

// One plan() call's state: the outline in table millimetres, the neighbours,
// the candidates found and the best distinct ones checked.
struct Planning {
  const AntipodalParams& prm;
  const core::Gripper& gripper;
  const vision::Camera& camera;
  std::vector<Pt> S, P, Q, R;  // searched outline, the same resampled densely (the checks), neighbours, raw contour
  Pt centroid;
  Search search;
  ScannedDirections scanned;
  std::vector<Candidate> best;
  std::vector<Pt> nearP, nearQ, nearR, strip;
  std::size_t next = 0;  // the next candidate the robustness batches look at

  bool prepare(const vision::ObjectModel& object, const Outlines& obstacles);
  void search_directions(const vision::ObjectModel& object);
  void robustness(Candidate& c);
  bool clear_raw_contour(Candidate& c) const;
  bool check_batches();
  void search_everywhere();
  [[nodiscard]] Grasp to_grasp(const Candidate& c) const;
};

// The object's outline as the search sees it: the contour simplified
// (Douglas-Peucker, which removes the pixel staircase but keeps corners)
// and pushed out with mitred corners. Contour pixels sit about half a pixel
// inside the 50 % edge, and a sharp tip loses more: where it is thinner
// than a pixel it is not segmented at all. A mitred offset by r moves a
// straight edge by r and a corner of angle a by r / sin(a / 2), which is
// about what the segmentation cut off, so spikes get their tips back.
bool Planning::prepare(const vision::ObjectModel& object, const Outlines& obstacles) {
  const std::vector<cv::Point2d> grown =
      detail::fitted_outline(object.contour, {prm.simplify_px, prm.fit_px, prm.edge_bias_px, prm.mitre_limit});
  if (grown.size() < 3) return false;
  for (const cv::Point2d& q : grown) {
    const Eigen::Vector2d t = camera.pixel_to_table({q.x, q.y});
    S.push_back({t.x(), t.y()});
  }
  for (std::size_t i = 0; i < S.size(); ++i) {
    const Pt& a = S[i];
    const Pt& b = S[(i + 1) % S.size()];
    const int n = std::max(1, static_cast<int>(std::ceil(std::hypot(b.x - a.x, b.y - a.y) / prm.check_spacing_mm)));
    for (int k = 0; k < n; ++k) P.push_back({a.x + (b.x - a.x) * k / n, a.y + (b.y - a.y) * k / n});
  }
  const cv::Moments m = cv::moments(object.contour);
  if (m.m00 <= 0) return false;
  const Eigen::Vector2d t = camera.pixel_to_table({m.m10 / m.m00, m.m01 / m.m00});
  centroid = {t.x(), t.y()};
  for (const auto& outline : obstacles)
    for (const cv::Point& q : outline) {
      const Eigen::Vector2d o = camera.pixel_to_table({q.x, q.y});
      Q.push_back({o.x(), o.y()});
    }
  R.reserve(object.contour.size());
  for (const cv::Point& q : object.contour) {
    const Eigen::Vector2d o = camera.pixel_to_table({q.x, q.y});
    R.push_back({o.x(), o.y()});
  }
  return true;
}

// Directions: a coarse fan, plus the normals of the outline's straight
// stretches (a jaw flush on one touches it along its whole length: the
// antipodal sampler's contact normals); then the best few refined, and
// where fewer pass, the directions that came closest.
void Planning::search_directions(const vision::ObjectModel& object) {
  std::vector<double> dirs;
  const auto add_dir = [&](double t) {
    t = std::fmod(std::fmod(t, CV_PI) + CV_PI, CV_PI);
    if (!scanned.near(t)) {
      dirs.push_back(t);
      scanned.add(t);
    }
  };
  const int coarse = std::max(1, static_cast<int>(std::lround(180 / prm.coarse_step_deg)));
  for (int i = 0; i < coarse; ++i) add_dir(CV_PI * i / coarse);
  std::vector<cv::Point> stretches;
  cv::approxPolyDP(object.contour, stretches, prm.stretch_simplify_px, true);
  for (std::size_t i = 0; i < stretches.size(); ++i) {
    const Eigen::Vector2d a = camera.pixel_to_table({stretches[i].x, stretches[i].y});
    const Eigen::Vector2d b = camera.pixel_to_table({stretches[(i + 1) % stretches.size()].x, stretches[(i + 1) % stretches.size()].y});
    if ((b - a).norm() >= prm.stretch_min_mm) add_dir(std::atan2(b.y() - a.y(), b.x() - a.x()) + CV_PI / 2);
  }
  for (double t : dirs) scan_direction(t, S, Q, centroid, gripper, prm, search);
  std::stable_sort(search.cands.begin(), search.cands.end(), [](const Candidate& a, const Candidate& b) { return a.score > b.score; });
  std::vector<double> refined;
  const auto refine = [&](double t) {
    if (static_cast<int>(refined.size()) < prm.fine_directions &&
        std::none_of(refined.begin(), refined.end(), [&](double x) { return std::fabs(std::remainder(x - t, CV_PI)) < 1e-9; }))
      refined.push_back(t);
  };
  for (const Candidate& c : search.cands) refine(c.theta);
  std::stable_sort(search.near_miss.begin(), search.near_miss.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  for (const auto& [contact, t] : search.near_miss) refine(t);
  const int fine = std::max(0, static_cast<int>(std::floor(prm.coarse_step_deg / 2 / prm.fine_step_deg)));
  for (double t : refined)
    for (int j = -fine; j <= fine; ++j)
      if (j != 0) {
        const double u = std::fmod(t + j * prm.fine_step_deg * kDeg + CV_PI, CV_PI);
        scanned.add(u);
        scan_direction(u, S, Q, centroid, gripper, prm, search);
      }
  std::stable_sort(search.cands.begin(), search.cands.end(), [](const Candidate& a, const Candidate& b) { return a.score > b.score; });
}

// The share of perturbed grasps (yaw, along, across the jaws) that still hold on the model.
void Planning::robustness(Candidate& c) {
  const Dir d(c.theta);
  // Only what lies under the jaws' strip can decide a perturbed grasp: the
  // candidate's strip widened by the perturbations, a point turned by the
  // yaw moving by its distance times sin(yaw) (and half a millimetre spare).
  const double turn = std::sin(std::fabs(prm.perturb_yaw_deg) * kDeg);
  const double reach_u = c.opening / 2 + gripper.jaw_thickness_mm + prm.perturb_across_mm + 0.5;
  const double reach_v = gripper.jaw_length_mm / 2 + prm.perturb_along_mm + 0.5;
  const auto close = [&](const Pt& p) {
    const double du = std::fabs(d.u(p) - c.uc), dv = std::fabs(d.v(p) - c.vc);
    return du <= reach_u + (reach_v + 1) * turn && dv <= reach_v + (du + prm.perturb_across_mm) * turn;
  };
  nearP.clear();
  nearQ.clear();
  std::copy_if(P.begin(), P.end(), std::back_inserter(nearP), close);
  std::copy_if(Q.begin(), Q.end(), std::back_inserter(nearQ), close);
  nearR.clear();
  std::copy_if(R.begin(), R.end(), std::back_inserter(nearR), close);
  const double raw_bias = prm.edge_bias_px * camera.mm_per_pixel();
  double holds = 0;
  int tried = 0;
  const auto variant = [&](double dyaw, double dv, double du) {
    const double x = (c.uc + du) * d.c - (c.vc + dv) * d.s, y = (c.uc + du) * d.s + (c.vc + dv) * d.c;
    // Turning the gripper about its centre is the modeller's yaw error.
    Check k = check_on_model(nearP, nearQ, x, y, c.theta + dyaw, c.opening, gripper, prm.check_pads_mm, prm.check_contact_mm, strip);
    if (k.holds) {  // the pixels must show the contact too, where the fitted lines cut a bump off
      const auto raw = raw_contact(nearR, x, y, c.theta + dyaw, c.opening, gripper, raw_bias, prm.check_pads_mm);
      k.holds = std::min(raw[0], raw[1]) >= prm.raw_contact_mm;
    }
    // A variant that holds counts fully once its shorter contact has
    // margin_mm to spare, partly below that (how far it is from failing).
    if (k.holds)
      holds += prm.contact_margin_mm <= 0 ? 1.0
               : std::clamp(0.5 + 0.5 * (std::min(k.contact[0], k.contact[1]) - prm.check_contact_mm) / prm.contact_margin_mm, 0.5, 1.0);
    ++tried;
  };
  for (double dyaw : {-prm.perturb_yaw_deg, 0.0, prm.perturb_yaw_deg})
    for (double dv : {-prm.perturb_along_mm, 0.0, prm.perturb_along_mm}) variant(dyaw * kDeg, dv, 0);
  variant(0, 0, -prm.perturb_across_mm);
  variant(0, 0, prm.perturb_across_mm);
  c.robustness = holds / tried;
}

// The searched outline is fitted lines: where the pixels scatter (noise,
// texture at the edge) some lie outside it. The open jaws must clear the
// contour itself, so each candidate that reaches the checks has its
// opening widened (and centre moved) until the raw contour, pushed out by
// edge_bias_px, clears the jaws with jaw_end_margin_mm beyond their ends;
// a candidate that then no longer fits the gripper is dropped.
bool Planning::clear_raw_contour(Candidate& c) const {
  const double raw_bias = prm.edge_bias_px * camera.mm_per_pixel();
  const Dir d(c.theta);
  const double reach_v = gripper.jaw_length_mm / 2 + prm.jaw_end_margin_mm;
  double a = c.uc + (c.opening / 2 - gripper.jaw_clearance_mm), b = c.uc - (c.opening / 2 - gripper.jaw_clearance_mm);
  for (const Pt& p : R) {
    if (std::fabs(d.v(p) - c.vc) > reach_v) continue;
    const double u = d.u(p);
    a = std::max(a, u + raw_bias);
    b = std::min(b, u - raw_bias);
  }
  const double opening = a - b + 2 * gripper.jaw_clearance_mm;
  if (opening > gripper.max_opening_mm) return false;
  c.uc = (a + b) / 2;
  c.opening = opening;
  return true;
}

// Robustness of the best distinct candidates, a batch at a time: when no
// candidate of a batch is robust, the next batch is checked too (hard
// objects admit few good grasps, and the score alone does not find them).
bool Planning::check_batches() {
  for (int batch = 0; batch < prm.robust_batches; ++batch) {
    const std::size_t before = best.size();
    for (; next < search.cands.size() && best.size() < before + static_cast<std::size_t>(prm.robust_candidates); ++next) {
      Candidate c = search.cands[next];
      if (std::none_of(best.begin(), best.end(), [&](const Candidate& b) { return near(b, c, prm.duplicate_yaw_deg * kDeg, prm.duplicate_mm); }) &&
          clear_raw_contour(c))
        best.push_back(c);
    }
    bool robust = false;
    for (std::size_t i = before; i < best.size(); ++i) {
      robustness(best[i]);
      robust = robust || best[i].robustness >= prm.robust_enough;
    }
    if (robust || next >= search.cands.size()) return true;
  }
  return false;
}

// Still nothing robust: a hard object. Search every direction at the fine
// step and check what that adds.
void Planning::search_everywhere() {
  const std::size_t old = search.cands.size();
  const int all = std::max(1, static_cast<int>(std::lround(180 / prm.fine_step_deg)));
  for (int i = 0; i < all; ++i) {
    const double t = CV_PI * i / all;
    if (!scanned.near(t))
      scan_direction(t, S, Q, centroid, gripper, prm, search);
  }
  std::stable_sort(search.cands.begin() + static_cast<std::ptrdiff_t>(old), search.cands.end(),
                   [](const Candidate& a, const Candidate& b) { return a.score > b.score; });
  next = old;
  check_batches();
}

Grasp Planning::to_grasp(const Candidate& c) const {
  const Dir d(c.theta);
  const auto table = [&d](double u, double v) { return Eigen::Vector2d(u * d.c - v * d.s, u * d.s + v * d.c); };
  Grasp g;
  const Eigen::Vector2d centre = table(c.uc, c.vc);
  g.x_mm = centre.x();
  g.y_mm = centre.y();
  g.yaw = c.theta;
  g.width_mm = c.width;
  g.opening_mm = c.opening;
  g.contact_mm = c.contact;
  for (int s = 0; s < 2; ++s) {
    const double face = s == 0 ? c.face_hi : c.face_lo;
    const Eigen::Vector2d a = table(face, c.c_lo[s]), b = table(face, c.c_hi[s]);
    g.regions_mm[static_cast<std::size_t>(s)] = Segment2{a.x(), a.y(), b.x(), b.y()};
    const Eigen::Vector2d pa = camera.table_to_pixel(a), pb = camera.table_to_pixel(b);
    g.regions_px[static_cast<std::size_t>(s)] = Segment2{pa.x(), pa.y(), pb.x(), pb.y()};
  }
  g.score_length = std::min(1.0, c.contact / gripper.jaw_length_mm);
  g.score_clearance = std::clamp((gripper.max_opening_mm - c.opening) / gripper.max_opening_mm, 0.0, 1.0);
  const double dc = std::hypot(centre.x() - centroid.x, centre.y() - centroid.y) / prm.centroid_sigma_mm;
  g.score_centroid = std::exp(-dc * dc);
  g.score = c.score;
  g.robustness = c.robustness;
  return g;
}

}  // namespace

PlanResult AntipodalPlanner::plan(const vision::ObjectModel& object, const Outlines& obstacles, const vision::Camera& camera,
                                  const core::Gripper& gripper) const {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  PlanResult res;
  if (object.contour.size() < 3) return res;  // no_contour
  Planning pl{params_, gripper, camera, {}, {}, {}, {}, {}, {}, {}, {}, {}, {}, {}, {}, 0};
  if (!pl.prepare(object, obstacles)) return res;
  pl.search_directions(object);
  const Search& search = pl.search;
  res.candidates = static_cast<int>(search.cands.size());
  const auto t1 = Clock::now();
  res.timings.pairing_us = std::chrono::duration<double, std::micro>(t1 - t0).count();
  if (search.cands.empty()) {
    res.status = !search.any_fits || !search.whole_fits ? PlanStatus::too_wide
                 : !search.any_long      ? PlanStatus::edges_too_short
                 : !search.any_antipodal ? PlanStatus::no_parallel_pair
                                         : PlanStatus::collision;
    return res;
  }
  pl.check_batches();
  const auto robust = [&](const Candidate& c) { return c.robustness >= params_.robust_enough; };
  if (std::none_of(pl.best.begin(), pl.best.end(), robust)) pl.search_everywhere();
  std::stable_sort(pl.best.begin(), pl.best.end(), [](const Candidate& a, const Candidate& b) {
    return a.robustness + 0.3 * a.score > b.robustness + 0.3 * b.score;
  });
  res.timings.refine_us = std::chrono::duration<double, std::micro>(Clock::now() - t1).count();
  for (const Candidate& c : pl.best) {
    if (static_cast<int>(res.grasps.size()) >= params_.max_grasps) break;
    res.grasps.push_back(pl.to_grasp(c));
  }
  res.status = PlanStatus::ok;
  return res;
}

}  // namespace graspack::grasp
