#pragma once
// The paper's online free-region delivery planner.
//
// Baumgartl & Henrich, section 3 "Delivery Planning" and Figure 3. Free
// regions are axis-aligned rectangles, initially the whole tray, kept in a
// list sorted by the minimum distance between any region corner and any tray
// corner (ties: order of formation). A box goes to the corner of the chosen
// region that is closest to a tray corner. Objectives: firstfit, bestfitVol,
// bestfitDist (candidates visited in list order, 0 degrees before 90).
//
// The list order is kept implicitly: the regions are stored in order of
// formation (free_rects()), and every choice the list order decides is made
// by comparing (objective key, corner distance, then storage position), which
// picks the region the sorted list would. The list is materialised only for
// output (regions(), list_rects(), Fit::region_index). Keeping it sorted cost
// a merge per box, 12 % of bestfitDist's time on BR7, for no other reader.
//
// Where graspack departs from the paper, and why:
//  - SplitRule::maximal (default): the paper splits only the chosen region
//    into the box and two maximal rectangles. With maximal rectangles the
//    regions overlap, so every region the box overlaps is split (into up to
//    four maximal rectangles) and regions contained in others are dropped;
//    otherwise later boxes would overlap earlier ones.
//  - SplitRule::guillotine: the other reading, regions stay disjoint; the
//    chosen region becomes the box plus two rectangles, cut so that the larger
//    of the two is as large as possible.
//  - bestfitVol compares areas (the paper says "volume" of a 2D region).
#include <algorithm>
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "graspack/packing/geometry.hpp"

namespace graspack::packing {

class ObjectiveFunction;
struct PlacementContext;

enum class Objective { firstfit, bestfitVol, bestfitDist };
enum class SplitRule { maximal, guillotine };

/// Corner of a rectangle, in the order ties are broken.
enum class Corner : std::uint8_t { bottom_left, bottom_right, top_left, top_right };

struct FreeRegion {
  Rect rect;
  std::uint64_t id = 0;      ///< order of formation (0 = the initial tray)
  Area corner_dist2 = 0;     ///< squared distance of its nearest corner to a tray corner
  Corner corner = Corner::bottom_left;  ///< that corner: where a box is put
};

/// Where a box went: its rectangle, whether it was turned by 90 degrees, and
/// the list position (not the storage position) of the region it was put into.
struct Fit {
  Rect box;
  bool rotated = false;
  int region_index = 0;
};

class FreeRegionPacker {
 public:
  /// `tie_seed` 0: exact ties go by list order (the paper's: corner distance,
  /// then age); otherwise equal corner distances among equal fits (and the two
  /// rotations of one region) are ranked by tie_rank(tie_seed, region, rotation).
  FreeRegionPacker(Length tray_w, Length tray_h, Objective objective, SplitRule split = SplitRule::maximal,
                   std::uint64_t tie_seed = 0);

  /// Places a w x h box (0 degrees) or h x w (90 degrees); nullopt when it fits nowhere.
  std::optional<Fit> insert(Length w, Length h);
  /// Scores candidates with an objective of one's own (objective.hpp; `name`
  /// in its errors) instead of the built-in objective, the generic way.
  void set_objective(std::shared_ptr<const ObjectiveFunction> objective, std::string name);
  /// What that objective sees besides the region and the box: the tray and
  /// the item's margins (objective.hpp); set before each insert, or null.
  void set_context(const PlacementContext* context) noexcept { context_ = context; }
  /// Where insert() would put it, without putting it: the objective's key
  /// (fit_key; smaller is better, then the region's corner distance), the
  /// region and the rotation. The offline global best fit compares these
  /// across items.
  struct Candidate {
    std::pair<Area, Area> key;
    Area corner_dist2 = 0;
    int index = -1;  ///< storage position (free_rects())
    bool rotated = false;
  };
  [[nodiscard]] std::optional<Candidate> find(Length w, Length h) const;
  /// Puts the box find() chose for w x h.
  Fit insert_at(const Candidate& c, Length w, Length h);
  /// Marks `r` as taken: every region it overlaps is split. Maximal split
  /// rule only (throws std::invalid_argument under guillotine).
  void occupy(const Rect& r);
  /// False when no free region can take a w x h box in either rotation,
  /// judged from two numbers: the largest shorter side and the largest
  /// longer side among the regions. Late in a stream most items fit nowhere
  /// and are turned away here instead of by a scan of every region; true
  /// promises nothing (find() decides).
  [[nodiscard]] bool may_fit(Length w, Length h) const noexcept {
    return ((w < h ? w : h) <= max_short_) & ((w < h ? h : w) <= max_long_);
  }
  /// The free regions in list order.
  [[nodiscard]] std::vector<FreeRegion> regions() const;
  /// Their rectangles alone, in list order.
  [[nodiscard]] std::vector<Rect> list_rects() const;
  /// The rectangles in storage order (order of formation): what the scans
  /// read; corner(i), corner_dist2(i) and list_position(i) take these positions.
  [[nodiscard]] const std::vector<Rect>& free_rects() const noexcept { return rects_; }
  [[nodiscard]] std::size_t free_region_count() const noexcept { return rects_.size(); }
  /// The corner of stored region `i` nearest a tray corner: where a box goes.
  [[nodiscard]] Corner corner(std::size_t i) const noexcept { return meta_[i].corner; }
  /// Squared distance of that corner to its tray corner: the list's sort key.
  [[nodiscard]] Area corner_dist2(std::size_t i) const noexcept { return meta_[i].corner_dist2; }
  /// Where stored region `i` stands in the list: the regions nearer a tray
  /// corner, and those as near but formed earlier, come before it.
  [[nodiscard]] std::size_t list_position(std::size_t i) const noexcept;
  [[nodiscard]] Objective objective() const noexcept { return objective_; }
  [[nodiscard]] Length tray_w() const noexcept { return tray_w_; }
  [[nodiscard]] Length tray_h() const noexcept { return tray_h_; }

 private:
  // The list is kept as two parallel arrays so the scans (candidates,
  // overlaps, containment) stream through rectangles only, as MaxRects does.
  struct Meta {
    std::uint64_t id = 0;
    Area corner_dist2 = 0;
    Corner corner = Corner::bottom_left;
  };
  Meta make_meta(const Rect& r);
  /// Appends `pieces_` (new regions, in order of formation).
  void add_pieces();
  /// Stored positions in list order.
  [[nodiscard]] std::vector<std::size_t> list_order() const;
  [[nodiscard]] std::optional<Candidate> find_by_objective(Length w, Length h) const;
  // find()'s paths: firstfit and the scored objectives without a tie seed
  // (the common, fast cases), and any built-in objective with one.
  [[nodiscard]] std::optional<Candidate> find_nearest_fit(Length w, Length h) const;
  [[nodiscard]] std::optional<Candidate> find_best_score(Length w, Length h) const;
  [[nodiscard]] std::optional<Candidate> find_with_ties(Length w, Length h) const;
  void split_maximal(const Rect& box);
  // split_maximal's stages: cut the regions the box overlaps into pieces
  // (the others survive), drop pieces another piece or survivor contains,
  // and keep the rest in list order.
  void cut_overlapping(const Rect& box);
  void drop_contained_pieces();
  void keep_surviving_pieces();
  void split_guillotine(int index, const Rect& box);
  void update_side_bounds();

  Length tray_w_, tray_h_;
  Objective objective_;
  SplitRule split_;
  std::uint64_t tie_seed_;
  std::shared_ptr<const ObjectiveFunction> custom_;  // an objective of one's own, or null
  std::string custom_name_;
  const PlacementContext* context_ = nullptr;
  std::uint64_t next_id_ = 0;
  std::vector<Rect> rects_;
  std::vector<Meta> meta_;
  // Over the regions: the largest shorter side and the largest longer side (may_fit()).
  Length max_short_ = 0, max_long_ = 0;
  // Scratch, kept to avoid allocation per insert.
  std::vector<Rect> pieces_;
  std::array<std::vector<std::size_t>, 4> touching_;  // survivors ending on the box's edge line, per side
  std::array<std::vector<std::uint32_t>, 4> by_side_;  // piece indices left, right, below, above the box
  // Per side, parallel to by_side_: a piece's three free edges (the fourth is
  // the box's edge, shared by all), oriented so that containment is
  // reach <= reach, lo <= lo, hi >= hi.
  struct SideEdges {
    Length reach, lo, hi;
    Area parent_dist2;  // the cut region's corner distance: its place in the list
  };
  // Per piece: its cut region's corner distance. Pieces are formed in the
  // list order of the regions they are cut from (the paper's list, which is
  // where the old regions stood), so the pieces of one box are ordered by it,
  // stably, before they are numbered.
  std::vector<Area> piece_dist2_;
  std::array<std::vector<SideEdges>, 4> side_edges_;
};

/// The objectives' measure of a w x h box that fits `region`, smaller is
/// better: bestfitVol the leftover area, bestfitDist the sorted pair of
/// per-axis leftovers; firstfit ranks every fit alike (list order decides).
inline std::pair<Area, Area> fit_key(Objective objective, const Rect& region, Length w, Length h) {
  switch (objective) {
    case Objective::bestfitVol: return {region.area() - w * h, 0};
    case Objective::bestfitDist: {
      const Length a = region.w - w, b = region.h - h;
      return a < b ? std::pair{a, b} : std::pair{b, a};
    }
    case Objective::firstfit: break;
  }
  return {0, 0};
}

/// fit_key as one integer, in the same order (for a box that fits, sides
/// within kMaxLength < 2^30 micrometres): bestfitDist's smaller leftover
/// packed above the larger. What the scans compare.
inline Area fit_score(Objective objective, const Rect& region, Length w, Length h) {
  switch (objective) {
    case Objective::bestfitVol: return region.area() - w * h;
    case Objective::bestfitDist: {
      // min and max by arithmetic: GCC branches on std::min here, and which
      // leftover is shorter is data (the scans score every region).
      const Length a = region.w - w, b = region.h - h;
      const Length d = (a - b) & ((a - b) >> 63);  // a - b if a < b, else 0
      return ((b + d) << 31) + (a - d);
    }
    case Objective::firstfit: break;
  }
  return 0;
}

/// The rectangle of a w x h box put into `region` at `corner`. Inline: a
/// rectangle returned through memory from another translation unit and read
/// back at once stalls on store forwarding (the zone packer asks for it per
/// candidate).
inline Rect box_at_corner(const Rect& region, Corner corner, Length w, Length h) {
  // Arithmetic, not a choice: which corner is data (Corner's order: bit 0
  // right, bit 1 top), and the zone packer asks for several corners a call.
  const auto c = static_cast<Length>(corner);
  const Length right = -(c & 1), top = -((c >> 1) & 1);  // all ones or zero
  return Rect{region.x + ((region.w - w) & right), region.y + ((region.h - h) & top), w, h};
}

}  // namespace graspack::packing
