#pragma once
// The regrasp-aware placement behind MarginPolicy::shared, ::jaws and
// ::jaws_outer and the free jaw axis (online_packer.hpp): the paper's objectives and corner rule
// (Baumgartl & Henrich, section 3) over one map of maximal free rectangles
// and a list of jaw zones.
//
//   items_   maximal rectangles free of footprints (under `paper`: of
//            enlarged boxes). A new item's safety zone and jaw zones must
//            each lie inside one of them (a rectangle is free exactly when
//            one maximal free rectangle contains it).
//   guards_  every tray item's jaw zones grown by the safety margin. A new
//            footprint must overlap none of them.
//
// Candidates: the enlarged box at the nearest-to-a-tray-corner corner of an
// items_ region (the paper's rule; the zones may reach a wall or lie on a
// neighbour's zone strip), kept when its footprint clears every guard. Under
// jaws and jaws_outer the footprint itself takes that corner instead when
// its zones find room beyond the region: a zone shorter than the side can
// pass a neighbour the whole side would touch. These candidates are scored
// first and the best checked against the guards, the next best only if it
// fails, which chooses what a scan keeping the best valid one would. Only
// when no such candidate exists: the footprint at a corner of an items_
// region (the nearest first, then the others in the order of Corner),
// pushed off the guards it lies on along x, along y, or alternately, until
// it clears them or leaves the region; kept when its safety zone and jaw
// zones are free of items. Each is scored by the objective on the leftover
// around the footprint in its region (under `paper` with a free jaw axis:
// around the enlarged box, the item's own); ties keep list order, then 0
// before 90 degrees, then the default jaw axis before the other (with a tie
// seed: equal scores in regions at the same corner distance are ranked by
// tie_rank of the footprint and orientation). firstfit takes the first
// valid one.
//
// The fallback's filter, which changes no choice: the item's column (the
// rectangle its safety zone and its two guarded zones cover together) is
// free of items wherever the item may go, so it lies in one region, a
// holder. A region is tried only if some footprint inside it has its column
// inside a holder, and a pushed place only if its column is: most zone
// scans would find nothing.
//
// An item like one place() turned away since the tray last changed is turned
// away again at once: the answer depends on nothing else, and with twenty
// box types per problem most rejections are such repeats.
//
// Why one map and a push, not a second map free of items and zones: that
// map would cut three rectangles per placement for the fallback's few
// placements, and the push finds them as well.
#include <array>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "graspack/packing/free_region_packer.hpp"
#include "graspack/packing/objective.hpp"
#include "graspack/packing/online_packer.hpp"
#include "zone_geometry.hpp"

namespace graspack::packing::detail {

using Key = Area;  // fit_score

class ZonePacker {
 public:
  /// `tie_seed` as in PackParameters: 0 keeps list order on exact ties.
  ZonePacker(Length tray_w, Length tray_h, Objective objective, const Margins& m, std::uint64_t tie_seed = 0);
  std::optional<Placement> place(Length length, Length width, std::optional<JawsAcross> jaws);
  /// Scores the candidates with an objective of one's own (objective.hpp)
  /// instead of the built-in objective's scans.
  void set_objective(std::shared_ptr<const ObjectiveFunction> objective, std::string name);
  /// The tray the objective reads (the online packer's items; the free
  /// regions are this packer's map); set before each place().
  void set_view(const TrayView* view) noexcept { view_ = view; }
  /// False: place() turns the item away (no region is as long and as wide as
  /// its footprint). Most items late in a stream (BR7: 60 %) end here, which
  /// the caller asks inline, before place() builds its frame.
  [[nodiscard]] bool may_fit(Length length, Length width) const noexcept { return items_.may_fit(length, width); }
  /// An object already in the tray: its footprint (and, with margins, its
  /// jaw zones along `jaw_axis`) are taken from both maps.
  void occupy(const Rect& item, Axis jaw_axis);
  /// The map's regions in list order.
  [[nodiscard]] std::vector<Rect> regions() const { return items_.list_rects(); }
  [[nodiscard]] std::size_t region_count() const noexcept { return items_.free_region_count(); }

 private:
  struct Orientation {
    Length w = 0, h = 0;  ///< footprint in the tray
    Axis jaw_axis = Axis::y;
    bool rotated = false;
    Rect enlarged;        ///< enlarge() of the footprint at the origin
    /// What the fallback needs free of items in one region, relative to the
    /// footprint's origin: the column through it that its guarded zones and
    /// its safety zone cover together (under jaws_outer with the zones at
    /// the side's start; `column_at_end` with them at its end).
    Rect column, column_at_end;
  };
  [[nodiscard]] std::size_t orientation_index(const Orientation& o) const noexcept;
  /// Region r's side at corner c across the jaw axis is a tray wall: a
  /// footprint in that corner has no room for its zone there.
  [[nodiscard]] bool at_wall_on_jaw_side(const Rect& r, Corner c, Axis jaw_axis) const noexcept;
  /// The regions that `o`'s column fits (its holders: storage positions), found on first use in a place() call.
  std::span<const std::uint32_t> holders(const Orientation& o);
  /// The storage positions of the regions at least w x h, in storage order,
  /// written to `out` (room for the regions and 4 more; valid until it is
  /// written again).
  std::span<const std::uint32_t> regions_at_least(Length w, Length h, std::uint32_t* out) const;
  /// Some footprint inside region r has its column inside a holder.
  [[nodiscard]] bool column_may_cross(const Rect& r, const Orientation& o);
  /// The column of `o`'s footprint at `item` (inside region r) lies in a holder.
  [[nodiscard]] bool column_held(const Rect& r, const Rect& item, const Orientation& o);
  /// The item's safety zone and guarded zones lie in the tray and each in a
  /// region (free of items); `known_free`, if given, is a region known to be.
  [[nodiscard]] bool zones_free_of_items(const Rect& item, Axis jaw_axis, const Rect* known_free = nullptr) const;
  [[nodiscard]] bool clear_of_guards(const Rect& item) const noexcept;
  /// The fallback: `o`'s footprint (which fits the region) in items_ region
  /// `i`, off the `n_near` guards guards_reaching_into() found for it, or nullopt.
  [[nodiscard]] std::optional<Rect> off_the_guards(std::size_t i, const Orientation& o, std::size_t n_near);
  /// The lowest index among the `n_near` near guards of one that `p` (inside the tray) lies on; n_near if none.
  [[nodiscard]] std::size_t first_guard_under(const Rect& p, std::size_t n_near) const noexcept;

  Objective objective_;
  std::shared_ptr<const ObjectiveFunction> custom_;  // an objective of one's own, or null
  std::string custom_name_;
  const TrayView* view_ = nullptr;
  TrayView current_view_;  // what the objective reads during one place()
  bool free_jaw_axis_;
  ZoneGeometry geometry_;
  bool shared_;  // shared or jaws: zones may overlap zones
  FreeRegionPacker items_;
  Length clearance_, max_opening_;
  std::uint64_t tie_seed_;
  /// Scratch: an item's orientations (two jaw axes at most, each turned or not).
  struct Orientations {
    std::array<Orientation, 4> items;
    std::size_t n = 0;
    void clear() noexcept { n = 0; }
    Orientation& emplace_back() noexcept { return items[n++]; }
    [[nodiscard]] const Orientation* data() const noexcept { return items.data(); }
    [[nodiscard]] const Orientation* begin() const noexcept { return items.data(); }
    [[nodiscard]] const Orientation* end() const noexcept { return items.data() + n; }
  } orientations_;
  /// An item place() turned away: its sides and the jaws it was asked for (-1: none asked).
  struct Rejected {
    Length length, width;
    int jaws;
    // Its compares combined by &: place() matches every entry, and which one is data.
    bool operator==(const Rejected& o) const { return (length == o.length) & (width == o.width) & (jaws == o.jaws); }
  };
  std::vector<Rejected> rejected_;  // since the tray last changed (occupy())
  std::vector<Rect> guards_;  // every tray item's jaw zones grown by the safety margin
  // One allocation (a tray's scratch costs few: BR7 streams are short, and
  // buffers past the allocator's small sizes cost it most) holds, in blocks
  // of guard_capacity_ (a multiple of 4) 32-bit words:
  //   0-3  the guards' edges x0, y0, x1, y1, for clear_of_guards(); past
  //        guards_.size() each holds a guard that overlaps nothing;
  //   4-7  the same for the guards reaching into one region (scratch of
  //        guards_reaching_into(), padded to a multiple of 4 likewise);
  //   8    their indices into guards_;
  // then five lists of storage positions, index_stride_ each: per
  // orientation the regions its column fits (its holders, the first
  // holder_count_), then regions_at_least() for the scans. Only the
  // guards' edges outlive a place() call.
  std::vector<std::int32_t> words_;
  std::size_t guard_capacity_ = 0, index_stride_ = 0;
  [[nodiscard]] const std::int32_t* guard_edges() const noexcept { return words_.data(); }
  [[nodiscard]] std::int32_t* near_edges() noexcept { return words_.data() + 4 * guard_capacity_; }
  [[nodiscard]] const std::int32_t* near_edges() const noexcept { return words_.data() + 4 * guard_capacity_; }
  // Unsigned views of the same words (a signed and an unsigned integer type may alias).
  [[nodiscard]] std::uint32_t* near_index() noexcept { return reinterpret_cast<std::uint32_t*>(words_.data() + 8 * guard_capacity_); }
  [[nodiscard]] const std::uint32_t* near_index() const noexcept { return reinterpret_cast<const std::uint32_t*>(words_.data() + 8 * guard_capacity_); }
  static constexpr std::size_t kGuardBlocks = 9;
  /// Lays the words out for `guard_capacity` guards and lists of `index_stride`, keeping the guards' edges.
  void lay_out(std::size_t guard_capacity, std::size_t index_stride);
  /// Writes to the near blocks the guards overlapping region r, in order; returns how many.
  std::size_t guards_reaching_into(const Rect& r);
  std::array<std::size_t, 4> holder_count_{};
  std::array<bool, 4> holders_known_{};
  static constexpr std::size_t kScanList = 4;  // index_list(): after the four orientations' holders
  [[nodiscard]] std::uint32_t* index_list(std::size_t k) noexcept {
    return reinterpret_cast<std::uint32_t*>(words_.data() + kGuardBlocks * guard_capacity_) + k * index_stride_;
  }
  /// Sizes the lists for `regions` regions and a group's full store
  /// (regions_at_least()); place() calls it before any list is written.
  void make_index_room(std::size_t regions) {
    if (const std::size_t need = regions + 4; index_stride_ < need) lay_out(guard_capacity_, 2 * need);  // rarely, for every list at once
  }
  /// A primary candidate: an orientation's enlarged box at a region's corner.
  struct Candidate {
    Area key, d2;
    std::uint64_t tie;
    std::uint32_t region, orientation;  // storage position; index into orientations_
  };
  std::vector<Candidate> candidates_;  // scratch: the primary's candidates
  /// Gives each of the `n` primary candidates, as key, its rank under the
  /// objective of one's own (equal scores, equal ranks).
  void rank_by_objective(Candidate* cand, std::size_t n);
  /// The place a search chose: its score, footprint, orientation, region,
  /// whether the fallback found it, its corner distance and tie rank.
  struct Best {
    Key key;
    Rect item;
    const Orientation* o;
    std::size_t region;  // storage position in items_
    bool fallback;
    Area dist2;          // the region's corner distance (the list's sort key)
    std::uint64_t tie;   // tie_rank, with a tie seed
  };
  static constexpr Key kTaken = std::numeric_limits<Key>::max();  // no fit scores this
  /// The item's jaw choices and orientations (orientations_); false when its
  /// side bounds or the list of items turned away turn it away.
  bool admit(Length length, Length width, std::optional<JawsAcross> jaws, const Rejected& asked);
  void build_orientations(Length length, Length width, const std::array<JawsAcross, 2>& choices, int n_choices);
  /// Writes the primary's candidates (the regions in `primary`), the best
  /// one's index into `b`; returns how many.
  std::size_t write_candidates(std::span<const std::uint32_t> primary, std::size_t& b);
  /// The paper's rule over the regions in `primary`: the best valid candidate into `best`.
  void place_primary(std::span<const std::uint32_t> primary, Best& best);
  /// The footprint pushed off its neighbours' jaw zones (regions at least fw x fh).
  void place_fallback(Length fw, Length fh, Best& best);
  [[nodiscard]] std::uint64_t rank(const Rect& item, const Orientation& o) const noexcept;
  [[nodiscard]] Rect item_of(const Candidate& c) const noexcept;
  void refresh_view();
  /// The objective's candidate of footprint `item` in region `i` under `o`.
  [[nodiscard]] PlacementCandidate candidate(std::size_t i, const Rect& item, const Orientation& o) const;
  std::vector<std::pair<Score, std::uint32_t>> scored_;  // scratch of rank_by_objective
};

}  // namespace graspack::packing::detail
