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
  GuillotinePacker(Length tray_w, Length tray_h);
  std::optional<Fit> insert(Length w, Length h);
  [[nodiscard]] const std::vector<Rect>& free_rects() const noexcept { return free_; }

 private:
  std::vector<Rect> free_;
};

}  // namespace graspack::packing
