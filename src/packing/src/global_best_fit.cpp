// The offline global best fit reference (Jylänki 2010, section "global best
// fit"): with every item known, each step places the (item, free rectangle,
// rotation) the rule scores best over all remaining items, until none fits.
#include <algorithm>
#include <optional>
#include <vector>

#include "graspack/packing/free_region_packer.hpp"
#include "graspack/packing/maxrects.hpp"
#include "graspack/packing/online_packer.hpp"

namespace graspack::packing {
namespace {

Axis other(Axis a) { return a == Axis::x ? Axis::y : Axis::x; }

/// Items of one size: the stream's copies are interchangeable, so a step
/// asks the packer once per size, not once per item.
struct Size {
  Length length = 0, width = 0;
  Axis jaw_axis = Axis::y;  ///< unrotated: the jaws close across the shorter side, as online
  Rect enlarged, enlarged_rotated;  ///< enlarge() of the footprint at the origin, per orientation
  std::vector<std::size_t> left;    ///< stream positions not yet placed, last one taken first
  bool dead = false;                ///< fits nowhere now, so nowhere later (free space only shrinks)
};

template <class Packer, class Less>
Layout global_best_fit(Packer packer, Length tray_w, Length tray_h, const std::vector<ItemBox>& items, const Margins& m,
                       Algorithm rule, Less less) {
  std::vector<Size> sizes;
  for (std::size_t i = 0; i < items.size(); ++i) {
    const ItemBox& it = items[i];
    auto s = std::find_if(sizes.begin(), sizes.end(),
                          [&](const Size& z) { return z.length == it.length && z.width == it.width; });
    if (s == sizes.end()) {
      Size z;
      z.length = it.length;
      z.width = it.width;
      z.jaw_axis = default_jaw_axis(it.length, it.width);
      z.enlarged = enlarge(Rect{0, 0, it.length, it.width}, z.jaw_axis, m);
      z.enlarged_rotated = enlarge(Rect{0, 0, it.width, it.length}, other(z.jaw_axis), m);
      sizes.push_back(z);
      s = sizes.end() - 1;
    }
    s->left.insert(s->left.begin(), i);
  }
  // Larger items first among equal scores (then first seen): the offline
  // convention of the sorted reference.
  std::stable_sort(sizes.begin(), sizes.end(),
                   [](const Size& a, const Size& b) { return a.length * a.width > b.length * b.width; });
  Layout out;
  out.tray_w = tray_w;
  out.tray_h = tray_h;
  out.params.algorithm = rule;
  out.params.margins = m;
  out.offered = items.size();
  out.free_regions_max = packer.free_rects().size();
  for (;;) {
    Size* best = nullptr;
    typename Packer::Candidate best_c;
    for (Size& s : sizes) {
      if (s.dead || s.left.empty()) continue;
      const auto c = packer.find(s.enlarged.w, s.enlarged.h);
      if (!c) {
        s.dead = true;
        continue;
      }
      if (!best || less(*c, best_c)) best = &s, best_c = *c;
    }
    if (!best) break;
    const Fit f = packer.insert_at(best_c, best->enlarged.w, best->enlarged.h);
    const Rect& e = f.rotated ? best->enlarged_rotated : best->enlarged;
    Placement p;
    p.rotated = f.rotated;
    p.jaw_axis = f.rotated ? other(best->jaw_axis) : best->jaw_axis;
    p.item = Rect{f.box.x - e.x, f.box.y - e.y, f.rotated ? best->width : best->length,
                  f.rotated ? best->length : best->width};
    p.enlarged = f.box;
    p.region_index = f.region_index;
    p.free_regions = static_cast<int>(packer.free_rects().size());
    out.free_regions_max = std::max(out.free_regions_max, packer.free_rects().size());
    out.placements.push_back(p);
    best->left.pop_back();
  }
  for (const Size& s : sizes)
    for (std::size_t k = 0; k < s.left.size(); ++k) out.placements.emplace_back();  // rejected
  out.has_free_regions = true;
  if constexpr (requires { packer.list_rects(); }) out.free_regions = packer.list_rects();
  else out.free_regions = packer.free_rects();
  return out;
}

}  // namespace

Layout pack_global_best_fit(Length tray_w, Length tray_h, const std::vector<ItemBox>& items, const Margins& m) {
  if (m.policy != MarginPolicy::paper || m.free_jaw_axis)
    throw std::invalid_argument("the offline references take the paper's margin policy with a fixed jaw axis");
  Layout best;
  bool first = true;
  const auto keep = [&](Layout l) {
    if (first || l.density() > best.density()) best = std::move(l);
    first = false;
  };
  const auto maxrects_less = [](const MaxRectsPacker::Candidate& a, const MaxRectsPacker::Candidate& b) {
    return a.s1 < b.s1 || (a.s1 == b.s1 && a.s2 < b.s2);
  };
  const auto region_less = [](const FreeRegionPacker::Candidate& a, const FreeRegionPacker::Candidate& b) {
    return a.key < b.key || (a.key == b.key && a.corner_dist2 < b.corner_dist2);
  };
  for (const auto& [name, h] : {std::pair{"maxrects_bssf", MaxRectsHeuristic::BSSF}, std::pair{"maxrects_blsf", MaxRectsHeuristic::BLSF},
                                std::pair{"maxrects_baf", MaxRectsHeuristic::BAF}, std::pair{"maxrects_bl", MaxRectsHeuristic::BL},
                                std::pair{"maxrects_cp", MaxRectsHeuristic::CP}})
    keep(global_best_fit(MaxRectsPacker(tray_w, tray_h, h), tray_w, tray_h, items, m, Algorithm::named(name), maxrects_less));
  for (const auto& [name, o] : {std::pair{"bestfitVol", Objective::bestfitVol}, std::pair{"bestfitDist", Objective::bestfitDist}})
    keep(global_best_fit(FreeRegionPacker(tray_w, tray_h, o), tray_w, tray_h, items, m, Algorithm::named(name), region_less));
  return best;
}

}  // namespace graspack::packing
