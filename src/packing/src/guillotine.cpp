#include "graspack/packing/guillotine.hpp"

#include <limits>
#include <stdexcept>

namespace graspack::packing {

GuillotinePacker::GuillotinePacker(Length tray_w, Length tray_h, std::uint64_t tie_seed) : tie_seed_(tie_seed) {
  check_tray(tray_w, tray_h);
  free_.push_back(Rect{0, 0, tray_w, tray_h});
}

std::optional<Fit> GuillotinePacker::insert(Length w, Length h) {
  if (w <= 0 || h <= 0) throw std::invalid_argument("box sides must be positive");
  Area best_area = std::numeric_limits<Area>::max();
  int best = -1;
  bool best_rot = false;
  std::uint64_t best_tie = 0;
  for (std::size_t i = 0; i < free_.size(); ++i) {
    const Rect& f = free_[i];
    for (int rot = 0; rot < 2; ++rot) {
      const Length bw = rot ? h : w, bh = rot ? w : h;
      if (bw > f.w || bh > f.h) continue;
      const Area leftover = f.area() - bw * bh;
      const bool tie = leftover == best_area;
      if (tie && tie_seed_ == 0) continue;
      const std::uint64_t t = tie_seed_ != 0 ? tie_rank(tie_seed_, f, static_cast<std::uint64_t>(rot)) : 0;
      if (leftover < best_area || (tie && t < best_tie)) {
        best_area = leftover;
        best = static_cast<int>(i);
        best_rot = rot != 0;
        best_tie = t;
      }
    }
  }
  if (best < 0) return std::nullopt;
  const Rect f = free_[static_cast<std::size_t>(best)];
  const Rect box{f.x, f.y, best_rot ? h : w, best_rot ? w : h};
  // Shorter-axis split: cut across the free rectangle's shorter side, so the
  // larger leftover keeps the longer side.
  const bool horizontal = f.w <= f.h;
  const Rect top{f.x, box.y1(), horizontal ? f.w : box.w, f.h - box.h};
  const Rect right{box.x1(), f.y, f.w - box.w, horizontal ? box.h : f.h};
  free_.erase(free_.begin() + best);
  if (!top.empty()) free_.push_back(top);
  if (!right.empty()) free_.push_back(right);
  return Fit{box, best_rot, best};
}

}  // namespace graspack::packing
