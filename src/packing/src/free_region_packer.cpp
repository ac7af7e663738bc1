#include "graspack/packing/free_region_packer.hpp"

#include <algorithm>
#include <array>
#include <stdexcept>

#include "maximal_split.hpp"

namespace graspack::packing {

Rect box_at_corner(const Rect& region, Corner corner, Length w, Length h) {
  switch (corner) {
    case Corner::bottom_left: return {region.x, region.y, w, h};
    case Corner::bottom_right: return {region.x1() - w, region.y, w, h};
    case Corner::top_left: return {region.x, region.y1() - h, w, h};
    case Corner::top_right: return {region.x1() - w, region.y1() - h, w, h};
  }
  return {region.x, region.y, w, h};
}

FreeRegionPacker::FreeRegionPacker(Length tray_w, Length tray_h, Objective objective, SplitRule split)
    : tray_w_(tray_w), tray_h_(tray_h), objective_(objective), split_(split) {
  check_tray(tray_w, tray_h);
  regions_.reserve(64);
  pieces_.reserve(64);
  regions_.push_back(make_region(Rect{0, 0, tray_w, tray_h}));
}

FreeRegion FreeRegionPacker::make_region(const Rect& r) {
  FreeRegion f{r, next_id_++, 0, Corner::bottom_left};
  const std::array<std::pair<Length, Length>, 4> corners = {
      {{r.x, r.y}, {r.x1(), r.y}, {r.x, r.y1()}, {r.x1(), r.y1()}}};
  for (std::size_t k = 0; k < 4; ++k) {
    const Length dx = std::min(corners[k].first, tray_w_ - corners[k].first);
    const Length dy = std::min(corners[k].second, tray_h_ - corners[k].second);
    const Area d2 = dx * dx + dy * dy;
    if (k == 0 || d2 < f.corner_dist2) {
      f.corner_dist2 = d2;
      f.corner = static_cast<Corner>(k);
    }
  }
  return f;
}

void FreeRegionPacker::add_sorted(FreeRegion r) {
  // New regions have the largest id, so they go after every equal distance.
  const auto pos = std::upper_bound(regions_.begin(), regions_.end(), r.corner_dist2,
                                    [](Area d, const FreeRegion& f) { return d < f.corner_dist2; });
  regions_.insert(pos, r);
}

std::optional<Fit> FreeRegionPacker::insert(Length w, Length h) {
  if (w <= 0 || h <= 0) throw std::invalid_argument("box sides must be positive");
  int best = -1;
  bool best_rot = false;
  Area best_vol = 0;
  std::pair<Length, Length> best_dist{0, 0};
  for (std::size_t i = 0; i < regions_.size(); ++i) {
    const Rect& f = regions_[i].rect;
    for (int rot = 0; rot < 2; ++rot) {
      const Length bw = rot ? h : w;
      const Length bh = rot ? w : h;
      if (bw > f.w || bh > f.h) continue;
      bool better = false;
      switch (objective_) {
        case Objective::firstfit:
          better = best < 0;
          break;
        case Objective::bestfitVol: {
          const Area v = f.area() - bw * bh;
          better = best < 0 || v < best_vol;
          if (better) best_vol = v;
          break;
        }
        case Objective::bestfitDist: {
          const Length a = f.w - bw, b = f.h - bh;
          const std::pair<Length, Length> d = a < b ? std::pair{a, b} : std::pair{b, a};
          better = best < 0 || d < best_dist;
          if (better) best_dist = d;
          break;
        }
      }
      if (better) {
        best = static_cast<int>(i);
        best_rot = rot != 0;
      }
    }
    if (objective_ == Objective::firstfit && best >= 0) break;
  }
  if (best < 0) return std::nullopt;
  const FreeRegion& chosen = regions_[static_cast<std::size_t>(best)];
  const Rect box = box_at_corner(chosen.rect, chosen.corner, best_rot ? h : w, best_rot ? w : h);
  if (split_ == SplitRule::maximal)
    split_maximal(box);
  else
    split_guillotine(best, box);
  return Fit{box, best_rot, best};
}

void FreeRegionPacker::occupy(const Rect& r) {
  if (split_ != SplitRule::maximal)
    throw std::invalid_argument("taking an arbitrary rectangle needs the maximal split rule (guillotine regions cut only at a corner)");
  if (!r.empty()) split_maximal(r);
}

bool FreeRegionPacker::holds(const Rect& r) const noexcept {
  return std::any_of(regions_.begin(), regions_.end(), [&](const FreeRegion& f) { return f.rect.contains(r); });
}

void FreeRegionPacker::split_maximal(const Rect& box) {
  pieces_.clear();
  // Keep list order among the survivors; every overlapped region is split.
  std::size_t kept = 0;
  for (std::size_t i = 0; i < regions_.size(); ++i) {
    if (regions_[i].rect.overlaps(box))
      detail::maximal_pieces(regions_[i].rect, box, pieces_);
    else
      regions_[kept++] = regions_[i];
  }
  regions_.resize(kept);
  detail::prune_pieces(pieces_, regions_, [](const FreeRegion& f) -> const Rect& { return f.rect; });
  for (const Rect& p : pieces_) add_sorted(make_region(p));
}

void FreeRegionPacker::split_guillotine(int index, const Rect& box) {
  const Rect f = regions_[static_cast<std::size_t>(index)].rect;
  regions_.erase(regions_.begin() + index);
  const Length rest_w = f.w - box.w, rest_h = f.h - box.h;
  const Length side_x = box.x == f.x ? box.x1() : f.x;  // x of the strip beside the box
  const Length side_y = box.y == f.y ? box.y1() : f.y;  // y of the strip above/below it
  const Length box_x = box.x, box_y = box.y;
  // A: cut along the box's vertical side (full-height strip beside it).
  const Rect a1{side_x, f.y, rest_w, f.h}, a2{box_x, side_y, box.w, rest_h};
  // B: cut along its horizontal side (full-width strip above or below it).
  const Rect b1{f.x, side_y, f.w, rest_h}, b2{side_x, box_y, rest_w, box.h};
  const bool use_a = std::max(a1.area(), a2.area()) >= std::max(b1.area(), b2.area());
  for (const Rect& r : use_a ? std::array{a1, a2} : std::array{b1, b2})
    if (!r.empty()) add_sorted(make_region(r));
}

}  // namespace graspack::packing
