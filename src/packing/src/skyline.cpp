#include "graspack/packing/skyline.hpp"

#include <limits>
#include <stdexcept>

namespace graspack::packing {

SkylinePacker::SkylinePacker(Length tray_w, Length tray_h, std::uint64_t tie_seed)
    : tray_w_(tray_w), tray_h_(tray_h), tie_seed_(tie_seed) {
  check_tray(tray_w, tray_h);
  sky_.push_back(Segment{0, 0, tray_w});
}

Length SkylinePacker::rest_height(std::size_t i, Length w, Length h) const {
  const Length x = sky_[i].x;
  if (x + w > tray_w_) return -1;
  Length y = 0, covered = 0;
  for (std::size_t j = i; covered < w; ++j) {
    y = std::max(y, sky_[j].y);
    if (y + h > tray_h_) return -1;
    covered = sky_[j].x + sky_[j].w - x;
  }
  return y;
}

std::optional<Fit> SkylinePacker::insert(Length w, Length h) {
  if (w <= 0 || h <= 0) throw std::invalid_argument("box sides must be positive");
  constexpr Length kInf = std::numeric_limits<Length>::max();
  Length best_top = kInf, best_seg_w = kInf;
  int best = -1;
  Rect box{};
  bool best_rot = false;
  std::uint64_t best_tie = 0;
  for (std::size_t i = 0; i < sky_.size(); ++i) {
    for (int rot = 0; rot < 2; ++rot) {
      const Length bw = rot ? h : w, bh = rot ? w : h;
      const Length y = rest_height(i, bw, bh);
      if (y < 0) continue;
      // Bottom-left: lowest top edge, then the narrower segment (less waste).
      const Rect here{sky_[i].x, y, bw, bh};
      const bool tie = y + bh == best_top && sky_[i].w == best_seg_w;
      if (tie && tie_seed_ == 0) continue;
      const std::uint64_t t = tie_seed_ != 0 ? tie_rank(tie_seed_, here, static_cast<std::uint64_t>(rot)) : 0;
      if (y + bh < best_top || (y + bh == best_top && sky_[i].w < best_seg_w) || (tie && t < best_tie)) {
        best_top = y + bh;
        best_seg_w = sky_[i].w;
        best = static_cast<int>(i);
        best_rot = rot != 0;
        best_tie = t;
        box = here;
      }
    }
  }
  if (best < 0) return std::nullopt;
  add_level(static_cast<std::size_t>(best), box);
  return Fit{box, best_rot, best};
}

void SkylinePacker::add_level(std::size_t i, const Rect& box) {
  sky_.insert(sky_.begin() + static_cast<std::ptrdiff_t>(i), Segment{box.x, box.y1(), box.w});
  // Cut the segments now under the new one.
  for (std::size_t j = i + 1; j < sky_.size();) {
    Segment& s = sky_[j];
    if (s.x >= box.x1()) break;
    const Length shrink = box.x1() - s.x;
    if (shrink >= s.w) {
      sky_.erase(sky_.begin() + static_cast<std::ptrdiff_t>(j));
      continue;
    }
    s.x += shrink;
    s.w -= shrink;
    break;
  }
  // Merge neighbours at the same height.
  for (std::size_t j = 0; j + 1 < sky_.size();) {
    if (sky_[j].y == sky_[j + 1].y) {
      sky_[j].w += sky_[j + 1].w;
      sky_.erase(sky_.begin() + static_cast<std::ptrdiff_t>(j + 1));
    } else {
      ++j;
    }
  }
}

}  // namespace graspack::packing
