#include "graspack/validation/packing_adapter.hpp"

#include <fmt/format.h>

namespace graspack::validation {
namespace {
using packing::Length;
using packing::Rect;

Polygon poly(const Rect& r) {
  return rectangle(static_cast<double>(r.x), static_cast<double>(r.y), static_cast<double>(r.x1()),
                   static_cast<double>(r.y1()));
}
Length jaw_depth(const packing::Margins& m) { return packing::from_mm(m.jaw_mm) + packing::from_mm(m.clearance_mm); }
}  // namespace

std::vector<Polygon> jaw_zones(const Rect& item, packing::Axis jaw_axis, Length depth) {
  if (depth <= 0) return {};
  if (jaw_axis == packing::Axis::y)
    return {poly(Rect{item.x, item.y - depth, item.w, depth}), poly(Rect{item.x, item.y1(), item.w, depth})};
  return {poly(Rect{item.x - depth, item.y, depth, item.h}), poly(Rect{item.x1(), item.y, depth, item.h})};
}

LayoutInput from_layout(const packing::Layout& layout) {
  LayoutInput in;
  in.tray_w = static_cast<double>(layout.tray_w);
  in.tray_h = static_cast<double>(layout.tray_h);
  in.units_per_mm = static_cast<double>(packing::kPerMm);
  const Length depth = jaw_depth(layout.params.margins);
  int k = 0;
  for (std::size_t i = 0; i < layout.placements.size(); ++i) {
    const auto& p = layout.placements[i];
    if (!p) continue;
    in.items.push_back({poly(p->item), poly(p->enlarged), jaw_zones(p->item, p->jaw_axis, depth),
                        fmt::format("item {} (stream item {})", k++, i)});
  }
  in.check_free_regions = layout.has_free_regions;
  for (const Rect& r : layout.free_regions) in.free_regions.push_back(poly(r));
  return in;
}

LayoutInput from_stored(const packing::StoredLayout& layout) {
  LayoutInput in;
  in.tray_w = static_cast<double>(layout.tray_w);
  in.tray_h = static_cast<double>(layout.tray_h);
  in.units_per_mm = static_cast<double>(packing::kPerMm);
  const Length depth = jaw_depth(layout.margins);
  for (const auto& row : layout.rows)
    in.items.push_back({poly(row.placement.item), poly(row.placement.enlarged),
                        jaw_zones(row.placement.item, row.placement.jaw_axis, depth),
                        fmt::format("item {} (stream item {})", row.seq, row.item)});
  in.check_free_regions = layout.has_regions;
  for (const Rect& r : layout.free_regions) in.free_regions.push_back(poly(r));
  return in;
}

}  // namespace graspack::validation
