#include "graspack/packing/shelf.hpp"

#include <stdexcept>

namespace graspack::packing {

ShelfPacker::ShelfPacker(Length tray_w, Length tray_h) : tray_w_(tray_w), tray_h_(tray_h) { check_tray(tray_w, tray_h); }

std::optional<Fit> ShelfPacker::insert(Length w, Length h) {
  if (w <= 0 || h <= 0) throw std::invalid_argument("box sides must be positive");
  // Orientations: the one taking less shelf length first (the taller one).
  const bool taller_turned = w > h;
  for (std::size_t i = 0; i < shelves_.size(); ++i) {
    Shelf& s = shelves_[i];
    for (const bool turned : {taller_turned, !taller_turned}) {
      const Length bw = turned ? h : w, bh = turned ? w : h;
      if (bh <= s.height && s.used + bw <= tray_w_) {
        Fit f{Rect{s.used, s.y, bw, bh}, turned, static_cast<int>(i)};
        s.used += bw;
        return f;
      }
    }
  }
  // A new shelf on top, the item lying flat so the shelf is as low as it can be.
  const Length top = shelves_.empty() ? 0 : shelves_.back().y + shelves_.back().height;
  for (const bool turned : {!taller_turned, taller_turned}) {
    const Length bw = turned ? h : w, bh = turned ? w : h;
    if (bw <= tray_w_ && top + bh <= tray_h_) {
      shelves_.push_back(Shelf{top, bh, bw});
      return Fit{Rect{0, top, bw, bh}, turned, static_cast<int>(shelves_.size() - 1)};
    }
  }
  return std::nullopt;
}

}  // namespace graspack::packing
