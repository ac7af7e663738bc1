#include "graspack/grasp/evaluate.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>

namespace graspack::grasp {
namespace {

struct P2 {
  double u, v;
};
using Poly = std::vector<P2>;

/// Sutherland-Hodgman clip against u >= a (sign +1) or u <= a (sign -1) on
/// axis 0 (u) or 1 (v). The window is convex, so non-convex polygons clip
/// correctly (degenerate connecting edges have no area).
Poly clip(const Poly& in, int axis, double a, int sign) {
  Poly out;
  const auto coord = [axis](const P2& p) { return axis == 0 ? p.u : p.v; };
  const auto inside = [&](const P2& p) { return sign * (coord(p) - a) >= 0; };
  for (std::size_t i = 0; i < in.size(); ++i) {
    const P2& p = in[i];
    const P2& q = in[(i + 1) % in.size()];
    const bool ip = inside(p), iq = inside(q);
    if (ip) out.push_back(p);
    if (ip != iq) {
      const double t = (a - coord(p)) / (coord(q) - coord(p));
      out.push_back({p.u + t * (q.u - p.u), p.v + t * (q.v - p.v)});
    }
  }
  return out;
}

Poly clip_box(Poly p, double u0, double u1, double v0, double v1) {
  p = clip(p, 0, u0, +1);
  if (!p.empty()) p = clip(p, 0, u1, -1);
  if (!p.empty()) p = clip(p, 1, v0, +1);
  if (!p.empty()) p = clip(p, 1, v1, -1);
  return p;
}

double area(const Poly& p) {
  double a = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const P2& s = p[i];
    const P2& t = p[(i + 1) % p.size()];
    a += s.u * t.v - t.u * s.v;
  }
  return std::fabs(a) / 2;
}

constexpr double kAreaEps = 1e-6;  // mm^2: below this a clip is a touch, not an overlap
constexpr double kBig = 1e6;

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
  // Grasp frame: u along the closing direction, v along the jaws.
  const double cu = std::cos(g.yaw), su = std::sin(g.yaw);
  const auto to_frame = [&](const Eigen::Vector2d& p) {
    const double x = p.x() - g.x_mm, y = p.y() - g.y_mm;
    return P2{x * cu + y * su, -x * su + y * cu};
  };
  std::vector<std::vector<Poly>> shapes;
  for (const auto& o : objects) {
    std::vector<Poly> parts;
    for (const auto& part : o.parts) {
      Poly q;
      for (const auto& v : part) q.push_back(to_frame(v));
      parts.push_back(std::move(q));
    }
    shapes.push_back(std::move(parts));
  }
  const double half_open = g.opening_mm / 2, T = gr.jaw_thickness_mm, hl = gr.jaw_length_mm / 2;
  // Objects under the target (earlier and overlapping it) are below the jaws.
  std::vector<bool> below(shapes.size(), false);
  for (std::size_t i = 0; i < static_cast<std::size_t>(target) && i < shapes.size(); ++i)
    for (const Poly& p : shapes[i])
      for (const Poly& t : shapes[static_cast<std::size_t>(target)]) {
        double u0 = kBig, u1 = -kBig, v0 = kBig, v1 = -kBig;
        for (const P2& q : t) {
          u0 = std::min(u0, q.u);
          u1 = std::max(u1, q.u);
          v0 = std::min(v0, q.v);
          v1 = std::max(v1, q.v);
        }
        // Overlap with the target's bounding box in the grasp frame (a conservative "lies under").
        if (area(clip_box(p, u0, u1, v0, v1)) > kAreaEps) below[i] = true;
      }
  // 1. Descent: the open jaws against every object.
  for (std::size_t i = 0; i < shapes.size(); ++i)
    if (!below[i])
      for (const Poly& p : shapes[i])
      for (int s : {+1, -1}) {
        const double u0 = s > 0 ? half_open : -half_open - T, u1 = s > 0 ? half_open + T : -half_open;
        if (area(clip_box(p, u0, u1, -hl, hl)) > kAreaEps) {
          ev.outcome = Outcome::collision_on_descent;
          ev.collided_with = static_cast<int>(i);
          return ev;
        }
      }
  // 2. Closing: each jaw sweeps the strip |v| <= hl from the open position inwards.
  double contact_u[2] = {0, 0};
  for (int side = 0; side < 2; ++side) {
    const int s = side == 0 ? +1 : -1;
    double first = -kBig;  // the first thing the jaw meets, as s * u (larger = met earlier)
    int first_obj = -1;
    for (std::size_t i = 0; i < shapes.size(); ++i)
      for (const Poly& p : below[i] ? std::vector<Poly>{} : shapes[i]) {
        const Poly c = clip_box(p, s > 0 ? -kBig : -half_open, s > 0 ? half_open : kBig, -hl, hl);
        if (area(c) <= kAreaEps) continue;
        for (const P2& q : c)
          if (s * q.u > first) {
            first = s * q.u;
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
  // 3. Contact intervals along the jaws.
  double lo[2], hi[2];
  for (int side = 0; side < 2; ++side) {
    const int s = side == 0 ? +1 : -1;
    lo[side] = kBig;
    hi[side] = -kBig;
    const double face = contact_u[side];
    for (const Poly& p : shapes[static_cast<std::size_t>(target)]) {
      const Poly c = s > 0 ? clip_box(p, face - ep.compliance_mm, face, -hl, hl)
                           : clip_box(p, face, face + ep.compliance_mm, -hl, hl);
      if (area(c) <= kAreaEps) continue;
      for (const P2& q : c) {
        lo[side] = std::min(lo[side], q.v);
        hi[side] = std::max(hi[side], q.v);
      }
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
