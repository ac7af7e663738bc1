#include "graspack/packing/online_packer.hpp"

#include "engine.hpp"

#include <algorithm>
#include <chrono>
#include <numeric>
#include <stdexcept>

namespace graspack::packing {
Length margin_along(Axis along, Axis jaw_axis, const Margins& m) {
  return from_mm(m.safety_mm) + (along == jaw_axis ? from_mm(m.jaw_mm) + from_mm(m.clearance_mm) : 0);
}

Rect enlarge(const Rect& item, Axis jaw_axis, const Margins& m) {
  const Length mx = margin_along(Axis::x, jaw_axis, m), my = margin_along(Axis::y, jaw_axis, m);
  return Rect{item.x - mx, item.y - my, item.w + 2 * mx, item.h + 2 * my};
}

OnlinePacker::OnlinePacker(Length tray_w, Length tray_h, const PackParameters& params)
    : tray_w_(tray_w),
      tray_h_(tray_h),
      params_(params),
      engine_(detail::make_engine(params.algorithm, tray_w, tray_h, params.split)) {
  const Margins& m = params.margins;
  if (from_mm(m.jaw_mm) < 0 || from_mm(m.clearance_mm) < 0 || from_mm(m.safety_mm) < 0)
    throw std::invalid_argument("margins must not be negative");
}

OnlinePacker::OnlinePacker(const OnlinePacker& o)
    : tray_w_(o.tray_w_), tray_h_(o.tray_h_), params_(o.params_), engine_(o.engine_->clone()) {}
OnlinePacker& OnlinePacker::operator=(const OnlinePacker& o) {
  if (this != &o) *this = OnlinePacker(o);
  return *this;
}
OnlinePacker::OnlinePacker(OnlinePacker&&) noexcept = default;
OnlinePacker& OnlinePacker::operator=(OnlinePacker&&) noexcept = default;
OnlinePacker::~OnlinePacker() = default;

std::optional<Placement> OnlinePacker::place(Length length, Length width, std::optional<JawsAcross> jaws_across) {
  if (length <= 0 || width <= 0) throw std::invalid_argument("item sides must be positive");
  // Unrotated: the item's length runs along x. The jaws close across the
  // chosen side, so that side (x for length, y for width) gets the jaw margins.
  const JawsAcross jaws = jaws_across.value_or(width <= length ? JawsAcross::width : JawsAcross::length);
  const bool jaws_close_along_y = jaws == JawsAcross::width;  // width runs along y when unrotated
  const Rect unrotated = enlarge(Rect{0, 0, length, width}, jaws_close_along_y ? Axis::y : Axis::x, params_.margins);
  const Length ew = unrotated.w, eh = unrotated.h;
  const std::optional<Fit> fit = engine_->insert(ew, eh);
  if (!fit) return std::nullopt;
  Placement p;
  p.enlarged = fit->box;
  p.rotated = fit->rotated;
  p.region_index = fit->region_index;
  p.free_regions = static_cast<int>(free_region_count());
  // Rotation turns the jaw axis with the item.
  p.jaw_axis = (jaws_close_along_y != p.rotated) ? Axis::y : Axis::x;
  const Length iw = p.rotated ? width : length, ih = p.rotated ? length : width;
  p.item = Rect{p.enlarged.x + margin_along(Axis::x, p.jaw_axis, params_.margins),
                p.enlarged.y + margin_along(Axis::y, p.jaw_axis, params_.margins), iw, ih};
  return p;
}

bool OnlinePacker::has_free_regions() const noexcept { return params_.algorithm.info().keeps_free_regions; }

std::size_t OnlinePacker::free_region_count() const noexcept { return engine_->free_region_count(); }

std::vector<Rect> OnlinePacker::free_regions() const { return engine_->free_regions(); }

std::size_t Layout::placed() const {
  return static_cast<std::size_t>(std::count_if(placements.begin(), placements.end(), [](const auto& p) { return p.has_value(); }));
}

double Layout::density() const {
  Area a = 0;
  for (const auto& p : placements)
    if (p) a += p->item.area();
  return static_cast<double>(a) / (static_cast<double>(tray_w) * static_cast<double>(tray_h));
}

double Layout::enlarged_density() const {
  Area a = 0;
  for (const auto& p : placements)
    if (p) a += p->enlarged.area();
  return static_cast<double>(a) / (static_cast<double>(tray_w) * static_cast<double>(tray_h));
}

Layout pack_stream(Length tray_w, Length tray_h, const std::vector<ItemBox>& items, const PackParameters& params,
                   bool measure_time) {
  Layout out;
  out.tray_w = tray_w;
  out.tray_h = tray_h;
  out.params = params;
  OnlinePacker packer(tray_w, tray_h, params);
  out.placements.reserve(items.size());
  if (measure_time) out.plan_us.reserve(items.size());
  out.free_regions_max = packer.free_region_count();
  using Clock = std::chrono::steady_clock;
  for (const ItemBox& it : items) {
    const auto t0 = measure_time ? Clock::now() : Clock::time_point{};
    std::optional<Placement> p = packer.place(it.length, it.width);
    if (measure_time)
      out.plan_us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
    out.free_regions_max = std::max(out.free_regions_max, packer.free_region_count());
    const bool rejected = !p.has_value();
    out.placements.push_back(std::move(p));
    ++out.offered;
    if (rejected && params.stop_at_first_reject) break;
  }
  out.has_free_regions = packer.has_free_regions();
  out.free_regions = packer.free_regions();
  return out;
}

Layout pack_offline_reference(Length tray_w, Length tray_h, const std::vector<ItemBox>& items, const Margins& m) {
  std::vector<ItemBox> sorted = items;
  std::stable_sort(sorted.begin(), sorted.end(),
                   [](const ItemBox& a, const ItemBox& b) { return a.length * a.width > b.length * b.width; });
  Layout best;
  bool first = true;
  for (Algorithm a : all_algorithms()) {
    if (a.info().family != "maxrects") continue;
    PackParameters p;
    p.algorithm = a;
    p.margins = m;
    Layout l = pack_stream(tray_w, tray_h, sorted, p, false);
    if (first || l.density() > best.density()) best = std::move(l);
    first = false;
  }
  return best;
}

}  // namespace graspack::packing
