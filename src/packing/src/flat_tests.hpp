#pragma once
// Branch-free rectangle tests shared by the free-region packer's split and
// the zone packer (private to the packing module).
#include "graspack/packing/geometry.hpp"

namespace graspack::packing::detail {

/// Rect::contains, Rect::overlaps and == with their compares combined by &, not
/// &&: the split and the zone packer ask them of every region, piece and
/// guard, where each compare alone is data the branch predictor cannot
/// learn (callgrind, BR7 under jaws: 150 k mispredicted branches against
/// 158 k). Rect keeps the short circuits, which MaxRects shares with the
/// library it ports: our yardstick for speed stays that library's code.
constexpr bool contains_flat(const Rect& outer, const Rect& r) {
  const Length ox1 = outer.x + outer.w, oy1 = outer.y + outer.h, rx1 = r.x + r.w, ry1 = r.y + r.h;
  return (outer.x <= r.x) & (outer.y <= r.y) & (rx1 <= ox1) & (ry1 <= oy1);
}
constexpr bool equal_flat(const Rect& a, const Rect& b) {
  return (a.x == b.x) & (a.y == b.y) & (a.w == b.w) & (a.h == b.h);
}
constexpr bool overlaps_flat(const Rect& a, const Rect& b) {
  const Length ax1 = a.x + a.w, ay1 = a.y + a.h, bx1 = b.x + b.w, by1 = b.y + b.h;
  return (a.x < bx1) & (b.x < ax1) & (a.y < by1) & (b.y < ay1);
}

}  // namespace graspack::packing::detail
