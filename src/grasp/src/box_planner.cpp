#include "graspack/grasp/box_planner.hpp"

#include <cmath>

namespace graspack::grasp {

PlanResult BoxPlanner::plan(const vision::ObjectModel& object, const Outlines& obstacles, const vision::Camera& camera,
                            const core::Gripper& gripper) const {
  PlanResult res;
  if (object.contour.empty()) return res;  // no_contour
  const vision::Box& b = object.box_mm;
  std::vector<Eigen::Vector2d> others;  // obstacle outlines on the table
  for (const auto& outline : obstacles)
    for (const cv::Point& q : outline) others.push_back(camera.pixel_to_table({q.x, q.y}));
  bool fits = false;
  // Closing across the short side (h) first, then across the long side (w).
  for (const bool across_short : {true, false}) {
    const double width = across_short ? b.h : b.w, side = across_short ? b.w : b.h;
    const double yaw = across_short ? b.angle + CV_PI / 2 : b.angle;  // the closing direction
    const double opening = width + 2 * gripper.jaw_clearance_mm;
    if (opening > gripper.max_opening_mm) continue;
    fits = true;
    const double cu = std::cos(yaw), su = std::sin(yaw);
    const double jaw = std::min(gripper.jaw_length_mm, side);
    // An open jaw sweeps |v| <= jaw/2 and width/2 < |u| <= width/2 + clearance + thickness.
    const auto blocked = [&](const Eigen::Vector2d& p) {
      const double dx = p.x() - b.cx, dy = p.y() - b.cy;
      const double u = std::fabs(dx * cu + dy * su), v = std::fabs(-dx * su + dy * cu);
      return v <= jaw / 2 && u > width / 2 && u <= width / 2 + gripper.jaw_clearance_mm + gripper.jaw_thickness_mm;
    };
    bool hit = false;
    for (const auto& p : others) hit = hit || blocked(p);
    if (hit) continue;
    Grasp g;
    g.x_mm = b.cx;
    g.y_mm = b.cy;
    g.yaw = yaw;
    g.width_mm = width;
    g.opening_mm = opening;
    g.contact_mm = jaw;
    for (int s = 0; s < 2; ++s) {  // the two grasp regions: the jaw's extent on each box side
      const double sign = s ? -1.0 : 1.0;
      const double mx = b.cx + sign * cu * width / 2, my = b.cy + sign * su * width / 2;
      const Segment2 mm{mx + su * jaw / 2, my - cu * jaw / 2, mx - su * jaw / 2, my + cu * jaw / 2};
      const Eigen::Vector2d p0 = camera.table_to_pixel({mm.x0, mm.y0}), p1 = camera.table_to_pixel({mm.x1, mm.y1});
      g.regions_mm[static_cast<std::size_t>(s)] = mm;
      g.regions_px[static_cast<std::size_t>(s)] = Segment2{p0.x(), p0.y(), p1.x(), p1.y()};
    }
    g.score_length = std::min(1.0, jaw / gripper.jaw_length_mm);
    g.score_clearance = std::clamp((gripper.max_opening_mm - opening) / gripper.max_opening_mm, 0.0, 1.0);
    g.score_centroid = 1;  // the box centre, by construction
    g.score = (g.score_length + g.score_clearance + g.score_centroid) / 3;
    res.grasps.push_back(g);
  }
  res.candidates = static_cast<int>(res.grasps.size());
  res.status = !res.grasps.empty() ? PlanStatus::ok : fits ? PlanStatus::collision : PlanStatus::too_wide;
  return res;
}

}  // namespace graspack::grasp
