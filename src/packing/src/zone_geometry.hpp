#pragma once
// The zones each margin policy promises (online_packer.hpp), in micrometres
// converted once: the public enlarge(), jaw_zones() and safety_zone() and the
// zone packer's inner loops share this one definition.
#include <algorithm>
#include <array>

#include "flat_tests.hpp"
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
  Length zone_len = 0;  ///< jaws, jaws_outer: jaw length + 2 clearance; 0: the whole side
  bool paper = true;
  bool outer = false;   ///< jaws_outer: a zone at its side's end nearer a wall
  Length tray_w = 0, tray_h = 0;  ///< where the walls are (jaws_outer's zones only)

  /// The tray matters only to zones() under jaws_outer; enlarge(),
  /// safety_zone() and margin_along() are alike everywhere in it.
  explicit ZoneGeometry(const Margins& m, Length tray_width = 0, Length tray_height = 0)
      : depth(m.zone_depth()),
        safety(from_mm(m.safety_mm)),
        zone_len(m.policy == MarginPolicy::jaws || m.policy == MarginPolicy::jaws_outer
                     ? from_mm(m.jaw_length_mm) + 2 * from_mm(m.clearance_mm)
                     : 0),
        paper(m.policy == MarginPolicy::paper),
        outer(m.policy == MarginPolicy::jaws_outer),
        tray_w(tray_width),
        tray_h(tray_height) {}

  /// floor(a / 2), also for negative a (micrometres stay deterministic).
  static constexpr Length half_floor(Length a) { return a >= 0 ? a / 2 : -((1 - a) / 2); }

  [[nodiscard]] Rect safety_zone(const Rect& r) const {
    return Rect{r.x - safety, r.y - safety, r.w + 2 * safety, r.h + 2 * safety};
  }
  /// Where along its side (from the side's start) a zone of `r` begins:
  /// centred, or under jaws_outer at the end nearer the wall the side runs
  /// toward (a side no longer than the zone keeps it centred); 0 for a zone
  /// along the whole side.
  [[nodiscard]] Length zone_start(const Rect& r, bool along_y) const {
    const Length side = along_y ? r.w : r.h;
    if (!outer || side <= zone_len) return centred_start(r, along_y);
    const Length twice_centre = along_y ? 2 * r.x + r.w : 2 * r.y + r.h;
    return twice_centre < (along_y ? tray_w : tray_h) ? 0 : side - zone_len;
  }
  /// zone_start() of a centred zone (every place but jaws_outer's long sides).
  [[nodiscard]] Length centred_start(const Rect& r, bool along_y) const {
    return zone_len > 0 ? half_floor((along_y ? r.w : r.h) - zone_len) : 0;
  }
  /// Writes the two zones of `r` to out[0..1]; returns how many (0 without jaw + clearance).
  int zones(const Rect& r, Axis jaw_axis, Rect* out) const { return zones_grown(r, jaw_axis, zone_start(r, jaw_axis == Axis::y), 0, out); }
  /// The zones grown by the safety margin: under shared and jaws no other
  /// item comes closer than that to an item's jaws either.
  int guarded_zones(const Rect& r, Axis jaw_axis, Rect* out) const {
    return zones_grown(r, jaw_axis, zone_start(r, jaw_axis == Axis::y), safety, out);
  }
  /// The zones beginning `from` along the side, grown by `g` on every side
  /// (from scalars: zones built, then grown, stalled on store forwarding).
  int zones_grown(const Rect& r, Axis jaw_axis, Length from, Length g, Rect* out) const {
    if (depth <= 0) return 0;
    const bool along_y = jaw_axis == Axis::y;  // zones below and above the item
    const Length len = (zone_len > 0 ? zone_len : (along_y ? r.w : r.h)) + 2 * g, thick = depth + 2 * g;
    if (along_y) {
      out[0] = Rect{r.x + from - g, r.y - depth - g, len, thick};
      out[1] = Rect{r.x + from - g, r.y1() - g, len, thick};
    } else {
      out[0] = Rect{r.x - depth - g, r.y + from - g, thick, len};
      out[1] = Rect{r.x1() - g, r.y + from - g, thick, len};
    }
    return 2;
  }
  /// The column through `r` that its safety zone and its guarded zones cover
  /// together: the zones' span along the jaw axis, across it as wide as both
  /// the zones and the safety zone reach. Any place of `r` needs it free of
  /// items, and one rectangle free of items lies inside one maximal free
  /// rectangle; without zones, the safety zone. Written with enlarge(r) (one
  /// computation of the zones for both; the paper's policy has no column).
  /// Under jaws_outer the column depends on which end of the side the zones
  /// take: `column` with them at the side's start, `column_at_end` at its
  /// end (under the other policies the two are equal; the enlarged box is
  /// the same for both).
  void boxes(const Rect& r, Axis jaw_axis, Rect& enlarged, Rect& column, Rect& column_at_end) const {
    if (paper) {
      enlarged = enlarge(r, jaw_axis), column = enlarged, column_at_end = enlarged;
      return;
    }
    if (depth <= 0) {
      enlarged = column = column_at_end = safety_zone(r);
      return;
    }
    // In scalars, along the jaw side (u) and across it (v): the safety zone
    // spans u - s .. u + side + s, the guarded zones u + from - s .. u +
    // from + len + s, and both zones reach depth + s beyond the item across
    // the side. Built as rectangles and bounded (bounding_box()), these
    // stalled on store forwarding: a fifth of place(), which builds them for
    // every item it is offered. MarginPolicy.ThePackersBoxesAreTheZones...
    // holds them to the zones' definition.
    const bool along_y = jaw_axis == Axis::y;
    const Length u = along_y ? r.x : r.y, v = along_y ? r.y : r.x;
    const Length side = along_y ? r.w : r.h, across = along_y ? r.h : r.w;
    const bool two_places = outer && side > zone_len;
    const Length from = two_places ? 0 : centred_start(r, along_y);
    const Length len = zone_len > 0 ? zone_len : side;
    const Length s = safety;
    const Length safe_end = u + side + s, zone_end = u + from + len + s;
    const Length eu0 = u - s + std::min<Length>(from, 0), eu1 = std::max(safe_end, zone_end);
    const Length cu0 = u - s + std::max<Length>(from, 0), cu1 = std::min(safe_end, zone_end);
    const Length v0 = v - depth - s, dv = across + 2 * (depth + s);
    const Length shift = two_places ? side - zone_len : 0;  // the zones at the side's end
    if (along_y) {
      enlarged = Rect{eu0, v0, eu1 - eu0, dv};
      column = Rect{cu0, v0, cu1 - cu0, dv};
      column_at_end = Rect{cu0 + shift, v0, cu1 - cu0, dv};
    } else {
      enlarged = Rect{v0, eu0, dv, eu1 - eu0};
      column = Rect{v0, cu0, dv, cu1 - cu0};
      column_at_end = Rect{v0, cu0 + shift, dv, cu1 - cu0};
    }
  }
  /// The size (x, y) of boxes()' column for a w x h footprint, without
  /// building it: the zones' span across the jaw side by the shorter of the
  /// side and the zone along it, both grown by the safety margin (under the
  /// paper's policy, the enlarged box). The column lies inside the enlarged
  /// box, so every placement needs a free region at least this large.
  [[nodiscard]] std::array<Length, 2> column_size(Length w, Length h, Axis jaw_axis) const {
    if (paper) return {w + 2 * margin_along(Axis::x, jaw_axis), h + 2 * margin_along(Axis::y, jaw_axis)};
    const bool along_y = jaw_axis == Axis::y;
    const Length side = along_y ? w : h, across = along_y ? h : w;
    const Length along = (depth > 0 && zone_len > 0 ? std::min(side, zone_len) : side) + 2 * safety;
    const Length thick = across + 2 * (std::max<Length>(depth, 0) + safety);
    if (along_y) return {along, thick};
    return {thick, along};
  }
  /// The paper's margin on each side along `along`: safety, plus the zone when the jaws close along it.
  [[nodiscard]] Length margin_along(Axis along, Axis jaw_axis) const { return safety + (along == jaw_axis ? depth : 0); }
  [[nodiscard]] Rect enlarge(const Rect& r, Axis jaw_axis) const {
    if (paper) {
      const Length mx = margin_along(Axis::x, jaw_axis), my = margin_along(Axis::y, jaw_axis);
      return Rect{r.x - mx, r.y - my, r.w + 2 * mx, r.h + 2 * my};
    }
    // The zones centred: where on its side a zone sits moves it within the
    // side's span (a side shorter than the zone keeps it centred), so the
    // bounding box is the same for every place and needs no tray.
    Rect box = safety_zone(r), z[2];
    for (int i = 0, n = zones_grown(r, jaw_axis, centred_start(r, jaw_axis == Axis::y), safety, z); i < n; ++i) box = bounding_box(box, z[i]);
    return box;
  }
};

}  // namespace graspack::packing::detail
