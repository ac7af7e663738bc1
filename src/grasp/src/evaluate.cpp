#include "graspack/grasp/evaluate.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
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

Evaluation evaluate_grasp(const Grasp& g, const std::vector<vision::TruthObject>& objects, int target,
                          const Gripper& gr, const EvalParams& ep) {
  Evaluation ev;
  const Frame f(g);
  std::vector<ExactRegion> regions;
  regions.reserve(objects.size());
  for (const auto& o : objects) regions.emplace_back(o.parts, o.holes);
  const auto t = static_cast<std::size_t>(target);
  const double half_open = g.opening_mm / 2, T = gr.jaw_thickness_mm, hl = gr.jaw_length_mm / 2;
  // Objects under the target (earlier and overlapping it) are below the jaws:
  // those overlapping the target's bounding box in the grasp frame (a
  // conservative "lies under").
  double tu0 = kFar, tu1 = -kFar, tv0 = kFar, tv1 = -kFar;
  for (const auto& part : objects[t].parts)
    for (const auto& p : part) {
      tu0 = std::min(tu0, f.u(p));
      tu1 = std::max(tu1, f.u(p));
      tv0 = std::min(tv0, f.v(p));
      tv1 = std::max(tv1, f.v(p));
    }
  std::vector<bool> below(objects.size(), false);
  for (std::size_t i = 0; i < t && i < objects.size(); ++i) below[i] = !regions[i].clip(f.window(tu0, tu1, tv0, tv1)).empty();
  // 1. Descent: the open jaws against every object.
  for (std::size_t i = 0; i < objects.size(); ++i)
    if (!below[i])
      for (int s : {+1, -1}) {
        const double u0 = s > 0 ? half_open : -half_open - T, u1 = s > 0 ? half_open + T : -half_open;
        if (!regions[i].clip(f.window(u0, u1, -hl, hl)).empty()) {
          ev.outcome = Outcome::collision_on_descent;
          ev.collided_with = static_cast<int>(i);
          return ev;
        }
      }
  // 2. Closing: each jaw sweeps the strip |v| <= hl from the open position
  // inwards and stops at the first point it meets.
  double contact_u[2] = {0, 0};
  for (int side = 0; side < 2; ++side) {
    const int s = side == 0 ? +1 : -1;
    double first = -kFar;  // as s * u: larger = met earlier
    int first_obj = -1;
    const auto swept = s > 0 ? f.window(-kFar, half_open, -hl, hl) : f.window(-half_open, kFar, -hl, hl);
    for (std::size_t i = 0; i < objects.size(); ++i) {
      if (below[i]) continue;
      for (const auto& q : regions[i].clip(swept))
        if (s * f.u(q) > first) {
          first = s * f.u(q);
          first_obj = static_cast<int>(i);
        }
    }
    if (first_obj < 0) {
      ev.outcome = Outcome::no_contact;
      return ev;
    }
    if (first_obj != target) {
      ev.outcome = Outcome::collision_on_descent;
      ev.collided_with = first_obj;
      return ev;
    }
    contact_u[side] = s * first;
  }
  ev.final_width_mm = contact_u[0] - contact_u[1];
  ev.centre_offset_mm = -(contact_u[0] + contact_u[1]) / 2;
  if (ev.final_width_mm > gr.max_opening_mm) {
    ev.outcome = Outcome::too_wide;
    return ev;
  }
  // 3. Contact intervals along the jaws: the target within the pads'
  // compliance of each closed face.
  double lo[2], hi[2];
  for (int side = 0; side < 2; ++side) {
    const double face = contact_u[side];
    lo[side] = kFar;
    hi[side] = -kFar;
    const auto band = side == 0 ? f.window(face - ep.compliance_mm, face, -hl, hl) : f.window(face, face + ep.compliance_mm, -hl, hl);
    for (const auto& q : regions[t].clip(band)) {
      lo[side] = std::min(lo[side], f.v(q));
      hi[side] = std::max(hi[side], f.v(q));
    }
    ev.contact_mm[side] = std::max(0.0, hi[side] - lo[side]);
  }
  const double gap = std::max({0.0, lo[0] - hi[1], lo[1] - hi[0]});
  if (gap > gr.friction * ev.final_width_mm) {
    ev.outcome = Outcome::not_antipodal;
    return ev;
  }
  if (std::min(ev.contact_mm[0], ev.contact_mm[1]) < ep.min_contact_mm) {
    ev.outcome = Outcome::contact_too_short;
    return ev;
  }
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
