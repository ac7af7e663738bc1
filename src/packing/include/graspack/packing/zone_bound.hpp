#pragma once
// An upper bound on the density of any layout under the margin policies
// whose jaw zones may overlap (shared, jaws, jaws_outer), with a fixed or a
// free jaw axis (issue 44; docs/method.md, "Bounds under every policy").
//
// Under these policies an item's jaw zones lie in the tray and hold no other
// item, but may overlap other items' zones. So the zones lie in the free
// space, and no point of it is in two zones facing the same way: if items A
// and B both had a zone on their -x side over a point p, with A's left edge
// at or left of B's, A's left edge would lie within B's zone's depth and A
// would reach into B's zone (their extents along y both hold p). A point is
// thus in at most four zones (-x, +x, -y, +y), and
//     sum_i footprint_i + (1/4) sum_i zones_i <= tray area
// for every layout, almost everywhere (touching boundaries have no area).
// The bound is the LP relaxation of the knapsack "most footprint area whose
// weights footprint + zones / 4 fit the tray", over the items whose
// footprint and zones fit the empty tray, solved exactly by Dantzig's greedy
// (best ratio first, the last item fractional). With a free jaw axis an
// item's zones are the smaller pair its gripper may take. Under the paper's
// policy it is margin_lp_bound (the enlarged boxes disjoint), which is tighter.
#include <vector>

#include "graspack/packing/online_packer.hpp"

namespace graspack::packing {

/// The bound above for margins `m` under any policy (paper: margin_lp_bound).
double zone_lp_bound(Length tray_w, Length tray_h, const std::vector<ItemBox>& items, const Margins& m);

/// The area item `it` reserves besides its footprint that no other item's
/// zone facing the same way may share: its jaw zones' area (the smaller
/// admissible pair with a free jaw axis); nullopt when no admissible pair
/// fits the empty tray with the item.
std::optional<Area> own_zone_area(Length tray_w, Length tray_h, const ItemBox& it, const Margins& m);

}  // namespace graspack::packing
