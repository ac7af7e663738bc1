#pragma once
// Guillotine online packing with best area fit and the shorter-axis split
// (Jylänki 2010), graspack's own implementation; free rectangles stay
// disjoint and are not merged.
#include <optional>
#include <vector>

#include "graspack/packing/free_region_packer.hpp"  // Fit
#include "graspack/packing/geometry.hpp"

namespace graspack::packing {

class GuillotinePacker {
 public:
  /// `tie_seed` 0: of equal leftover areas the first free rectangle wins;
  /// otherwise the one tie_rank(tie_seed, free rectangle, rotation) ranks first.
  GuillotinePacker(Length tray_w, Length tray_h, std::uint64_t tie_seed = 0);
  std::optional<Fit> insert(Length w, Length h);
  [[nodiscard]] const std::vector<Rect>& free_rects() const noexcept { return free_; }

 private:
  std::uint64_t tie_seed_;
  std::vector<Rect> free_;
};

}  // namespace graspack::packing
