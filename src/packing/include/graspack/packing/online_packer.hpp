#pragma once
// The delivery planner as the rest of graspack sees it: an item's footprint in,
// a placement in the tray out, with the regrasp margins applied and any of the
// paper's objectives or the classic baselines behind it.
//
// Regrasp margins (Baumgartl & Henrich, section 3: "we enlarge these boxes so
// that there is enough space between the already placed objects"): the box is
// enlarged by jaw thickness + clearance on the two sides the jaws close on
// (across the item's shorter side unless told otherwise), and by a uniform
// safety margin on all four. Enlarged boxes never overlap and stay inside the
// tray, so each jaw also finds room between the item and the tray wall.
// Density counts the real footprints only.
//
// Where graspack goes beyond the paper (MarginPolicy): the exact validator
// asks less than disjoint enlarged boxes — every item inside the tray, items
// disjoint, each item's jaw zones inside the tray and free of *other items*.
// Only one object is grasped at a time, so neighbours' jaw zones may share a
// strip. `shared`, `jaws` and `jaws_outer` pack to that rule with one map of maximal
// rectangles free of items (a new item's zones must each lie inside one) and
// the list of the tray items' zones (a new footprint must overlap none).
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "graspack/core/gripper.hpp"
#include "graspack/packing/algorithm.hpp"
#include "graspack/packing/free_region_packer.hpp"

namespace graspack::packing {

/// The gripper whose jaws the margins make room for (graspack/core/gripper.hpp).
using core::Gripper;


/// What the regrasp margins keep free, each checked by the exact validator
/// with the zones it promises (validation/packing_adapter.hpp).
enum class MarginPolicy {
  /// The paper: the box grown by jaw + clearance on the jaw sides and by the
  /// safety margin all round; enlarged boxes disjoint (gap 2 x safety).
  paper,
  /// Items at least the safety margin apart, from the walls and from each
  /// other's jaw zones (the larger of the two margins, not the sum); each
  /// item's jaw zones (jaw + clearance deep, along its whole jaw sides)
  /// inside the tray and free of every other item, but free to overlap other
  /// items' jaw zones.
  shared,
  /// Like shared, but a jaw zone is only as long as the jaw plus a clearance
  /// at each end, centred on the side: the regrasp closes on the side's middle.
  jaws,
  /// Like jaws, but each zone sits at the outer end of its side: the end
  /// nearer the tray wall the side runs toward (the item's centre left of
  /// the tray's centre line: the left end; at or right of it: the right
  /// end; alike along y). Items gather in the tray's corners (the paper's
  /// corner rule), so the inner ends stay free for the items that come
  /// later. The regrasp closes off the side's middle, by (side - jaw length
  /// - 2 x clearance) / 2; a side no longer than the zone keeps it centred.
  jaws_outer,
};
std::string_view name(MarginPolicy p);
std::optional<MarginPolicy> parse_policy(std::string_view s);
/// "paper, shared, jaws, jaws_outer" for help texts and errors.
std::string policy_names(std::string_view separator = ", ");

/// Margins added to an item's box, millimetres (rounded to micrometres).
struct Margins {
  double jaw_mm = 0.0;        ///< jaw thickness, on each of the two jaw sides
  double clearance_mm = 0.0;  ///< clearance, on each of the two jaw sides
  double safety_mm = 0.0;     ///< uniform, on all four sides
  MarginPolicy policy = MarginPolicy::paper;
  double jaw_length_mm = 20.0;   ///< jaws, jaws_outer: a zone is this + 2 x clearance long
  /// Per placement, choose which pair of sides gets the jaw zones among the
  /// sides that fit the gripper (side + 2 x clearance <= max_opening_mm).
  bool free_jaw_axis = false;
  double max_opening_mm = 110.0;
  static Margins none() { return {}; }
  static Margins of(const Gripper& g) {
    return {g.jaw_thickness_mm, g.jaw_clearance_mm, 0.0, MarginPolicy::paper, g.jaw_length_mm, false, g.max_opening_mm};
  }
  /// Jaw thickness + clearance: how deep a jaw zone is.
  [[nodiscard]] Length zone_depth() const;
  /// True when no margin of any kind applies (every policy packs the same).
  [[nodiscard]] bool empty() const;
  friend bool operator==(const Margins&, const Margins&) = default;
};

struct PackParameters {
  Algorithm algorithm;                   ///< default: bestfitDist
  SplitRule split = SplitRule::maximal;  ///< free-region planner only
  Margins margins;
  bool stop_at_first_reject = false;     ///< end the stream at the first item that fits nowhere
  /// 0 (default): exact ties go by each algorithm's list order, as published.
  /// Otherwise candidates its rule ranks equal are taken in a seeded order
  /// (tie_rank in geometry.hpp): under the paper's objectives equal fits at
  /// the same corner distance, and the two rotations of one region; under
  /// MaxRects, Skyline and Guillotine equal scores. Shelf first fit has no
  /// ties. Which differences between algorithms exceed this noise is what
  /// experiments/ties.toml measures.
  std::uint64_t tie_seed = 0;
  /// An objective of one's own for this packer alone (objective.hpp), in
  /// place of the algorithm's, which must be of the paper's family (its split
  /// rule and margin policies apply); `objective_name` names it in errors.
  std::shared_ptr<const ObjectiveFunction> objective = nullptr;
  std::string objective_name = "objective";
};

/// Which side of the item the jaws close across.
enum class JawsAcross { width, length };
/// The tray axis along which the jaws close once placed.
enum class Axis { x, y };
/// An unrotated item's jaw axis (its length along x) when nobody chooses:
/// the jaws close across the shorter side, as OnlinePacker::place does.
constexpr Axis default_jaw_axis(Length length, Length width) noexcept { return width <= length ? Axis::y : Axis::x; }

/// The paper's regrasp-margin rule, in one place: the margin on each of the
/// two sides of an item along tray axis `along` is the safety margin, plus
/// jaw + clearance when the jaws close along that axis.
Length margin_along(Axis along, Axis jaw_axis, const Margins& m);
/// The box an item reserves: under `paper` its footprint grown by
/// margin_along() on every side; under the other policies the bounding box
/// of its safety gap and its jaw zones (what must be free of other items;
/// where on its side a zone sits does not change it).
Rect enlarge(const Rect& item, Axis jaw_axis, const Margins& m);
/// The two jaw zones beside the sides along `jaw_axis` (empty without
/// jaw + clearance): along the whole side, or under `jaws` as long as the jaw
/// plus a clearance at each end, centred on the side (under `jaws_outer` at
/// the side's end nearer a wall of the tray_w x tray_h tray).
std::vector<Rect> jaw_zones(const Rect& item, Axis jaw_axis, const Margins& m, Length tray_w, Length tray_h);
/// The footprint grown by the safety margin: no other item, no other item's
/// jaw zone (under shared and jaws) and no wall may lie inside it (the
/// footprint itself when there is no safety margin).
Rect safety_zone(const Rect& item, const Margins& m);

struct Placement {
  Rect item;              ///< the real footprint in the tray
  Rect enlarged;          ///< footprint plus margins: enlarge() of the footprint
  bool rotated = false;   ///< item length along the tray's y axis
  Axis jaw_axis = Axis::y;
  int region_index = 0;   ///< list position of the chosen free region (shared, jaws: placed by the fallback,
                          ///< pushed off a neighbour's jaw zone, that position plus the list's length)
  int free_regions = 0;   ///< free regions after the placement
};

/// An object in the tray: its footprint and the axis its jaws close along.
/// Its zones follow from the packer's margins and policy.
struct TrayItem {
  Rect item;
  Axis jaw_axis = Axis::y;
  friend bool operator==(const TrayItem&, const TrayItem&) = default;
};

class PackingEngine;
class ObjectiveFunction;
struct TrayView;
namespace detail {
class ZonePacker;
}

/// One online delivery planner: feed it items in arrival order.
class OnlinePacker {
 public:
  OnlinePacker(Length tray_w, Length tray_h, const PackParameters& params);
  OnlinePacker(const OnlinePacker& other);
  OnlinePacker& operator=(const OnlinePacker& other);
  OnlinePacker(OnlinePacker&&) noexcept;
  OnlinePacker& operator=(OnlinePacker&&) noexcept;
  ~OnlinePacker();
  /// Places an item of footprint length x width; the jaws close across
  /// `jaws`, by default the shorter side. nullopt when it fits nowhere.
  std::optional<Placement> place(Length length, Length width, std::optional<JawsAcross> jaws = std::nullopt);
  /// Starts from a partly filled tray: `t` is taken as if it had been placed
  /// there (its enlarged box under `paper`, its footprint and jaw zones under
  /// shared and jaws), so occupying what an earlier run placed, in its
  /// order, leaves the same free regions. Throws std::invalid_argument when
  /// it leaves the tray or overlaps a tray item (naming both), or when the
  /// algorithm keeps no free rectangles to cut (Skyline, Guillotine, Shelf;
  /// the paper's objectives need the maximal split rule).
  void occupy(const TrayItem& t);
  /// Tells the planner where tray item `index` (in the order of
  /// tray_items()) really is, e.g. where the robot put it. The free regions
  /// are rebuilt from every tray item in order; throws like occupy().
  void move(std::size_t index, const TrayItem& real);
  /// Replaces the tray's contents by what a camera saw there, in order.
  /// Unlike occupy() and move(), the items may overlap each other (the robot
  /// erred and nothing has corrected it yet) and reach past the walls: each
  /// is clipped to the tray, and one wholly outside it is dropped. Throws
  /// like occupy() for algorithms that keep no free rectangles.
  void observe(const std::vector<TrayItem>& seen);
  /// Everything in the tray, occupied and placed, in that order.
  [[nodiscard]] const std::vector<TrayItem>& tray_items() const noexcept { return tray_; }
  /// The free rectangles in list order; empty for Skyline, which keeps none.
  /// Under `shared` and `jaws`: the rectangles free of items (zones may lie in them).
  [[nodiscard]] std::vector<Rect> free_regions() const;
  [[nodiscard]] bool has_free_regions() const noexcept;
  [[nodiscard]] std::size_t free_region_count() const noexcept;
  [[nodiscard]] const PackParameters& params() const noexcept { return params_; }

 private:
  std::optional<Placement> place_in_zones(Length length, Length width, std::optional<JawsAcross> jaws_across);
  std::optional<Placement> place_by_engine(Length length, Length width, std::optional<JawsAcross> jaws_across);
  std::optional<Placement> place_in_zones_by_objective(Length length, Length width, std::optional<JawsAcross> jaws_across);
  std::optional<Placement> place_by_objective(Length length, Length width, Length mx, Length my, bool jaws_close_along_y);
  std::optional<Placement> finish_engine_placement(const std::optional<Fit>& fit, Length length, Length width,
                                                   bool jaws_close_along_y);
  /// The planner under an objective of one's own (objective.hpp), or null.
  [[nodiscard]] FreeRegionPacker* custom_planner() const noexcept;
  [[nodiscard]] TrayView tray_view() const;
  void take(const TrayItem& t);
  void check_free(const TrayItem& t, std::size_t ignore) const;

  Length tray_w_, tray_h_;
  PackParameters params_;
  // The paper's margins in micrometres, converted once: per item the
  // conversion from millimetres was a fifth of the paper policy's placement.
  Length jaw_side_margin_ = 0;    // safety + jaw + clearance, on the two jaw sides
  Length other_side_margin_ = 0;  // safety, on the other two
  std::vector<TrayItem> tray_;
  std::unique_ptr<PackingEngine> engine_;      // the registered algorithm (registry.cpp)
  std::unique_ptr<detail::ZonePacker> zones_;  // shared, jaws, free jaw axis (zone_packer.hpp); engine_ null then
  bool custom_objective_ = false;              // the algorithm's objective is not a built-in one
};

/// One item of a stream, as the planner sees it.
struct ItemBox {
  Length length = 0, width = 0;
};

/// The outcome of packing one stream.
struct Layout {
  Length tray_w = 0, tray_h = 0;
  PackParameters params;
  std::vector<TrayItem> occupied;                    ///< what the tray held before the stream (pack_stream's tray_state)
  std::vector<std::optional<Placement>> placements;  ///< one per item offered, in order
  /// The positions in `placements` in the order they were placed, when that
  /// is not their order (lookahead.hpp); empty: in order.
  std::vector<std::size_t> order;
  std::vector<double> plan_us;                       ///< planning time per item offered (empty without timing)
  std::vector<Rect> free_regions;                    ///< final free regions, list order
  bool has_free_regions = false;
  std::size_t free_regions_max = 0;
  std::size_t offered = 0;  ///< items offered (less than the stream with stop_at_first_reject)
  [[nodiscard]] std::size_t placed() const;
  [[nodiscard]] double density() const;           ///< real footprint area (occupied included) / tray area
  [[nodiscard]] double enlarged_density() const;  ///< enlarged area / tray area
};

/// Packs `items` in order into a tray that already holds `tray_state`.
Layout pack_stream(Length tray_w, Length tray_h, const std::vector<ItemBox>& items, const PackParameters& params,
                   bool measure_time, const std::vector<TrayItem>& tray_state = {});

/// Sorts by decreasing area (stable) and packs with every MaxRects rule; returns the densest layout.
Layout pack_offline_reference(Length tray_w, Length tray_h, const std::vector<ItemBox>& items, const Margins& m);
/// Offline global best fit (Jylänki 2010): every step places the item,
/// free rectangle and rotation that the rule scores best over all remaining
/// items, until none fits; run with each MaxRects rule and the paper's
/// bestfitVol and bestfitDist (maximal split, corner rule), the densest
/// layout returned (its params name the rule). Margins under the paper's
/// policy with the jaws across the shorter side, as online. Placements are
/// in the order placed, the items left over after them (nullopt).
Layout pack_global_best_fit(Length tray_w, Length tray_h, const std::vector<ItemBox>& items, const Margins& m);
/// An upper bound on the density of any layout of `items` under the paper's
/// margin rule (enlarged boxes disjoint inside the tray, jaws across the
/// shorter side): the LP relaxation of the 0/1 knapsack "most footprint area
/// whose enlarged boxes' total area fits the tray", over the items whose
/// enlarged box fits the empty tray. A single-constraint LP, solved exactly
/// by Dantzig's greedy (ratio footprint / enlarged area, the last item
/// fractional). Without margins it is the area bound, min(1, item area / tray
/// area); with them it is tighter. Not a bound for the shared or jaws
/// policies, whose zones may overlap.
double margin_lp_bound(Length tray_w, Length tray_h, const std::vector<ItemBox>& items, const Margins& m);

}  // namespace graspack::packing
