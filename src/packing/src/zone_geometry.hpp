#pragma once
// The zones each margin policy promises (online_packer.hpp), in micrometres
// converted once: the public enlarge(), jaw_zones() and safety_zone() and the
// zone packer's inner loops share this one definition.
#include <algorithm>

#include "graspack/packing/online_packer.hpp"

namespace graspack::packing::detail {

/// The smallest rectangle holding both.
constexpr Rect bounding_box(const Rect& a, const Rect& b) {
  const Length x0 = std::min(a.x, b.x), y0 = std::min(a.y, b.y);
  return Rect{x0, y0, std::max(a.x1(), b.x1()) - x0, std::max(a.y1(), b.y1()) - y0};
}

struct ZoneGeometry {
  Length depth = 0;     ///< jaw + clearance
  Length safety = 0;
  Length zone_len = 0;  ///< jaws policy: jaw length + 2 clearance; 0: the whole side
  bool paper = true;

  explicit ZoneGeometry(const Margins& m)
      : depth(m.zone_depth()),
        safety(from_mm(m.safety_mm)),
        zone_len(m.policy == MarginPolicy::jaws ? from_mm(m.jaw_length_mm) + 2 * from_mm(m.clearance_mm) : 0),
        paper(m.policy == MarginPolicy::paper) {}

  /// floor(a / 2), also for negative a (micrometres stay deterministic).
  static constexpr Length half_floor(Length a) { return a >= 0 ? a / 2 : -((1 - a) / 2); }

  [[nodiscard]] Rect safety_zone(const Rect& r) const {
    return Rect{r.x - safety, r.y - safety, r.w + 2 * safety, r.h + 2 * safety};
  }
  /// Writes the two zones of `r` to out[0..1]; returns how many (0 without jaw + clearance).
  int zones(const Rect& r, Axis jaw_axis, Rect* out) const {
    if (depth <= 0) return 0;
    const bool along_y = jaw_axis == Axis::y;  // zones below and above the item
    const Length side = along_y ? r.w : r.h;
    const Length len = zone_len > 0 ? zone_len : side;
    const Length from = zone_len > 0 ? half_floor(side - len) : 0;  // along the side, from its start
    if (along_y) {
      out[0] = Rect{r.x + from, r.y - depth, len, depth};
      out[1] = Rect{r.x + from, r.y1(), len, depth};
    } else {
      out[0] = Rect{r.x - depth, r.y + from, depth, len};
      out[1] = Rect{r.x1(), r.y + from, depth, len};
    }
    return 2;
  }
  /// The zones grown by the safety margin: under shared and jaws no other
  /// item comes closer than that to an item's jaws either.
  int guarded_zones(const Rect& r, Axis jaw_axis, Rect* out) const {
    const int n = zones(r, jaw_axis, out);
    for (int i = 0; i < n; ++i) out[i] = safety_zone(out[i]);
    return n;
  }
  /// The column through `r` that its safety zone and its guarded zones cover
  /// together: the zones' span along the jaw axis, across it as wide as both
  /// the zones and the safety zone reach. Any place of `r` needs it free of
  /// items, and one rectangle free of items lies inside one maximal free
  /// rectangle; without zones, the safety zone. Written with enlarge(r) (one
  /// computation of the zones for both; the paper's policy has no column).
  void boxes(const Rect& r, Axis jaw_axis, Rect& enlarged, Rect& column) const {
    if (paper) {
      enlarged = enlarge(r, jaw_axis), column = enlarged;
      return;
    }
    const Rect safe = safety_zone(r);
    Rect z[2];
    if (guarded_zones(r, jaw_axis, z) != 2) {
      enlarged = safe, column = safe;
      return;
    }
    const Rect span = bounding_box(z[0], z[1]);
    enlarged = bounding_box(safe, span);
    if (jaw_axis == Axis::y) {
      const Length x0 = std::max(span.x, safe.x), x1 = std::min(span.x1(), safe.x1());
      column = Rect{x0, span.y, x1 - x0, span.h};
    } else {
      const Length y0 = std::max(span.y, safe.y), y1 = std::min(span.y1(), safe.y1());
      column = Rect{span.x, y0, span.w, y1 - y0};
    }
  }
  /// The paper's margin on each side along `along`: safety, plus the zone when the jaws close along it.
  [[nodiscard]] Length margin_along(Axis along, Axis jaw_axis) const { return safety + (along == jaw_axis ? depth : 0); }
  [[nodiscard]] Rect enlarge(const Rect& r, Axis jaw_axis) const {
    if (paper) {
      const Length mx = margin_along(Axis::x, jaw_axis), my = margin_along(Axis::y, jaw_axis);
      return Rect{r.x - mx, r.y - my, r.w + 2 * mx, r.h + 2 * my};
    }
    Rect box = safety_zone(r), z[2];
    for (int i = 0, n = guarded_zones(r, jaw_axis, z); i < n; ++i) box = bounding_box(box, z[i]);
    return box;
  }
};

}  // namespace graspack::packing::detail
