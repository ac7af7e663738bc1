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

ItemInput item_input(const packing::TrayItem& p, const packing::Margins& m, Length tray_w, Length tray_h, std::string name) {
  ItemInput it;
  it.footprint = poly(p.item);
  it.enlarged = poly(m.policy == packing::MarginPolicy::paper ? packing::enlarge(p.item, p.jaw_axis, m) : p.item);
  for (const Rect& z : packing::jaw_zones(p.item, p.jaw_axis, m, tray_w, tray_h)) it.jaw_zones.push_back(poly(z));
  if (packing::from_mm(m.safety_mm) > 0) it.keep_clear = poly(packing::safety_zone(p.item, m));
  it.name = std::move(name);
  return it;
}
}  // namespace

LayoutInput from_layout(const packing::Layout& layout) {
  LayoutInput in;
  in.tray_w = static_cast<double>(layout.tray_w);
  in.tray_h = static_cast<double>(layout.tray_h);
  in.units_per_mm = static_cast<double>(packing::kPerMm);
  for (std::size_t i = 0; i < layout.occupied.size(); ++i)
    in.items.push_back(item_input(layout.occupied[i], layout.params.margins, layout.tray_w, layout.tray_h, fmt::format("tray item {} (held before)", i)));
  int k = 0;
  for (std::size_t i = 0; i < layout.placements.size(); ++i) {
    const auto& p = layout.placements[i];
    if (!p) continue;
    in.items.push_back(item_input({p->item, p->jaw_axis}, layout.params.margins, layout.tray_w, layout.tray_h, fmt::format("item {} (stream item {})", k++, i)));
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
  for (const auto& row : layout.rows)
    in.items.push_back(item_input({row.placement.item, row.placement.jaw_axis}, layout.margins, layout.tray_w, layout.tray_h,
                                  fmt::format("item {} (stream item {})", row.seq, row.item)));
  in.check_free_regions = layout.has_regions;
  for (const Rect& r : layout.free_regions) in.free_regions.push_back(poly(r));
  return in;
}

}  // namespace graspack::validation
