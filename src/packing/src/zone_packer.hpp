#pragma once
// The regrasp-aware placement behind MarginPolicy::shared and ::jaws and the
// free jaw axis (online_packer.hpp): the paper's objectives and corner rule
// (Baumgartl & Henrich, section 3) over two maps of maximal free rectangles.
//
//   items_  free of footprints (under `paper`: of enlarged boxes). A new
//           item's safety zone and jaw zones must lie inside it.
//   zones_  free of footprints and jaw zones. A new footprint must lie inside it.
//
// A rectangle is free in a map exactly when one maximal rectangle of that map
// contains it, so each question a placement asks is one scan of one list.
// Candidates: the enlarged box at the nearest-to-a-tray-corner corner of an
// items_ region (the paper's rule; the zones may reach a wall or lie on a
// neighbour's zone strip), kept when its footprint is free in zones_; only
// when no such candidate exists, the footprint at that corner of a zones_
// region (snug against a neighbour's jaw zone), kept when its safety zone and
// jaw zones are free in items_. Each is scored by the objective on the
// leftover around the footprint in its region (under `paper` with a free jaw
// axis: around the enlarged box, the item's own); ties keep list order, then
// 0 before 90 degrees, then the default jaw axis before the other (with a tie
// seed: equal scores in regions at the same corner distance are ranked by
// tie_rank of the footprint and orientation). firstfit takes the first valid one.
#include <optional>
#include <vector>

#include "graspack/packing/free_region_packer.hpp"
#include "graspack/packing/online_packer.hpp"
#include "zone_geometry.hpp"

namespace graspack::packing::detail {

class ZonePacker {
 public:
  /// `tie_seed` as in PackParameters: 0 keeps list order on exact ties.
  ZonePacker(Length tray_w, Length tray_h, Objective objective, const Margins& m, std::uint64_t tie_seed = 0);
  std::optional<Placement> place(Length length, Length width, std::optional<JawsAcross> jaws);
  /// An object already in the tray: its footprint (and, with margins, its
  /// jaw zones along `jaw_axis`) are taken from both maps.
  void occupy(const Rect& item, Axis jaw_axis);
  [[nodiscard]] const std::vector<Rect>& regions() const noexcept { return items_.free_rects(); }

 private:
  struct Orientation {
    Length w = 0, h = 0;  ///< footprint in the tray
    Axis jaw_axis = Axis::y;
    bool rotated = false;
    Rect enlarged;        ///< enlarge() of the footprint at the origin
  };
  [[nodiscard]] bool zones_free_of_items(const Rect& item, Axis jaw_axis) const;

  Objective objective_;
  bool free_jaw_axis_;
  ZoneGeometry geometry_;
  bool shared_;  // shared or jaws: zones may overlap zones
  FreeRegionPacker items_, zones_;
  Length clearance_, max_opening_;
  std::uint64_t tie_seed_;
  std::vector<Orientation> orientations_;  // scratch
};

}  // namespace graspack::packing::detail
