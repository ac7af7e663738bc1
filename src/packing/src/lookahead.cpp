// Delivery with lookahead (lookahead.hpp): each step places one of the next
// K arrivals, chosen by the planner's objective (greedy) or by a rollout.
#include "graspack/packing/lookahead.hpp"

#include <algorithm>
#include <chrono>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "graspack/packing/objective.hpp"

namespace graspack::packing {

std::string_view name(LookaheadRule r) { return r == LookaheadRule::greedy ? "greedy" : "rollout"; }

namespace {

/// The corner of `region` that `r` sits in (an edge it shares, left and
/// bottom first) and that corner's squared distance to the nearest tray
/// walls, as the planner's list measures it.
std::pair<Corner, Area> corner_in(const Rect& region, const Rect& r, Length tray_w, Length tray_h) {
  const bool right = r.x != region.x && r.x1() == region.x1();
  const bool top = r.y != region.y && r.y1() == region.y1();
  const Length cx = right ? region.x1() : region.x, cy = top ? region.y1() : region.y;
  const Length dx = std::min(cx, tray_w - cx), dy = std::min(cy, tray_h - cy);
  return {static_cast<Corner>(static_cast<int>(right) | (static_cast<int>(top) << 1)), dx * dx + dy * dy};
}

/// Spare trays for the trials. A tray assigned over a spare reuses its
/// storage where a fresh copy allocated its own: the copies had been most
/// of a window's time (K = 5, BR7: 1.19 -> 0.84 us per item without margins).
class TrayPool {
 public:
  std::unique_ptr<OnlinePacker> copy_of(const OnlinePacker& tray) {
    if (spare_.empty()) return std::make_unique<OnlinePacker>(tray);
    std::unique_ptr<OnlinePacker> p = std::move(spare_.back());
    spare_.pop_back();
    *p = tray;
    return p;
  }
  void give_back(std::unique_ptr<OnlinePacker> p) {
    if (p) spare_.push_back(std::move(p));
  }

 private:
  std::vector<std::unique_ptr<OnlinePacker>> spare_;
};

/// What one window item would do now: its place (none: it fits nowhere)
/// and the objective's score of that place, on a copy of the tray.
struct Trial {
  std::unique_ptr<OnlinePacker> after;  ///< the tray with the item placed
  std::optional<Placement> placement;
  Score score;
  Area area = 0;  ///< its footprint
};

class Stepper {
 public:
  Stepper(Length tray_w, Length tray_h, const PackParameters& params)
      : tray_w_(tray_w), tray_h_(tray_h), params_(params),
        objective_(params.objective ? params.objective : objective_of(params.algorithm)),
        objective_name_(params.objective ? params.objective_name : std::string(params.algorithm.name())) {
    if (!objective_)
      throw std::invalid_argument("lookahead: a window beyond 1 compares its items by the planner's objective, which '" +
                                  std::string(params.algorithm.name()) +
                                  "' has not; take the paper's objectives or registered ones");
  }

  /// Whether some free region can hold item `it` in either orientation:
  /// its enlarged box under the paper's rule with a fixed jaw axis, else
  /// (zones may share, the axis may turn) at least its footprint. An item
  /// no region holds fits nowhere, so it is rejected without a trial.
  bool may_fit(const std::vector<Rect>& regions, const ItemBox& it) const {
    const Margins& m = params_.margins;
    const bool paper = m.policy == MarginPolicy::paper && !m.free_jaw_axis;
    const Rect need = paper ? enlarge(Rect{0, 0, it.length, it.width}, default_jaw_axis(it.length, it.width), m)
                            : Rect{0, 0, it.length, it.width};
    return std::any_of(regions.begin(), regions.end(), [&](const Rect& r) {
      return (need.w <= r.w && need.h <= r.h) || (need.h <= r.w && need.w <= r.h);
    });
  }

  /// Item `it` placed on a copy of `tray` (not yet scored).
  Trial trial(const OnlinePacker& tray, const ItemBox& it) const {
    Trial t;
    t.after = pool_.copy_of(tray);
    t.placement = t.after->place(it.length, it.width);
    if (t.placement) t.area = t.placement->item.area();
    return t;
  }

  /// Returns the trials' trays to the pool.
  void recycle(std::vector<Trial>& trials) const {
    for (Trial& t : trials) pool_.give_back(std::move(t.after));
  }
  /// A copy of `tray` from the pool (give it back with recycle()).
  std::unique_ptr<OnlinePacker> copy_of(const OnlinePacker& tray) const { return pool_.copy_of(tray); }
  void give_back(std::unique_ptr<OnlinePacker> p) const { pool_.give_back(std::move(p)); }

  /// Scores the trials that placed, as the planner's candidates on `tray`
  /// (`regions` its free regions); with one or none there is nothing to
  /// compare, and nothing is scored.
  void score_all(const OnlinePacker& tray, const std::vector<Rect>& regions, std::vector<Trial>& trials) const {
    if (std::count_if(trials.begin(), trials.end(), [](const Trial& t) { return t.placement.has_value(); }) < 2) return;
    for (Trial& t : trials)
      if (t.placement) t.score = score(tray, regions, *t.placement);
  }

  /// Whether trial a beats trial b, both placed: the lower score, then the
  /// larger footprint; equal ones keep the earlier arrival (the caller's order).
  static bool better(const Trial& a, const Trial& b) {
    if (a.score < b.score) return true;
    if (b.score < a.score) return false;
    return a.area > b.area;
  }

 private:
  /// The candidate the planner took, rebuilt from the tray before it: the
  /// free region it went into (its list position, else the first that
  /// holds the box), the corner it sits in, its box and footprint.
  Score score(const OnlinePacker& before, const std::vector<Rect>& regions, const Placement& p) const {
    const TrayView view{tray_w_, tray_h_, before.tray_items(), regions, &params_.margins};
    const bool policies = params_.margins.policy != MarginPolicy::paper || params_.margins.free_jaw_axis;
    const Rect& measured = policies ? p.item : p.enlarged;  // what the built-in objectives measure
    const auto holds = [&](const Rect& r) { return r.contains(measured); };
    Rect region = measured;
    const auto idx = static_cast<std::size_t>(p.region_index);
    if (idx < regions.size() && holds(regions[idx])) region = regions[idx];
    else if (const auto r = std::find_if(regions.begin(), regions.end(), holds); r != regions.end()) region = *r;
    const auto [corner, d2] = corner_in(region, measured, tray_w_, tray_h_);
    PlacementCandidate c;
    c.region = region;
    c.box = p.enlarged;
    c.footprint = p.item;
    c.rotated = p.rotated;
    c.jaw_axis = p.jaw_axis;
    c.corner = corner;
    c.corner_dist2 = d2;
    c.tray = &view;
    return checked_score(*objective_, objective_name_, c);
  }

  Length tray_w_, tray_h_;
  const PackParameters& params_;
  ObjectivePtr objective_;
  std::string objective_name_;
  mutable TrayPool pool_;  // scratch: the steps' spare trays
};

/// The window's trials, one per distinct size (equal items place alike: the
/// earliest stands for them); `rep[j]` is the trial window item j shares.
struct WindowTrials {
  std::vector<Trial> trials;
  std::vector<std::size_t> rep;
};

WindowTrials try_window(const Stepper& s, const OnlinePacker& tray, const std::vector<ItemBox>& items,
                        const std::vector<std::size_t>& window) {
  WindowTrials w;
  const std::vector<Rect> regions = tray.free_regions();
  std::vector<std::size_t> first_of;  // window index standing for each trial
  for (std::size_t j = 0; j < window.size(); ++j) {
    const ItemBox& it = items[window[j]];
    std::size_t k = 0;
    while (k < first_of.size() &&
           !(items[window[first_of[k]]].length == it.length && items[window[first_of[k]]].width == it.width))
      ++k;
    if (k == first_of.size()) {
      first_of.push_back(j);
      w.trials.push_back(s.may_fit(regions, it) ? s.trial(tray, it) : Trial{});
    }
    w.rep.push_back(k);
  }
  s.score_all(tray, regions, w.trials);
  return w;
}

/// The window index greedy places (the best trial's earliest item), or none.
std::optional<std::size_t> greedy_pick(const WindowTrials& w) {
  std::optional<std::size_t> best;
  for (std::size_t j = 0; j < w.rep.size(); ++j) {
    const Trial& t = w.trials[w.rep[j]];
    if (!t.placement) continue;
    if (!best || Stepper::better(t, w.trials[w.rep[*best]])) best = j;
  }
  return best;
}

/// Footprint area a greedy rollout places from `start` with `window` and no further arrivals.
Area rollout_area(const Stepper& s, const OnlinePacker& start, const std::vector<ItemBox>& items,
                  std::vector<std::size_t> window) {
  Area placed = 0;
  std::unique_ptr<OnlinePacker> tray = s.copy_of(start);
  while (!window.empty()) {
    WindowTrials w = try_window(s, *tray, items, window);
    const auto pick = greedy_pick(w);
    if (pick) {
      Trial& t = w.trials[w.rep[*pick]];
      placed += t.area;
      std::swap(tray, t.after);
      std::vector<std::size_t> rest;
      for (std::size_t j = 0; j < window.size(); ++j)
        if (j != *pick && w.trials[w.rep[j]].placement) rest.push_back(window[j]);
      window = std::move(rest);
    }
    s.recycle(w.trials);
    if (!pick) break;
  }
  s.give_back(std::move(tray));
  return placed;
}

/// The window index rollout places: the first step of the rollout that
/// places the most area; ties go as greedy would rank the first steps.
/// Each rollout places the rest of the window and, standing for the
/// arrivals to come, the last Lookahead::kRolloutHistory arrivals seen
/// (`seen` of them so far) once more: without them every rollout places the
/// whole window while the tray has room, and they tie.
std::optional<std::size_t> rollout_pick(const Stepper& s, const WindowTrials& w, const std::vector<ItemBox>& items,
                                        const std::vector<std::size_t>& window, std::size_t seen) {
  const std::size_t history_from = seen - std::min(seen, Lookahead::kRolloutHistory);
  std::optional<std::size_t> best;
  Area best_area = 0;
  std::vector<bool> done(w.trials.size(), false);
  for (std::size_t j = 0; j < window.size(); ++j) {
    const std::size_t k = w.rep[j];
    const Trial& t = w.trials[k];
    if (!t.placement || done[k]) continue;
    done[k] = true;
    std::vector<std::size_t> rest;
    for (std::size_t i = 0; i < window.size(); ++i)
      if (i != j && w.trials[w.rep[i]].placement) rest.push_back(window[i]);
    for (std::size_t i = history_from; i < seen; ++i) rest.push_back(i);
    const Area a = t.area + rollout_area(s, *t.after, items, std::move(rest));
    if (!best || a > best_area || (a == best_area && Stepper::better(t, w.trials[w.rep[*best]]))) best = j, best_area = a;
  }
  return best;
}

/// pack_lookahead without the window's limit.
Layout pack_window(Length tray_w, Length tray_h, const std::vector<ItemBox>& items, const PackParameters& params,
                   const Lookahead& la, bool measure_time, const std::vector<TrayItem>& tray_state) {
  const Stepper stepper(tray_w, tray_h, params);
  Layout out;
  out.tray_w = tray_w;
  out.tray_h = tray_h;
  out.params = params;
  out.occupied = tray_state;
  OnlinePacker tray(tray_w, tray_h, params);
  for (const TrayItem& t : tray_state) tray.occupy(t);
  out.free_regions_max = tray.free_region_count();
  out.placements.assign(items.size(), std::nullopt);
  if (measure_time) out.plan_us.assign(items.size(), 0.0);
  std::vector<std::size_t> window;
  std::size_t next = 0, decided_until = 0;  // one past the last stream position decided
  bool stop = false;
  using Clock = std::chrono::steady_clock;
  while (!stop) {
    while (window.size() < la.window && next < items.size()) window.push_back(next++);
    if (window.empty()) break;
    const auto t0 = measure_time ? Clock::now() : Clock::time_point{};
    WindowTrials w = try_window(stepper, tray, items, window);
    const auto pick = la.rule == LookaheadRule::greedy ? greedy_pick(w) : rollout_pick(stepper, w, items, window, next);
    std::vector<std::size_t> decided, rest;
    for (std::size_t j = 0; j < window.size(); ++j) {
      const Trial& t = w.trials[w.rep[j]];
      if (pick && j == *pick) {
        std::swap(tray, *w.trials[w.rep[j]].after);
        out.placements[window[j]] = t.placement;
        out.order.push_back(window[j]);
        decided.push_back(window[j]);
      } else if (!t.placement) {
        decided.push_back(window[j]);  // fits nowhere now, so nowhere later: rejected
        stop = stop || params.stop_at_first_reject;
      } else {
        rest.push_back(window[j]);
      }
    }
    stepper.recycle(w.trials);
    window = std::move(rest);
    for (const std::size_t d : decided) decided_until = std::max(decided_until, d + 1);
    if (measure_time) {
      const double us = std::chrono::duration<double, std::micro>(Clock::now() - t0).count();
      for (const std::size_t d : decided) out.plan_us[d] = us / static_cast<double>(decided.size());
    }
    out.free_regions_max = std::max(out.free_regions_max, tray.free_region_count());
  }
  out.offered = stop ? decided_until : items.size();
  out.placements.resize(out.offered);
  if (measure_time) out.plan_us.resize(out.offered);
  // Placed in stream order, the layout says nothing more than its placements do.
  if (std::is_sorted(out.order.begin(), out.order.end())) out.order.clear();
  out.has_free_regions = tray.has_free_regions();
  out.free_regions = tray.free_regions();
  return out;
}

}  // namespace

Layout pack_lookahead(Length tray_w, Length tray_h, const std::vector<ItemBox>& items, const PackParameters& params,
                      const Lookahead& la, bool measure_time, const std::vector<TrayItem>& tray_state) {
  if (la.window < 1 || la.window > Lookahead::kMaxWindow)
    throw std::invalid_argument("lookahead: the window must hold 1.." + std::to_string(Lookahead::kMaxWindow) + " items");
  return pack_window(tray_w, tray_h, items, params, la, measure_time, tray_state);
}

std::optional<BestPlacement> place_best(const OnlinePacker& tray, Length tray_w, Length tray_h,
                                        const std::vector<ItemBox>& items) {
  const Stepper stepper(tray_w, tray_h, tray.params());
  std::vector<std::size_t> all(items.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
  const WindowTrials w = try_window(stepper, tray, items, all);
  const auto pick = greedy_pick(w);
  if (!pick) return std::nullopt;
  return BestPlacement{*pick, *w.trials[w.rep[*pick]].placement};
}

Layout pack_global_greedy(Length tray_w, Length tray_h, const std::vector<ItemBox>& items, const Margins& m) {
  Layout best;
  bool first = true;
  for (const char* objective : {"firstfit", "bestfitVol", "bestfitDist"}) {
    PackParameters p;
    p.algorithm = Algorithm::named(objective);
    p.margins = m;
    Layout l = pack_window(tray_w, tray_h, items, p, {std::max<std::size_t>(items.size(), 1), LookaheadRule::greedy}, false, {});
    if (first || l.density() > best.density()) best = std::move(l);
    first = false;
  }
  return best;
}

}  // namespace graspack::packing
