#pragma once
// MaxRects online packing (Jylänki, "A Thousand Ways to Pack the Bin", 2010),
// graspack's own implementation, as a baseline for the paper's objectives.
// Free space is the set of maximal free rectangles; a box goes to the
// bottom-left corner of the free rectangle the heuristic scores best.
#include <optional>
#include <vector>

#include "graspack/packing/free_region_packer.hpp"  // Fit
#include "graspack/packing/geometry.hpp"

namespace graspack::packing {

enum class MaxRectsHeuristic {
  BSSF,  ///< best short side fit: minimise the smaller leftover side
  BLSF,  ///< best long side fit: minimise the larger leftover side
  BAF,   ///< best area fit: minimise leftover area, then the short side
  BL,    ///< bottom-left (Tetris): minimise the box's top, then its x
  CP,    ///< contact point: maximise the box perimeter touching walls and boxes
};

class MaxRectsPacker {
 public:
  /// `tie_seed` 0: of equal scores the first in the free list wins (Jylänki's
  /// rule); otherwise the one tie_rank(tie_seed, free rectangle, rotation) ranks first.
  MaxRectsPacker(Length tray_w, Length tray_h, MaxRectsHeuristic heuristic, std::uint64_t tie_seed = 0);
  std::optional<Fit> insert(Length w, Length h);
  /// Where insert() would put a w x h box, without putting it: the
  /// heuristic's score (smaller is better, compared as (s1, s2)), the free
  /// rectangle and the rotation. The offline global best fit compares these
  /// across items.
  struct Candidate {
    Length s1 = 0, s2 = 0;
    int index = -1;
    bool rotated = false;
  };
  [[nodiscard]] std::optional<Candidate> find(Length w, Length h) const;
  /// Puts the box find() chose for w x h.
  Fit insert_at(const Candidate& c, Length w, Length h);
  /// Marks `r` as taken (an object already in the tray), as if it had been inserted there.
  void occupy(const Rect& r) { place(r); }
  [[nodiscard]] const std::vector<Rect>& free_rects() const noexcept { return free_; }

 private:
  [[nodiscard]] Length contact_score(const Rect& r) const;
  void place(const Rect& box);

  Length tray_w_, tray_h_;
  MaxRectsHeuristic heuristic_;
  std::uint64_t tie_seed_;
  std::vector<Rect> free_;
  std::vector<Rect> used_;  // for the contact-point score
  std::vector<Rect> pieces_;
};

}  // namespace graspack::packing
