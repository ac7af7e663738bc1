#pragma once
// Exact validation of tray layouts: the independent geometric authority over
// every layout graspack reports (packer, executor, stored traces).
//
// Coordinates are doubles and are read as the exact rationals they are; all
// geometry runs on CGAL's Exact_predicates_exact_constructions_kernel with
// regularised Boolean set operations, so touching is never mistaken for
// overlapping and no epsilon appears anywhere. This header is plain on
// purpose: CGAL lives in one .cpp file only (its headers cost ~30 s and
// 1.2 GB per translation unit).
#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace graspack::validation {

struct Point {
  double x = 0, y = 0;
};
/// A simple polygon, either orientation, without repeating the first vertex.
using Polygon = std::vector<Point>;

/// Axis-aligned rectangle [x0, x1] x [y0, y1] as a polygon.
Polygon rectangle(double x0, double y0, double x1, double y1);

struct ItemInput {
  Polygon footprint;                ///< the real footprint
  std::optional<Polygon> enlarged;  ///< what the planner reserved (for the free-region checks)
  std::vector<Polygon> jaw_zones;   ///< strips the jaws need beside it (empty: no margins)
  std::string name;                 ///< how reports name it, e.g. "item 3 (stream item 17)"
  int group = -1;                   ///< parts of one object share a group (>= 0): they may overlap each other
  /// The footprint grown by its safety gap: no wall, no other item and no
  /// other item's jaw zone may reach into it (unset: no gap asked for).
  std::optional<Polygon> keep_clear = std::nullopt;
};

struct LayoutInput {
  double tray_w = 0, tray_h = 0;  ///< the tray is [0, tray_w] x [0, tray_h]
  std::vector<ItemInput> items;
  bool check_free_regions = false;
  std::vector<Polygon> free_regions;  ///< in list order
  /// Length units per millimetre, only for the areas in messages (1000 for micrometres).
  double units_per_mm = 1.0;
};

enum class Check {
  bad_polygon,            ///< not a simple polygon with positive area
  item_outside_tray,
  items_overlap,
  jaw_zone_outside_tray,
  jaw_zone_blocked,
  too_close,              ///< another item, its jaw zone or a wall inside an item's safety gap
  free_region_outside_tray,
  free_region_covers_item,
  free_space_lost,        ///< free space not covered by any free region
  free_space_invented,    ///< free regions covering space that is not free
};
std::string_view name(Check c);

struct Violation {
  Check check;
  int a = -1, b = -1;        ///< indices of the items / regions involved (-1: none)
  double area_mm2 = 0;       ///< the offending area, mm^2 (rounded from the exact value)
  std::string message;       ///< one line naming check, items or regions, and area
};

struct Report {
  std::vector<Violation> violations;
  std::string density_exact;  ///< area of the union of items / tray area, as "p/q"
  double density = 0;         ///< the same, rounded to double
  [[nodiscard]] bool valid() const noexcept { return violations.empty(); }
};

/// Checks everything the header of this file lists. Never throws on bad
/// geometry: a polygon that is not simple is a `bad_polygon` violation.
Report validate(const LayoutInput& layout);

/// The CGAL version the validator was built with (for run metadata; CGAL
/// itself stays private to this module).
std::string_view cgal_version() noexcept;

}  // namespace graspack::validation
