// A stored object's jaw zones, the grasp that lands in them, and the exact
// check of the tray (validation) that every tidy step ends with.
#include "tray_check.hpp"

#include <fmt/format.h>

#include <cmath>

namespace graspack::executor::detail {

validation::Polygon to_polygon(const vision::Polygon2& p) {
  validation::Polygon out;
  for (const auto& v : p) out.push_back({v.x(), v.y()});
  return out;
}

std::vector<validation::Polygon> jaw_zones(const vision::Box& b, double depth, const ZonePlace& place) {
  if (depth <= 0) return {};
  const double c = std::cos(b.angle), s = std::sin(b.angle);
  const auto corner = [&](double u, double v) { return validation::Point{b.cx + c * u - s * v, b.cy + s * u + c * v}; };
  const double hw = b.w / 2, hh = b.h / 2;
  double u0 = -hw, u1 = hw;
  if (place.length_mm > 0) {
    const double u = zone_offset(b, place);
    u0 = u - place.length_mm / 2, u1 = u + place.length_mm / 2;
  }
  return {{corner(u0, hh), corner(u1, hh), corner(u1, hh + depth), corner(u0, hh + depth)},
          {corner(u0, -hh - depth), corner(u1, -hh - depth), corner(u1, -hh), corner(u0, -hh)}};
}

ZonePlace zone_place(const packing::Placement& place, const TidyParams& p, double planned_angle) {
  const packing::Margins& m = p.packing.margins;
  if (m.policy != packing::MarginPolicy::jaws && m.policy != packing::MarginPolicy::jaws_outer) return {planned_angle, 0, 0};
  const std::vector<packing::Rect> z =
      packing::jaw_zones(place.item, place.jaw_axis, m, packing::from_mm(p.tray_w_mm), packing::from_mm(p.tray_h_mm));
  if (z.empty()) return {planned_angle, 0, 0};
  const packing::Rect& r = place.item;
  // Twice the centres, so the offset is exact in micrometres.
  const double dx = packing::to_mm((2 * z[0].x + z[0].w) - (2 * r.x + r.w)) / 2;
  const double dy = packing::to_mm((2 * z[0].y + z[0].h) - (2 * r.y + r.h)) / 2;
  const bool along_x = place.jaw_axis == packing::Axis::y;  // the zones lie below and above the item
  return {planned_angle, along_x ? dx * std::cos(planned_angle) : dy * std::sin(planned_angle),
          packing::to_mm(along_x ? z[0].w : z[0].h)};
}

grasp::Grasp grasp_at_zones(vision::Box box, const ZonePlace& place, const packing::Gripper& gripper, double square_ratio) {
  box = square_to(box, place.angle, square_ratio);
  const double ux = std::cos(box.angle), uy = std::sin(box.angle);
  const double u = zone_offset(box, place), hl = gripper.jaw_length_mm / 2, hh = box.h / 2;
  grasp::Grasp g;
  g.x_mm = box.cx + u * ux;
  g.y_mm = box.cy + u * uy;
  g.yaw = box.angle + CV_PI / 2;
  g.width_mm = box.h;
  g.opening_mm = box.h + 2 * gripper.jaw_clearance_mm;
  g.contact_mm = gripper.jaw_length_mm;
  for (int side = 0; side < 2; ++side) {
    const double v = side == 0 ? hh : -hh;
    g.regions_mm[static_cast<std::size_t>(side)] = {g.x_mm - hl * ux - v * uy, g.y_mm - hl * uy + v * ux,
                                                    g.x_mm + hl * ux - v * uy, g.y_mm + hl * uy + v * ux};
  }
  return g;
}

validation::Report check_tray(const std::vector<vision::TruthObject>& stored, const std::vector<vision::Box>& boxes,
                              const std::vector<ZonePlace>& places, const TidyParams& p) {
  validation::LayoutInput in;
  in.tray_w = p.tray_w_mm;
  in.tray_h = p.tray_h_mm;
  const double depth = p.gripper.jaw_thickness_mm + p.gripper.jaw_clearance_mm;
  for (std::size_t i = 0; i < stored.size(); ++i)
    for (std::size_t k = 0; k < stored[i].parts.size(); ++k) {
      validation::ItemInput it;
      it.footprint = to_polygon(stored[i].parts[k]);
      if (k == 0) it.jaw_zones = jaw_zones(boxes[i], depth, places[i]);
      it.name = fmt::format("object {} ({})", i, stored[i].name);
      it.group = static_cast<int>(i);
      in.items.push_back(std::move(it));
    }
  return validation::validate(in);
}

}  // namespace graspack::executor::detail
