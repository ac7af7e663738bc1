#pragma once
// The free-region planner's objective as an extension point: what decides
// where an item goes among the places the planner may put it (Baumgartl &
// Henrich, section 3: "firstfit", "bestfitVol", "bestfitDist").
//
// The planner (FreeRegionPacker, and the zone packer under the margin
// policies) lists its candidates: a free region, the orientation, and the
// box with its margins at the region's corner nearest a tray corner. An
// objective scores each candidate; the lowest score wins, and equal scores
// follow the paper's list order (the nearer corner, then the earlier
// region), or with a tie seed a seeded order. A score is up to four numbers
// compared in turn, so objectives compose lexicographically ("bestfitDist,
// then my tie-breaker") as well as by weighted sums (as OMPL's
// OptimizationObjective: 10 * length + clearance).
//
// The three objectives of the paper are instances (builtin_objective()); the
// planner keeps a specialised path for them, and an objective of one's own
// goes through the same planner, split rules and margin policies the
// generic way, which a property test holds to the specialised one.
#include <array>
#include <cstddef>
#include <functional>
#include <initializer_list>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "graspack/packing/free_region_packer.hpp"
#include "graspack/packing/online_packer.hpp"

namespace graspack::packing {

/// A candidate's score: `size` numbers (1..4), compared lexicographically;
/// lower is better. Every number must be finite.
struct Score {
  static constexpr std::size_t kMaxKeys = 4;
  std::array<double, kMaxKeys> keys{};
  std::size_t size = 1;
  Score() = default;
  Score(double v) : keys{v, 0, 0, 0}, size(1) {}  // NOLINT: a number is a one-key score
  Score(std::initializer_list<double> v);
  friend bool operator==(const Score& a, const Score& b) noexcept { return a.keys == b.keys && a.size == b.size; }
  friend bool operator<(const Score& a, const Score& b) noexcept { return a.keys < b.keys; }
};

/// What an objective may read of the tray, in micrometres.
struct TrayView {
  Length width = 0, height = 0;
  std::span<const TrayItem> items;     ///< everything in the tray, occupied and placed, in order
  std::span<const Rect> free_regions;  ///< the planner's free rectangles, in order of formation
  const Margins* margins = nullptr;    ///< the margins and their policy
  /// Item k's jaw zones under the margin policy (empty without jaw margins).
  [[nodiscard]] std::vector<Rect> zones(std::size_t k) const;
};

/// One place the planner may put an item.
struct PlacementCandidate {
  Rect region;            ///< the free region
  Rect box;               ///< the item with its margins (what must lie in the region)
  Rect footprint;         ///< the item itself
  bool rotated = false;   ///< the item's length along the tray's y axis
  Axis jaw_axis = Axis::y;
  Corner corner = Corner::bottom_left;  ///< the region's corner the box is put into
  Area corner_dist2 = 0;  ///< squared distance of that corner to its tray corner (the list's sort key)
  const TrayView* tray = nullptr;
};

/// What a planner knows of an item besides the box it fits: the online
/// packer sets it per item.
struct PlacementContext {
  const TrayView* tray = nullptr;
  Length margin_x = 0, margin_y = 0;  ///< margin on each side along x and along y of the unturned item
  Axis jaw_axis = Axis::y;            ///< the unturned item's jaw axis
};
/// The candidate of a bw x bh box (margins included; turned when `rotated`)
/// at `corner` of `region`, its footprint and jaw axis from `context` (the
/// box itself without one).
PlacementCandidate candidate_at(const Rect& region, Corner corner, Area corner_dist2, Length bw, Length bh, bool rotated,
                                const PlacementContext* context, const TrayView& view);

class ObjectiveFunction {
 public:
  virtual ~ObjectiveFunction() = default;
  /// The candidate's score; lower wins. Called from several threads at once
  /// for different packers: it must not change shared state.
  [[nodiscard]] virtual Score score(const PlacementCandidate& c) const = 0;
  /// How many numbers score() returns.
  [[nodiscard]] virtual std::size_t keys() const { return 1; }
};
using ObjectivePtr = std::shared_ptr<const ObjectiveFunction>;

/// An objective from a function of the candidate, returning `keys` numbers.
ObjectivePtr make_objective(std::function<Score(const PlacementCandidate&)> score, std::size_t keys = 1);
/// firstfit (every fit alike: list order decides), bestfitVol (leftover
/// area), bestfitDist (the smaller, then the larger per-axis leftover) as
/// objectives: what the specialised path computes, the generic way. They
/// measure the box with its margins, and under the policies beyond the
/// paper's the footprint (whose zones are not its own alone).
ObjectivePtr builtin_objective(Objective objective);
/// sum of weight x the term's score (each term one number).
ObjectivePtr weighted_sum(std::vector<std::pair<double, ObjectivePtr>> terms);
/// The parts' scores one after the other: the second breaks the first's ties
/// (at most Score::kMaxKeys numbers in all).
ObjectivePtr lexicographic(std::vector<ObjectivePtr> parts);

/// "the box (x, y, w x h mm) in the region (...)": a candidate in messages.
std::string describe(const PlacementCandidate& c);

/// `objective`'s score of `c`, checked: std::invalid_argument naming the
/// objective `name` and the candidate when it is not finite or has another
/// number of keys than it declares.
Score checked_score(const ObjectiveFunction& objective, const std::string& name, const PlacementCandidate& c);

/// The objective behind an algorithm of the paper's family: the built-in's
/// or the registered one's (register_objective); null for other families.
ObjectivePtr objective_of(Algorithm a);

/// Registers `objective` as the packing algorithm `name` of the paper's
/// family: it takes the split rules and every margin policy, and runs in
/// experiments, comparisons and the CLI like firstfit. `version` is recorded
/// in every sidecar. Throws std::invalid_argument when the name is taken or
/// not a label. Register before packing starts (registration is not
/// synchronised with running packers).
Algorithm register_objective(const std::string& name, ObjectivePtr objective, const std::string& summary,
                             const std::string& version = "");

}  // namespace graspack::packing
