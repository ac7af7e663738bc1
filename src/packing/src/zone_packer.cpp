#include "zone_packer.hpp"

#include <stdexcept>
#include <utility>

namespace graspack::packing::detail {
namespace {

using Key = std::pair<Area, Area>;

/// The objective's measure of a w x h box in `region` (smaller is better).
Key score(Objective objective, const Rect& region, Length w, Length h) {
  switch (objective) {
    case Objective::firstfit: return {0, 0};
    case Objective::bestfitVol: return {region.area() - w * h, 0};
    case Objective::bestfitDist: {
      const Length a = region.w - w, b = region.h - h;
      return a < b ? Key{a, b} : Key{b, a};
    }
  }
  return {0, 0};
}

}  // namespace

ZonePacker::ZonePacker(Length tray_w, Length tray_h, Objective objective, const Margins& m)
    : objective_(objective),
      margins_(m),
      shared_(m.policy != MarginPolicy::paper),
      items_(tray_w, tray_h, objective),
      zones_(tray_w, tray_h, objective) {}

bool ZonePacker::zones_free_of_items(const Rect& item, Axis jaw_axis) const {
  if (!items_.holds(safety_zone(item, margins_))) return false;
  for (const Rect& z : jaw_zones(item, jaw_axis, margins_))
    if (!items_.holds(z)) return false;
  return true;
}

std::optional<Placement> ZonePacker::place(Length length, Length width, std::optional<JawsAcross> jaws) {
  // Unrotated the item's length runs along x; jaws across the width close along y.
  const JawsAcross by_default = width <= length ? JawsAcross::width : JawsAcross::length;
  std::vector<JawsAcross> choices{jaws.value_or(by_default)};
  if (!jaws && margins_.free_jaw_axis) {
    const JawsAcross other = by_default == JawsAcross::width ? JawsAcross::length : JawsAcross::width;
    const Length side = other == JawsAcross::width ? width : length;
    if (side + 2 * from_mm(margins_.clearance_mm) <= from_mm(margins_.max_opening_mm)) choices.push_back(other);
  }
  orientations_.clear();
  for (const JawsAcross choice : choices)
    for (const bool rotated : {false, true}) {
      Orientation o;
      o.rotated = rotated;
      o.w = rotated ? width : length;
      o.h = rotated ? length : width;
      o.jaw_axis = ((choice == JawsAcross::width) != rotated) ? Axis::y : Axis::x;
      o.enlarged = enlarge(Rect{0, 0, o.w, o.h}, o.jaw_axis, margins_);
      orientations_.push_back(o);
    }

  struct Best {
    Key key;
    Rect item;
    const Orientation* o;
    int index;
  };
  std::optional<Best> best;
  const auto& ri = items_.free_rects();
  for (std::size_t i = 0; i < ri.size(); ++i) {
    const FreeRegion r{ri[i], 0, 0, items_.corner(i)};
    for (const Orientation& o : orientations_) {
      if (o.enlarged.w > r.rect.w || o.enlarged.h > r.rect.h) continue;
      // Under shared and jaws the zones are not the item's alone (they may
      // lie on neighbours' zones), so the fit that counts is the
      // footprint's: BR1-BR7, jaws + free jaw axis, bestfitDist 74.2 %
      // against 73.4 % scoring the enlarged box.
      const Key key = shared_ ? score(objective_, r.rect, o.w, o.h) : score(objective_, r.rect, o.enlarged.w, o.enlarged.h);
      if (best && !(key < best->key)) continue;
      const Rect e = box_at_corner(r.rect, r.corner, o.enlarged.w, o.enlarged.h);
      const Rect item{e.x - o.enlarged.x, e.y - o.enlarged.y, o.w, o.h};
      if (shared_ && !zones_.holds(item)) continue;  // on a neighbour's jaw zone
      best = Best{key, item, &o, static_cast<int>(i)};
    }
    if (objective_ == Objective::firstfit && best) break;
  }
  // Beside a neighbour's zone only when the paper's rule finds no place: as
  // equal competitors these candidates, in the tighter map, win too often and
  // leave slivers (BR1-BR7, jaws + free jaw axis, bestfitDist: 69.7 % against 74.2 %).
  if (shared_ && !best) {
    const auto& rz = zones_.free_rects();
    for (std::size_t j = 0; j < rz.size(); ++j) {
      const FreeRegion r{rz[j], 0, 0, zones_.corner(j)};
      for (const Orientation& o : orientations_) {
        if (o.w > r.rect.w || o.h > r.rect.h) continue;
        const Key key = score(objective_, r.rect, o.w, o.h);
        if (best && !(key < best->key)) continue;
        const Rect item = box_at_corner(r.rect, r.corner, o.w, o.h);
        if (!zones_free_of_items(item, o.jaw_axis)) continue;
        best = Best{key, item, &o, static_cast<int>(ri.size() + j)};
      }
      if (objective_ == Objective::firstfit && best) break;
    }
  }
  if (!best) return std::nullopt;
  Placement p;
  p.item = best->item;
  p.jaw_axis = best->o->jaw_axis;
  p.rotated = best->o->rotated;
  p.enlarged = enlarge(p.item, p.jaw_axis, margins_);
  p.region_index = best->index;
  occupy(p.item, p.jaw_axis);
  p.free_regions = static_cast<int>(items_.free_rects().size());
  return p;
}

void ZonePacker::occupy(const Rect& item, Axis jaw_axis) {
  if (!shared_) {
    items_.occupy(enlarge(item, jaw_axis, margins_));
    return;
  }
  items_.occupy(item);
  zones_.occupy(item);
  for (const Rect& z : jaw_zones(item, jaw_axis, margins_)) zones_.occupy(z);
}

}  // namespace graspack::packing::detail
