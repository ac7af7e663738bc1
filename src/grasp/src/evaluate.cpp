#include "graspack/grasp/evaluate.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>
#include <opencv2/imgproc.hpp>

#include "exact_region.hpp"

namespace graspack::grasp {
namespace {

using detail::ExactRegion;

// Far enough to stand for "unbounded" in a window: larger than any table.
constexpr double kFar = 1e4;

/// The grasp frame: u along the closing direction, v along the jaws, origin
/// at the gripper centre.
struct Frame {
  Eigen::Vector2d o, eu, ev;
  Frame(const Grasp& g) : o(g.x_mm, g.y_mm), eu(std::cos(g.yaw), std::sin(g.yaw)), ev(-std::sin(g.yaw), std::cos(g.yaw)) {}
  [[nodiscard]] double u(const Eigen::Vector2d& p) const { return (p - o).dot(eu); }
  [[nodiscard]] double v(const Eigen::Vector2d& p) const { return (p - o).dot(ev); }
  /// The window u0 <= u <= u1, v0 <= v <= v1 in table millimetres.
  [[nodiscard]] std::array<Eigen::Vector2d, 4> window(double u0, double u1, double v0, double v1) const {
    const auto at = [&](double u, double v) -> Eigen::Vector2d { return o + u * eu + v * ev; };
    return {at(u0, v0), at(u1, v0), at(u1, v1), at(u0, v1)};
  }
};

}  // namespace

std::string_view name(Outcome o) {
  switch (o) {
    case Outcome::success: return "success";
    case Outcome::collision_on_descent: return "collision_on_descent";
    case Outcome::no_contact: return "no_contact";
    case Outcome::too_wide: return "too_wide";
    case Outcome::not_antipodal: return "not_antipodal";
    case Outcome::contact_too_short: return "contact_too_short";
  }
  return "?";
}

const std::vector<Outcome>& all_outcomes() {
  static const std::vector<Outcome> all = {Outcome::success, Outcome::collision_on_descent, Outcome::no_contact,
                                           Outcome::too_wide, Outcome::not_antipodal, Outcome::contact_too_short};
  return all;
}

namespace {

/// One grasp's simulation: the jaws descend open, close, and hold the target.
struct GraspSimulation {
  const Frame f;
  const std::vector<ExactRegion> regions;
  const std::size_t target;
  const double half_open, jaw_thickness, half_length;
  std::vector<bool> below;  // objects under the target, beneath the jaws

  GraspSimulation(const Grasp& g, const std::vector<vision::TruthObject>& objects, int target_index, const Gripper& gr)
      : f(g),
        regions(exact_regions(objects)),
        target(static_cast<std::size_t>(target_index)),
        half_open(g.opening_mm / 2),
        jaw_thickness(gr.jaw_thickness_mm),
        half_length(gr.jaw_length_mm / 2),
        below(objects_below(objects)) {}

  static std::vector<ExactRegion> exact_regions(const std::vector<vision::TruthObject>& objects) {
    std::vector<ExactRegion> r;
    r.reserve(objects.size());
    for (const auto& o : objects) r.emplace_back(o.parts, o.holes);
    return r;
  }

  /// Objects under the target (earlier and overlapping it) are below the
  /// jaws: those overlapping the target's bounding box in the grasp frame (a
  /// conservative "lies under").
  [[nodiscard]] std::vector<bool> objects_below(const std::vector<vision::TruthObject>& objects) const {
    double u0 = kFar, u1 = -kFar, v0 = kFar, v1 = -kFar;
    for (const auto& part : objects[target].parts)
      for (const auto& p : part) {
        u0 = std::min(u0, f.u(p)), u1 = std::max(u1, f.u(p));
        v0 = std::min(v0, f.v(p)), v1 = std::max(v1, f.v(p));
      }
    std::vector<bool> b(objects.size(), false);
    for (std::size_t i = 0; i < target && i < objects.size(); ++i) b[i] = !regions[i].clip(f.window(u0, u1, v0, v1)).empty();
    return b;
  }

  /// 1. Descent: the first object either open jaw meets, or -1.
  [[nodiscard]] int descent_collision() const {
    for (std::size_t i = 0; i < regions.size(); ++i)
      if (!below[i])
        for (int s : {+1, -1}) {
          const double u0 = s > 0 ? half_open : -half_open - jaw_thickness;
          const double u1 = s > 0 ? half_open + jaw_thickness : -half_open;
          if (!regions[i].clip(f.window(u0, u1, -half_length, half_length)).empty()) return static_cast<int>(i);
        }
    return -1;
  }

  /// 2. Closing: the jaw on side `s` sweeps the strip |v| <= half length from
  /// the open position inwards and stops at the first point it meets; the
  /// object it meets (-1: none) and where, as u.
  [[nodiscard]] std::pair<int, double> first_contact(int s) const {
    double first = -kFar;  // as s * u: larger = met earlier
    int first_obj = -1;
    const auto swept = s > 0 ? f.window(-kFar, half_open, -half_length, half_length)
                             : f.window(-half_open, kFar, -half_length, half_length);
    for (std::size_t i = 0; i < regions.size(); ++i) {
      if (below[i]) continue;
      for (const auto& q : regions[i].clip(swept))
        if (s * f.u(q) > first) first = s * f.u(q), first_obj = static_cast<int>(i);
    }
    return {first_obj, s * first};
  }

  /// 3. The target's extent along the jaw closed at `face` on `side`, within
  /// the pads' compliance: {lo, hi} in v.
  [[nodiscard]] std::pair<double, double> contact_interval(int side, double face, double compliance) const {
    double lo = kFar, hi = -kFar;
    const auto band = side == 0 ? f.window(face - compliance, face, -half_length, half_length)
                                : f.window(face, face + compliance, -half_length, half_length);
    for (const auto& q : regions[target].clip(band)) lo = std::min(lo, f.v(q)), hi = std::max(hi, f.v(q));
    return {lo, hi};
  }
};

}  // namespace

Evaluation evaluate_grasp(const Grasp& g, const std::vector<vision::TruthObject>& objects, int target,
                          const Gripper& gr, const EvalParams& ep) {
  Evaluation ev;
  const GraspSimulation sim(g, objects, target, gr);
  const auto fail = [&](Outcome o, int with = -1) {
    ev.outcome = o;
    ev.collided_with = with;
    return ev;
  };
  if (const int hit = sim.descent_collision(); hit >= 0) return fail(Outcome::collision_on_descent, hit);
  double contact_u[2] = {0, 0};
  for (int side = 0; side < 2; ++side) {
    const auto [obj, u] = sim.first_contact(side == 0 ? +1 : -1);
    if (obj < 0) return fail(Outcome::no_contact);
    if (obj != target) return fail(Outcome::collision_on_descent, obj);
    contact_u[side] = u;
  }
  ev.final_width_mm = contact_u[0] - contact_u[1];
  ev.centre_offset_mm = -(contact_u[0] + contact_u[1]) / 2;
  if (ev.final_width_mm > gr.max_opening_mm) return fail(Outcome::too_wide);
  double lo[2], hi[2];
  for (int side = 0; side < 2; ++side) {
    std::tie(lo[side], hi[side]) = sim.contact_interval(side, contact_u[side], ep.compliance_mm);
    ev.contact_mm[side] = std::max(0.0, hi[side] - lo[side]);
  }
  const double gap = std::max({0.0, lo[0] - hi[1], lo[1] - hi[0]});
  if (gap > gr.friction * ev.final_width_mm) return fail(Outcome::not_antipodal);
  if (std::min(ev.contact_mm[0], ev.contact_mm[1]) < ep.min_contact_mm) return fail(Outcome::contact_too_short);
  ev.outcome = Outcome::success;
  return ev;
}

CornellResult cornell(const Grasp& g, const vision::TruthObject& t, const Gripper& gr) {
  CornellResult r;
  r.yaw_err_deg = 180;
  const auto rect = [](double x, double y, double yaw, double across, double along) {
    return cv::RotatedRect(cv::Point2f(static_cast<float>(x), static_cast<float>(y)),
                           cv::Size2f(static_cast<float>(across), static_cast<float>(along)),
                           static_cast<float>(yaw * 180 / CV_PI));
  };
  const cv::RotatedRect mine = rect(g.x_mm, g.y_mm, g.yaw, g.opening_mm, gr.jaw_length_mm);
  std::vector<std::pair<double, double>> truth;  // yaw, opening
  truth.emplace_back(t.box_angle + CV_PI / 2, t.box_h + 2 * gr.jaw_clearance_mm);
  if (t.box_w + 2 * gr.jaw_clearance_mm <= gr.max_opening_mm) truth.emplace_back(t.box_angle, t.box_w + 2 * gr.jaw_clearance_mm);
  for (const auto& [yaw, opening] : truth) {
    const double d = std::fabs(std::remainder(g.yaw - yaw, CV_PI)) * 180 / CV_PI;
    r.yaw_err_deg = std::min(r.yaw_err_deg, d);
    const cv::RotatedRect gt = rect(t.box_cx, t.box_cy, yaw, opening, gr.jaw_length_mm);
    std::vector<cv::Point2f> inter;
    double iou = 0;
    if (cv::rotatedRectangleIntersection(mine, gt, inter) != cv::INTERSECT_NONE && inter.size() >= 3) {
      std::vector<cv::Point2f> hull;
      cv::convexHull(inter, hull);
      const double a = cv::contourArea(hull);
      iou = a / (mine.size.area() + gt.size.area() - a);
    }
    r.best_iou = std::max(r.best_iou, iou);
    r.match = r.match || (iou > 0.25 && d <= 30);
  }
  return r;
}

}  // namespace graspack::grasp
