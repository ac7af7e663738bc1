#pragma once
// The densest layout of a small stream, solved exactly (issue 44): the
// yardstick the bounds and the heuristics are held to on instances small
// enough to solve (docs/method.md, "Exact layouts of small streams").
//
// Each item is placed or not, in one of its shapes: rotation, the jaw axis
// (the default one, or under a free jaw axis also the other when the
// gripper opens wide enough), and under jaws_outer which end of its long
// sides the zones take. A shape is a set of rectangles at fixed offsets
// from the item's corner:
//   - paper: the enlarged box, apart from every other enlarged box;
//   - shared, jaws, jaws_outer: the footprint grown by the safety margin
//     (the footprint itself without one), apart from other footprints, and
//     the two jaw zones, apart from other items' grown footprints; zones
//     may overlap zones.
// Every rectangle lies in the tray, and under jaws_outer the item's centre
// lies on the side of the tray's centre line that its zone end needs
// (ZoneGeometry::zone_start()).
//
// The search is the packing-class idea of Fekete and Schepers: choose, for
// each pair of rectangles that must lie apart, the side one lies on of the
// other. Each choice is a difference constraint between two corners, so a
// choice is feasible exactly when propagating the corners' ranges empties
// none (integer micrometres throughout, so the lowest corners are a layout
// the validator checks as it stands). Item sets are tried densest first,
// those the area argument of the bounds already rules out skipped, so the
// first set that fits is optimal.
//
// Departure from Fekete and Schepers: no interval-graph reasoning, plain
// depth-first search over the sides; the search is exponential in the pair
// count, so it is meant for streams of up to about six items, and a time
// limit says when it stopped early.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "graspack/packing/online_packer.hpp"

namespace graspack::packing {

struct ExactLayout {
  Layout layout;         ///< the best layout found (placements in stream order)
  bool optimal = false;  ///< proved optimal; false when a limit stopped the search (the layout is then empty)
  double bound = 0;      ///< density no layout exceeds (the layout's own when optimal; else the densest set not ruled out)
  std::uint64_t nodes = 0;  ///< search nodes visited
};

/// The most items solve_exact_layout() takes.
inline constexpr std::size_t kExactMaxItems = 8;

/// Where the search stops: a node count, which keeps results the same on
/// every machine, and a wall-time limit only as a safety.
struct ExactLimits {
  std::uint64_t nodes = 20'000'000;
  double seconds = 120.0;
};

/// The densest layout of `items` in the tray under margins `m` (every
/// policy, fixed or free jaw axis). Throws std::invalid_argument for more
/// than kExactMaxItems items or limits that are not positive.
ExactLayout solve_exact_layout(Length tray_w, Length tray_h, const std::vector<ItemBox>& items, const Margins& m,
                               const ExactLimits& limits = {});

}  // namespace graspack::packing
