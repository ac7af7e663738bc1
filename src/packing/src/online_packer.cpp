#include "graspack/packing/online_packer.hpp"

#include "fractional_knapsack.hpp"

#include "graspack/packing/engine.hpp"
#include "graspack/packing/objective.hpp"
#include "zone_geometry.hpp"
#include "zone_packer.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <numeric>
#include <stdexcept>

namespace graspack::packing {
Length margin_along(Axis along, Axis jaw_axis, const Margins& m) {
  return detail::ZoneGeometry(m).margin_along(along, jaw_axis);
}

namespace {
constexpr MarginPolicy kPolicies[] = {MarginPolicy::paper, MarginPolicy::shared, MarginPolicy::jaws, MarginPolicy::jaws_outer};
// The specialised path of a built-in objective (the zone packer's scans);
// an objective of one's own is scored the generic way instead.
Objective builtin_of(Algorithm a) {
  if (a.name() == "firstfit") return Objective::firstfit;
  if (a.name() == "bestfitVol") return Objective::bestfitVol;
  return Objective::bestfitDist;
}
}  // namespace

std::string_view name(MarginPolicy p) {
  switch (p) {
    case MarginPolicy::paper: return "paper";
    case MarginPolicy::shared: return "shared";
    case MarginPolicy::jaws: return "jaws";
    case MarginPolicy::jaws_outer: return "jaws_outer";
  }
  return "paper";
}

std::optional<MarginPolicy> parse_policy(std::string_view s) {
  for (MarginPolicy p : kPolicies)
    if (name(p) == s) return p;
  return std::nullopt;
}

std::string policy_names(std::string_view separator) {
  std::string out;
  for (MarginPolicy p : kPolicies) (out += out.empty() ? "" : std::string(separator)) += name(p);
  return out;
}

Length Margins::zone_depth() const { return from_mm(jaw_mm) + from_mm(clearance_mm); }

bool Margins::empty() const { return zone_depth() == 0 && from_mm(safety_mm) == 0; }

Rect safety_zone(const Rect& item, const Margins& m) { return detail::ZoneGeometry(m).safety_zone(item); }

std::vector<Rect> jaw_zones(const Rect& item, Axis jaw_axis, const Margins& m, Length tray_w, Length tray_h) {
  Rect z[2];
  const int n = detail::ZoneGeometry(m, tray_w, tray_h).zones(item, jaw_axis, z);
  return {z, z + n};
}

Rect enlarge(const Rect& item, Axis jaw_axis, const Margins& m) { return detail::ZoneGeometry(m).enlarge(item, jaw_axis); }

OnlinePacker::OnlinePacker(Length tray_w, Length tray_h, const PackParameters& params)
    : tray_w_(tray_w),
      tray_h_(tray_h),
      params_(params),
      jaw_side_margin_(margin_along(Axis::x, Axis::x, params.margins)),
      other_side_margin_(margin_along(Axis::x, Axis::y, params.margins)),
      custom_objective_(params.objective || (is_paper_objective(params.algorithm) && !params.algorithm.info().builtin)) {
  const Margins& m = params.margins;
  if (params.objective && !params.algorithm.info().takes_policies)
    throw std::invalid_argument(fmt::format("an objective of one's own needs an algorithm of the paper's family (firstfit, "
                                            "bestfitVol, bestfitDist), not {}", params.algorithm.name()));
  const ObjectivePtr objective = params.objective ? params.objective : objective_of(params.algorithm);
  const std::string objective_name = params.objective ? params.objective_name : std::string(params.algorithm.name());
  if (from_mm(m.jaw_mm) < 0 || from_mm(m.clearance_mm) < 0 || from_mm(m.safety_mm) < 0)
    throw std::invalid_argument("margins must not be negative");
  if ((m.policy == MarginPolicy::jaws || m.policy == MarginPolicy::jaws_outer) && from_mm(m.jaw_length_mm) <= 0)
    throw std::invalid_argument(fmt::format("margin policy '{}' needs a positive jaw length", name(m.policy)));
  if (m.free_jaw_axis && from_mm(m.max_opening_mm) <= 0)
    throw std::invalid_argument("a free jaw axis needs the gripper's positive maximum opening");
  if (m.policy != MarginPolicy::paper || m.free_jaw_axis) {
    if (!params.algorithm.info().takes_policies || params.split != SplitRule::maximal)
      throw std::invalid_argument(fmt::format(
          "margin policy '{}'{} needs one of the paper's objectives with the maximal split rule (not {}, {})",
          name(m.policy), m.free_jaw_axis ? " with a free jaw axis" : "", params.algorithm.name(), name(params.split)));
    zones_ = std::make_unique<detail::ZonePacker>(tray_w, tray_h, builtin_of(params.algorithm), m, params.tie_seed);
    if (custom_objective_) zones_->set_objective(objective, objective_name);
  } else if (custom_objective_) {
    FreeRegionPacker planner(tray_w, tray_h, Objective::firstfit, params.split, params.tie_seed);
    planner.set_objective(objective, objective_name);
    engine_ = engine_of(std::move(planner));
  } else {
    // One or the other: an engine built beside the zone packer and never
    // used cost 17 allocations per tray (BR7: 3 % of the policies' time).
    engine_ = make_engine(params.algorithm, tray_w, tray_h, params.split, params.tie_seed);
  }
}

FreeRegionPacker* OnlinePacker::custom_planner() const noexcept {
  if (!custom_objective_ || !engine_) return nullptr;
  auto* e = dynamic_cast<EngineOf<FreeRegionPacker>*>(engine_.get());
  return e ? &e->packer() : nullptr;
}

TrayView OnlinePacker::tray_view() const { return TrayView{tray_w_, tray_h_, tray_, {}, &params_.margins}; }

OnlinePacker::OnlinePacker(const OnlinePacker& o)
    : tray_w_(o.tray_w_),
      tray_h_(o.tray_h_),
      params_(o.params_),
      jaw_side_margin_(o.jaw_side_margin_),
      other_side_margin_(o.other_side_margin_),
      tray_(o.tray_),
      engine_(o.engine_ ? o.engine_->clone() : nullptr),
      zones_(o.zones_ ? std::make_unique<detail::ZonePacker>(*o.zones_) : nullptr),
      custom_objective_(o.custom_objective_) {}
OnlinePacker& OnlinePacker::operator=(const OnlinePacker& o) {
  if (this == &o) return *this;
  // Member by member into the storage already held: a tray copied over a
  // spare one allocates nothing (lookahead's trial copies, lookahead.cpp).
  tray_w_ = o.tray_w_;
  tray_h_ = o.tray_h_;
  params_ = o.params_;
  jaw_side_margin_ = o.jaw_side_margin_;
  other_side_margin_ = o.other_side_margin_;
  tray_ = o.tray_;
  if (!(engine_ && o.engine_ && engine_->assign_from(*o.engine_))) engine_ = o.engine_ ? o.engine_->clone() : nullptr;
  if (zones_ && o.zones_) *zones_ = *o.zones_;
  else zones_ = o.zones_ ? std::make_unique<detail::ZonePacker>(*o.zones_) : nullptr;
  custom_objective_ = o.custom_objective_;
  return *this;
}
OnlinePacker::OnlinePacker(OnlinePacker&&) noexcept = default;
OnlinePacker& OnlinePacker::operator=(OnlinePacker&&) noexcept = default;
OnlinePacker::~OnlinePacker() = default;

std::optional<Placement> OnlinePacker::place(Length length, Length width, std::optional<JawsAcross> jaws_across) {
  if (length <= 0 || width <= 0) throw std::invalid_argument("item sides must be positive");
  // Each path a call of its own, made last, so that this function needs no
  // frame: the zone packer turns most items away by its side bounds, here,
  // and a frame built for the paths below had cost each of them a dozen
  // stack moves.
  if (!zones_) return place_by_engine(length, width, jaws_across);
  if (!zones_->may_fit(length, width)) return std::nullopt;
  return place_in_zones(length, width, jaws_across);
}

std::optional<Placement> OnlinePacker::place_in_zones(Length length, Length width, std::optional<JawsAcross> jaws_across) {
  if (custom_objective_) return place_in_zones_by_objective(length, width, jaws_across);
  // One object from the zone packer's return to the caller's (p is elided into the result, not copied).
  std::optional<Placement> p = zones_->place(length, width, jaws_across);
  if (p) tray_.push_back({p->item, p->jaw_axis});
  return p;
}

std::optional<Placement> OnlinePacker::place_in_zones_by_objective(Length length, Length width,
                                                                  std::optional<JawsAcross> jaws_across) {
  const TrayView view = tray_view();
  struct Set {
    detail::ZonePacker* zones;
    ~Set() { zones->set_view(nullptr); }  // also when the objective throws
  } set{zones_.get()};
  zones_->set_view(&view);
  std::optional<Placement> p = zones_->place(length, width, jaws_across);
  if (p) tray_.push_back({p->item, p->jaw_axis});
  return p;
}

std::optional<Placement> OnlinePacker::place_by_engine(Length length, Length width, std::optional<JawsAcross> jaws_across) {
  // Unrotated: the item's length runs along x. The jaws close across the
  // chosen side, so that side (x for length, y for width) gets the jaw margins.
  const JawsAcross jaws = jaws_across.value_or(width <= length ? JawsAcross::width : JawsAcross::length);
  const bool jaws_close_along_y = jaws == JawsAcross::width;  // width runs along y when unrotated
  // enlarge() of the unrotated item, from the margins converted once.
  const Length mx = jaws_close_along_y ? other_side_margin_ : jaw_side_margin_;
  const Length my = jaws_close_along_y ? jaw_side_margin_ : other_side_margin_;
  if (custom_objective_) return place_by_objective(length, width, mx, my, jaws_close_along_y);
  return finish_engine_placement(engine_->insert(length + 2 * mx, width + 2 * my), length, width, jaws_close_along_y);
}

std::optional<Placement> OnlinePacker::place_by_objective(Length length, Length width, Length mx, Length my,
                                                          bool jaws_close_along_y) {
  // The objective reads the tray as it is now and the item's own margins.
  const TrayView view = tray_view();
  const PlacementContext context{&view, mx, my, jaws_close_along_y ? Axis::y : Axis::x};
  struct Set {
    FreeRegionPacker* planner;
    ~Set() { planner->set_context(nullptr); }  // also when the objective throws
  } set{custom_planner()};
  set.planner->set_context(&context);
  return finish_engine_placement(engine_->insert(length + 2 * mx, width + 2 * my), length, width, jaws_close_along_y);
}

std::optional<Placement> OnlinePacker::finish_engine_placement(const std::optional<Fit>& fit, Length length, Length width,
                                                               bool jaws_close_along_y) {
  if (!fit) return std::nullopt;
  Placement p;
  p.enlarged = fit->box;
  p.rotated = fit->rotated;
  p.region_index = fit->region_index;
  p.free_regions = static_cast<int>(free_region_count());
  // Rotation turns the jaw axis with the item.
  p.jaw_axis = (jaws_close_along_y != p.rotated) ? Axis::y : Axis::x;
  const Length iw = p.rotated ? width : length, ih = p.rotated ? length : width;
  const bool jaws_along_x = p.jaw_axis == Axis::x;
  p.item = Rect{p.enlarged.x + (jaws_along_x ? jaw_side_margin_ : other_side_margin_),
                p.enlarged.y + (jaws_along_x ? other_side_margin_ : jaw_side_margin_), iw, ih};
  tray_.push_back({p.item, p.jaw_axis});
  return p;
}

namespace {
std::string describe(std::size_t index, const Rect& r) {
  return fmt::format("tray item {} ({} x {} mm at {}, {})", index, to_mm(r.w), to_mm(r.h), to_mm(r.x), to_mm(r.y));
}
}  // namespace

void OnlinePacker::check_free(const TrayItem& t, std::size_t ignore) const {
  const Rect& r = t.item;
  if (r.w <= 0 || r.h <= 0) throw std::invalid_argument("a tray item must have positive sides");
  if (r.x < 0 || r.y < 0 || r.x1() > tray_w_ || r.y1() > tray_h_)
    throw std::invalid_argument(fmt::format("{} leaves the {} x {} mm tray", describe(ignore, r), to_mm(tray_w_), to_mm(tray_h_)));
  for (std::size_t k = 0; k < tray_.size(); ++k)
    if (k != ignore && tray_[k].item.overlaps(r))
      throw std::invalid_argument(fmt::format("{} overlaps {}", describe(ignore, r), describe(k, tray_[k].item)));
}

void OnlinePacker::take(const TrayItem& t) {
  if (zones_) {
    zones_->occupy(t.item, t.jaw_axis);
  } else if (!engine_->occupy(enlarge(t.item, t.jaw_axis, params_.margins))) {
    throw std::invalid_argument(fmt::format("{} cannot start from a partly filled tray (it keeps no free rectangles "
                                            "to cut; the paper's objectives and MaxRects can)",
                                            params_.algorithm.name()));
  }
}

void OnlinePacker::occupy(const TrayItem& t) {
  check_free(t, tray_.size());
  take(t);
  tray_.push_back(t);
}

void OnlinePacker::move(std::size_t index, const TrayItem& real) {
  if (index >= tray_.size()) throw std::out_of_range("tray item index");
  check_free(real, index);
  std::vector<TrayItem> items = tray_;
  items[index] = real;
  OnlinePacker fresh(tray_w_, tray_h_, params_);
  for (const TrayItem& t : items) fresh.take(t);
  fresh.tray_ = std::move(items);
  *this = std::move(fresh);
}

void OnlinePacker::observe(const std::vector<TrayItem>& seen) {
  OnlinePacker fresh(tray_w_, tray_h_, params_);
  for (TrayItem t : seen) {
    const Length x0 = std::max<Length>(t.item.x, 0), y0 = std::max<Length>(t.item.y, 0);
    const Length x1 = std::min(t.item.x1(), tray_w_), y1 = std::min(t.item.y1(), tray_h_);
    if (x1 <= x0 || y1 <= y0) continue;
    t.item = Rect{x0, y0, x1 - x0, y1 - y0};
    fresh.take(t);
    fresh.tray_.push_back(t);
  }
  *this = std::move(fresh);
}

bool OnlinePacker::has_free_regions() const noexcept { return params_.algorithm.info().keeps_free_regions; }

std::size_t OnlinePacker::free_region_count() const noexcept {
  return zones_ ? zones_->region_count() : engine_->free_region_count();
}

std::vector<Rect> OnlinePacker::free_regions() const {
  if (!zones_) return engine_->free_regions();
  return zones_->regions();
}

std::size_t Layout::placed() const {
  return static_cast<std::size_t>(std::count_if(placements.begin(), placements.end(), [](const auto& p) { return p.has_value(); }));
}

double Layout::density() const {
  Area a = 0;
  for (const TrayItem& t : occupied) a += t.item.area();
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
                   bool measure_time, const std::vector<TrayItem>& tray_state) {
  Layout out;
  out.tray_w = tray_w;
  out.tray_h = tray_h;
  out.params = params;
  out.occupied = tray_state;
  OnlinePacker packer(tray_w, tray_h, params);
  for (const TrayItem& t : tray_state) packer.occupy(t);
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

double margin_lp_bound(Length tray_w, Length tray_h, const std::vector<ItemBox>& items, const Margins& m) {
  if (m.policy != MarginPolicy::paper || m.free_jaw_axis)
    throw std::invalid_argument("the margin LP bound holds for the paper's margin policy with a fixed jaw axis");
  std::vector<detail::KnapsackPiece> pieces;
  for (const ItemBox& it : items) {
    const Axis jaw_axis = default_jaw_axis(it.length, it.width);
    const Rect e = enlarge(Rect{0, 0, it.length, it.width}, jaw_axis, m);
    if (!((e.w <= tray_w && e.h <= tray_h) || (e.h <= tray_w && e.w <= tray_h))) continue;  // never placeable
    pieces.push_back({static_cast<double>(it.length) * static_cast<double>(it.width), static_cast<double>(e.area())});
  }
  return detail::fractional_knapsack_share(std::move(pieces), static_cast<double>(tray_w) * static_cast<double>(tray_h));
}

Layout pack_offline_reference(Length tray_w, Length tray_h, const std::vector<ItemBox>& items, const Margins& m) {
  std::vector<ItemBox> sorted = items;
  std::stable_sort(sorted.begin(), sorted.end(),
                   [](const ItemBox& a, const ItemBox& b) { return a.length * a.width > b.length * b.width; });
  Layout best;
  bool first = true;
  for (Algorithm a : builtin_algorithms()) {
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
