// The zone-sharing bound under the policies whose jaw zones may overlap
// (zone_bound.hpp): footprints plus a quarter of each item's zones fit the tray.
#include "graspack/packing/zone_bound.hpp"

#include <algorithm>

#include "fractional_knapsack.hpp"

namespace graspack::packing {

std::optional<Area> own_zone_area(Length tray_w, Length tray_h, const ItemBox& it, const Margins& m) {
  // The admissible jaw axes of the unturned item (length along x), as the
  // zone packer admits them: across the shorter side, and with a free axis
  // across the other side where the gripper opens to it with clearance.
  const Axis by_default = default_jaw_axis(it.length, it.width);
  std::vector<Axis> axes{by_default};
  const Length clearance = from_mm(m.clearance_mm);
  if (m.free_jaw_axis) {
    const Axis other = by_default == Axis::y ? Axis::x : Axis::y;
    const Length side = other == Axis::y ? it.width : it.length;  // jaws closing along y grip across the width
    if (side + 2 * clearance <= from_mm(m.max_opening_mm)) axes.push_back(other);
  }
  const Length d = from_mm(m.jaw_mm) + clearance;
  std::optional<Area> best;
  for (const Axis axis : axes) {
    const Rect item{d, d, it.length, it.width};
    const Length room_w = it.length + 2 * d, room_h = it.width + 2 * d;
    Area zones = 0;
    Rect hull = item;
    for (const Rect& z : jaw_zones(item, axis, m, room_w, room_h)) {
      zones += z.area();
      const Length x0 = std::min(hull.x, z.x), y0 = std::min(hull.y, z.y);
      hull = Rect{x0, y0, std::max(hull.x1(), z.x1()) - x0, std::max(hull.y1(), z.y1()) - y0};
    }
    const bool fits = (hull.w <= tray_w && hull.h <= tray_h) || (hull.h <= tray_w && hull.w <= tray_h);
    if (fits && (!best || zones < *best)) best = zones;
  }
  return best;
}

double zone_lp_bound(Length tray_w, Length tray_h, const std::vector<ItemBox>& items, const Margins& m) {
  if (m.policy == MarginPolicy::paper && !m.free_jaw_axis) return margin_lp_bound(tray_w, tray_h, items, m);
  std::vector<detail::KnapsackPiece> pieces;
  for (const ItemBox& it : items)
    if (const auto zones = own_zone_area(tray_w, tray_h, it, m)) {
      const double f = static_cast<double>(it.length) * static_cast<double>(it.width);
      pieces.push_back({f, f + static_cast<double>(*zones) / 4});
    }
  return detail::fractional_knapsack_share(std::move(pieces), static_cast<double>(tray_w) * static_cast<double>(tray_h));
}

}  // namespace graspack::packing
