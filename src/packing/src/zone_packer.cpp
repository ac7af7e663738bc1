#include "zone_packer.hpp"

#include <algorithm>
#include <array>
#include <cstddef>
#include <limits>
#include <stdexcept>
#include <type_traits>
#include <utility>


namespace graspack::packing::detail {

ZonePacker::ZonePacker(Length tray_w, Length tray_h, Objective objective, const Margins& m, std::uint64_t tie_seed)
    : objective_(objective),
      free_jaw_axis_(m.free_jaw_axis),
      geometry_(m, tray_w, tray_h),
      shared_(m.policy != MarginPolicy::paper),
      items_(tray_w, tray_h, objective),
      clearance_(from_mm(m.clearance_mm)),
      max_opening_(from_mm(m.max_opening_mm)),
      tie_seed_(tie_seed) {
  // Sized for a full tray once, not grown in every stream.
  guards_.reserve(64);
  lay_out(64, 2 * (64 + 4));
  rejected_.reserve(32);
  candidates_.reserve(256);
  current_view_.width = tray_w, current_view_.height = tray_h;
}

void ZonePacker::set_objective(std::shared_ptr<const ObjectiveFunction> objective, std::string name) {
  custom_ = std::move(objective);
  custom_name_ = std::move(name);
}

PlacementCandidate ZonePacker::candidate(std::size_t i, const Rect& item, const Orientation& o) const {
  PlacementCandidate c;
  c.region = items_.free_rects()[i];
  c.box = geometry_.enlarge(item, o.jaw_axis);
  c.footprint = item;
  c.rotated = o.rotated;
  c.jaw_axis = o.jaw_axis;
  c.corner = items_.corner(i);
  c.corner_dist2 = items_.corner_dist2(i);
  c.tray = &current_view_;
  return c;
}

void ZonePacker::rank_by_objective(Candidate* cand, std::size_t n) {
  scored_.clear();
  for (std::size_t j = 0; j < n; ++j) {
    const Rect& r = items_.free_rects()[cand[j].region];
    const Orientation& o = orientations_.items[cand[j].orientation];
    const Rect e = box_at_corner(r, items_.corner(cand[j].region), o.enlarged.w, o.enlarged.h);
    const Rect item{e.x - o.enlarged.x, e.y - o.enlarged.y, o.w, o.h};
    scored_.emplace_back(checked_score(*custom_, custom_name_, candidate(cand[j].region, item, o)), static_cast<std::uint32_t>(j));
  }
  std::sort(scored_.begin(), scored_.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  Key rank = 0;
  for (std::size_t k = 0; k < scored_.size(); ++k) {
    if (k > 0 && !(scored_[k].first == scored_[k - 1].first)) ++rank;
    cand[scored_[k].second].key = rank;
  }
}

namespace {
// The guards' edges are kept in 32 bits: lengths are at most kMaxLength (1e9
// um), and a guard's edge beyond +-2e9 (a huge safety margin) says the same
// about overlapping an item in the tray as the clamped value does.
std::int32_t narrow(Length v) noexcept {
  return static_cast<std::int32_t>(std::clamp<Length>(v, -2'000'000'000, 2'000'000'000));
}


// A guard that overlaps nothing: its x0 and y0 beyond every edge, its x1 and
// y1 below every edge (narrow() keeps edges within +-2e9). It pads the
// guards' blocks to a multiple of four.
constexpr std::int32_t kNoGuardStart = std::numeric_limits<std::int32_t>::max();
constexpr std::int32_t kNoGuardEnd = std::numeric_limits<std::int32_t>::min();
}  // namespace

void ZonePacker::lay_out(std::size_t guard_capacity, std::size_t index_stride) {
  if (guard_capacity == guard_capacity_) {  // only the lists grow: the guards' blocks stay where they are
    words_.resize(kGuardBlocks * guard_capacity + (kScanList + 1) * index_stride);
    index_stride_ = index_stride;
    return;
  }
  decltype(words_) words(kGuardBlocks * guard_capacity + (kScanList + 1) * index_stride);
  const auto block = [&](std::size_t b) { return words.begin() + static_cast<std::ptrdiff_t>(b * guard_capacity); };
  std::fill(block(0), block(2), kNoGuardStart);
  std::fill(block(2), block(4), kNoGuardEnd);
  // The guards already written (occupy() grows the blocks for one it has just listed).
  const std::size_t kept = std::min(guards_.size(), guard_capacity_);
  for (std::size_t b = 0; b < 4; ++b)
    std::copy_n(words_.begin() + static_cast<std::ptrdiff_t>(b * guard_capacity_), kept, block(b));
  words_.swap(words);
  guard_capacity_ = guard_capacity, index_stride_ = index_stride;
}

bool ZonePacker::clear_of_guards(const Rect& item) const noexcept {
  // Branch-free over all guards, in four arrays of 32-bit edges: which guard
  // a candidate lies on is data the predictor cannot learn, and an early
  // exit mispredicted on most calls.
  const std::size_t n = guards_.size();
  const std::int32_t x0 = narrow(item.x), y0 = narrow(item.y), x1 = narrow(item.x1()), y1 = narrow(item.y1());
  const std::int32_t* gx0 = guard_edges();
  const std::int32_t* gy0 = gx0 + guard_capacity_;
  const std::int32_t* gx1 = gy0 + guard_capacity_;
  const std::int32_t* gy1 = gx1 + guard_capacity_;
  std::int32_t hit = 0;
  for (std::size_t j = 0; j < n; ++j)
    hit |= static_cast<std::int32_t>((gx0[j] < x1) & (x0 < gx1[j]) & (gy0[j] < y1) & (y0 < gy1[j]));
  return hit == 0;
}

std::size_t ZonePacker::first_guard_under(const Rect& p, std::size_t n_near) const noexcept {
  // Without an early exit (which guard p lies on is data the predictor
  // cannot learn): four near guards a step from the last group to the first,
  // the lowest index of each group that p lies on taken by a mask. The
  // padding past n_near overlaps nothing; p lies in a region, so its edges
  // are exact in 32 bits.
  std::size_t first = n_near;
  for (std::size_t j = n_near; j-- > 0;) {
    const std::size_t on = std::size_t{0} - static_cast<std::size_t>(overlaps_flat(guards_[near_index()[j]], p));
    first = (j & on) | (first & ~on);
  }
  return first;
}

std::optional<Rect> ZonePacker::off_the_guards(std::size_t i, const Orientation& o, std::size_t n_near) {
  const Rect& r = items_.free_rects()[i];
  const auto near = [&](std::size_t k) -> const Rect& { return guards_[near_index()[k]]; };
  std::array<Rect, 12> tried;  // 4 corners x 3 pushes
  std::size_t n_tried = 0;
  // Pushes often end where an earlier one did: each place is judged once.
  const auto judge = [&](const Rect& p) {
    bool seen = false;
    for (std::size_t t = 0; t < n_tried; ++t) seen |= equal_flat(tried[t], p);
    if (seen) return false;
    tried[n_tried++] = p;
    return column_held(r, p, o) && zones_free_of_items(p, o.jaw_axis);
  };
  for (int k = 0; k < 4; ++k) {
    const Corner c = static_cast<Corner>((static_cast<int>(items_.corner(i)) + k) % 4);
    const bool from_left = c == Corner::bottom_left || c == Corner::top_left;
    const bool from_below = c == Corner::bottom_left || c == Corner::bottom_right;
    // Each step moves the footprint just past the first guard it lies on,
    // away from the corner.
    const auto past_along_x = [&](Rect p, const Rect& g) { p.x = from_left ? g.x1() : g.x - p.w; return p; };
    const auto past_along_y = [&](Rect p, const Rect& g) { p.y = from_below ? g.y1() : g.y - p.h; return p; };
    const Rect start = box_at_corner(r, c, o.w, o.h);
    const std::size_t on_start = first_guard_under(start, n_near);
    // Off every guard at the corner: each push would end here at once.
    if (on_start == n_near) {
      if (judge(start)) return start;
      continue;
    }
    // Push along x, along y, or alternately, until the footprint clears the
    // guards or leaves the region (a region holds few guards; 16 steps are
    // more than any push needs). The alternate push's first step is the push
    // along x's, and so is what it finds there: worked out once.
    const Rect x1 = past_along_x(start, near(on_start));
    const bool x1_inside = contains_flat(r, x1);
    const std::size_t on_x1 = x1_inside ? first_guard_under(x1, n_near) : n_near;
    for (int push = 0; push < 3; ++push) {
      // After step 0 (1 for the alternate push, whose step 1 goes along y).
      Rect p;
      int step = 1;
      if (push == 0) {
        p = x1;
      } else if (push == 1) {
        p = past_along_y(start, near(on_start));
      } else {
        // Where the push along x cleared the guards at x1 it judged that
        // place already; outside the region both pushes end.
        if (!x1_inside || on_x1 == n_near) continue;
        p = past_along_y(x1, near(on_x1));
        step = 2;
      }
      for (; step < 16 && contains_flat(r, p); ++step) {
        const std::size_t first = (push == 0 && step == 1) ? on_x1 : first_guard_under(p, n_near);
        if (first == n_near) {
          if (judge(p)) return p;
          break;
        }
        const Rect& g = near(first);
        p = (push == 0 || (push == 2 && step % 2 == 0)) ? past_along_x(p, g) : past_along_y(p, g);
      }
    }
  }
  return std::nullopt;
}

bool ZonePacker::at_wall_on_jaw_side(const Rect& r, Corner c, Axis jaw_axis) const noexcept {
  if (jaw_axis == Axis::y) {
    const bool below = c == Corner::bottom_left || c == Corner::bottom_right;
    return below ? r.y == 0 : r.y1() == items_.tray_h();
  }
  const bool left = c == Corner::bottom_left || c == Corner::top_left;
  return left ? r.x == 0 : r.x1() == items_.tray_w();
}

std::size_t ZonePacker::orientation_index(const Orientation& o) const noexcept {
  return static_cast<std::size_t>(&o - orientations_.data());
}

bool ZonePacker::column_held(const Rect& r, const Rect& item, const Orientation& o) {
  // Under jaws_outer the zones' end depends on where the footprint is.
  const bool at_start = o.column_at_end == o.column || geometry_.zone_start(item, o.jaw_axis == Axis::y) == 0;
  const Rect& rel = at_start ? o.column : o.column_at_end;
  const Rect c{item.x + rel.x, item.y + rel.y, rel.w, rel.h};
  // The footprint's own region holds it most often; the holders are found only when it does not.
  if (contains_flat(r, c)) return true;
  const std::vector<Rect>& ri = items_.free_rects();
  bool held = false;
  for (const std::uint32_t j : holders(o)) held |= contains_flat(ri[j], c);
  return held;
}

std::span<const std::uint32_t> ZonePacker::holders(const Orientation& o) {
  const std::size_t k = orientation_index(o);
  if (!holders_known_[k]) {
    holder_count_[k] = regions_at_least(o.column.w, o.column.h, index_list(k)).size();
    holders_known_[k] = true;
  }
  return {index_list(k), holder_count_[k]};
}


std::span<const std::uint32_t> ZonePacker::regions_at_least(Length w, Length h, std::uint32_t* out) const {
  // Branch-free: which regions pass is data the predictor cannot learn, and
  // the policies' map holds many too narrow for any footprint (the strips
  // between items), so a compare-and-skip per region mispredicted often.
  // place() makes room in `out` for every region and a group's full store.
  const std::vector<Rect>& ri = items_.free_rects();
  const std::size_t n = ri.size();
  std::uint32_t* dst = out;
  std::size_t m = 0, i = 0;
  const Rect* r = ri.data();
  for (; i < n; ++i) {
    dst[m] = static_cast<std::uint32_t>(i);
    m += static_cast<std::size_t>((w <= r[i].w) & (h <= r[i].h));
  }
  return {dst, m};
}

std::size_t ZonePacker::guards_reaching_into(const Rect& r) {
  // The guards' 32-bit edges four at a time (the padding overlaps nothing),
  // the indices of those that overlap r packed to the front as in
  // regions_at_least(): which guards reach in is data. A region lies in the
  // tray, so its edges are exact in 32 bits; a clamped guard edge lies
  // beyond the tray either way.
  const std::size_t n = guards_.size();
  std::size_t m = 0;
  std::uint32_t* out = near_index();
  for (std::size_t j = 0; j < n; ++j) out[m] = static_cast<std::uint32_t>(j), m += static_cast<std::size_t>(overlaps_flat(guards_[j], r));
  // Their edges too, for first_guard_under(), padded to a group of four
  // as the guards' blocks are.
  const std::size_t cap = guard_capacity_;
  std::int32_t* ne = near_edges();
  const std::int32_t* ge = guard_edges();
  for (std::size_t k = 0; k < m; ++k) {
    const std::size_t j = out[k];
    for (std::size_t b = 0; b < 4; ++b) ne[b * cap + k] = ge[b * cap + j];
  }
  for (std::size_t k = m; k % 4 != 0; ++k) {
    ne[k] = ne[cap + k] = kNoGuardStart;
    ne[2 * cap + k] = ne[3 * cap + k] = kNoGuardEnd;
  }
  return m;
}

bool ZonePacker::column_may_cross(const Rect& r, const Orientation& o) {
  // Is there a footprint inside r whose column lies inside holder h? Per
  // axis, the footprint's start must lie in r's range and in the range that
  // keeps the column in h (which also says that h can hold the column). r
  // itself first: when it holds the column the holders need not be found.
  // Under jaws_outer either end of the side may hold the zones (which one
  // depends on the place); both are tried, so the answer stays a necessary
  // condition. Both columns have one size, so they share the holders.
  const auto crosses_with = [&](const Rect& h, const Rect& c) {
    const bool x_ok = std::max(r.x, h.x - c.x) <= std::min(r.x1() - o.w, h.x1() - c.x1());
    const bool y_ok = std::max(r.y, h.y - c.y) <= std::min(r.y1() - o.h, h.y1() - c.y1());
    return x_ok & y_ok;
  };
  const bool two_places = o.column_at_end != o.column;
  const auto crosses = [&](const Rect& h) {
    return crosses_with(h, o.column) || (two_places && crosses_with(h, o.column_at_end));
  };
  if (crosses(r)) return true;
  const std::vector<Rect>& ri = items_.free_rects();
  const std::span<const std::uint32_t> h = holders(o);
  return std::any_of(h.begin(), h.end(), [&](std::uint32_t j) { return crosses(ri[j]); });
}

bool ZonePacker::zones_free_of_items(const Rect& item, Axis jaw_axis, const Rect* known_free) const {
  // Inside the tray first: most candidates beside a wall fail here, without a scan.
  const Rect tray{0, 0, items_.tray_w(), items_.tray_h()};
  const Rect safe = geometry_.safety_zone(item);
  Rect z[2];
  const int n = geometry_.guarded_zones(item, jaw_axis, z);
  if (!contains_flat(tray, safe)) return false;
  for (int i = 0; i < n; ++i)
    if (!contains_flat(tray, z[i])) return false;
  // What lies in the region the caller knows is free needs no scan.
  bool found[3] = {false, n < 1, n < 2};
  if (known_free) {
    found[0] = contains_flat(*known_free, safe);
    for (int i = 0; i < n; ++i) found[1 + i] = contains_flat(*known_free, z[i]);
    if (found[0] && found[1] && found[2]) return true;
  }
  // One pass for all three (a rejected item asks this of every region it fits).
  const std::vector<Rect>& ri = items_.free_rects();
  const Rect* r = ri.data();
  const std::size_t count = ri.size();
  std::size_t i = 0;
  for (; i < count; ++i) {
    found[0] |= contains_flat(r[i], safe);
    found[1] |= n > 0 && contains_flat(r[i], z[0]);
    found[2] |= n > 1 && contains_flat(r[i], z[1]);
    if (found[0] & found[1] & found[2]) return true;
  }
  return false;
}

bool ZonePacker::admit(Length length, Length width, std::optional<JawsAcross> jaws, const Rejected& asked) {
  // Unrotated the item's length runs along x; jaws across the width close along y.
  const JawsAcross by_default = width <= length ? JawsAcross::width : JawsAcross::length;
  std::array<JawsAcross, 2> choices{jaws.value_or(by_default), by_default};
  int n_choices = 1;
  if (!jaws && free_jaw_axis_) {
    const JawsAcross other = by_default == JawsAcross::width ? JawsAcross::length : JawsAcross::width;
    const Length side = other == JawsAcross::width ? width : length;
    if (side + 2 * clearance_ <= max_opening_) choices[static_cast<std::size_t>(n_choices++)] = other;
  }
  // Most items late in a stream fit nowhere; the side bounds turn them away
  // before any orientation is built. Every placement needs the item's
  // footprint and its column each inside a region (the paper's rule
  // reserves the enlarged box around both; the fallback asks for them
  // apart), and neither size needs an orientation. The footprint's bound
  // (may_fit()) the caller usually asked already; asking again is cheap.
  if (!items_.may_fit(length, width)) return false;
  bool room = false;
  for (int c = 0; c < n_choices; ++c) {
    const auto [cw, ch] = geometry_.column_size(length, width, choices[static_cast<std::size_t>(c)] == JawsAcross::width ? Axis::y : Axis::x);
    room |= items_.may_fit(cw, ch);
  }
  if (!room) return false;
  // place() is a function of the tray and its arguments, and a rejection
  // changes neither: an item like one turned away since the last placement
  // is turned away again. Without an early exit: which entry matches, if
  // any, is data (std::find's unrolled search mispredicted on most calls).
  bool seen = false;
  for (const Rejected& r : rejected_) seen |= r == asked;
  if (seen) return false;
  build_orientations(length, width, choices, n_choices);
  return true;
}

void ZonePacker::build_orientations(Length length, Length width, const std::array<JawsAcross, 2>& choices, int n_choices) {
  orientations_.clear();
  holders_known_.fill(false);
  make_index_room(items_.free_region_count());
  // The zones are defined alike along both axes, so the turned footprint's
  // boxes are the unturned one's, transposed.
  const auto transposed = [](const Rect& r) { return Rect{r.y, r.x, r.h, r.w}; };
  for (int c = 0; c < n_choices; ++c)
    for (const bool rotated : {false, true}) {
      const JawsAcross choice = choices[static_cast<std::size_t>(c)];
      // Built in place: a copy of a half-written Orientation stalls on its
      // narrow stores (it cost a fifth of place()).
      Orientation& o = orientations_.emplace_back();
      o.rotated = rotated;
      o.w = rotated ? width : length;
      o.h = rotated ? length : width;
      o.jaw_axis = ((choice == JawsAcross::width) != rotated) ? Axis::y : Axis::x;
      if (rotated) {
        const Orientation& u = *(&o - 1);
        o.enlarged = transposed(u.enlarged);
        o.column = transposed(u.column);
        o.column_at_end = transposed(u.column_at_end);
      } else {
        geometry_.boxes(Rect{0, 0, o.w, o.h}, o.jaw_axis, o.enlarged, o.column, o.column_at_end);
      }
    }
}

std::uint64_t ZonePacker::rank(const Rect& item, const Orientation& o) const noexcept {
  return tie_seed_ != 0 ? tie_rank(tie_seed_, item, static_cast<std::uint64_t>(&o - orientations_.data())) : 0;
}

Rect ZonePacker::item_of(const Candidate& c) const noexcept {
  const Rect& r = items_.free_rects()[c.region];
  const Orientation& o = orientations_.items[c.orientation];
  const Rect e = box_at_corner(r, items_.corner(c.region), o.enlarged.w, o.enlarged.h);
  return Rect{e.x - o.enlarged.x, e.y - o.enlarged.y, o.w, o.h};
}

void ZonePacker::refresh_view() {
  current_view_ = view_ ? *view_ : TrayView{current_view_.width, current_view_.height, {}, {}, nullptr};
  current_view_.free_regions = items_.free_rects();
}

std::size_t ZonePacker::write_candidates(std::span<const std::uint32_t> primary, std::size_t& b) {
  // Every (region, orientation) whose enlarged box fits is a candidate,
  // written branch-free (which fit is data the predictor cannot learn). The
  // best is tracked while they are written (without a tie seed the order is
  // (score, corner distance, scan order), all known here): the first choice
  // needs no second pass. With the orientations' count (2 or 4) a constant
  // the inner loop unrolls: its exit, at a count known only at run time,
  // mispredicted.
  const std::size_t n_orient = orientations_.n;
  if (candidates_.size() < primary.size() * n_orient) candidates_.resize(primary.size() * n_orient);
  Candidate* cand = candidates_.data();
  const auto& ri = items_.free_rects();
  std::size_t m = 0;
  Key bk = kTaken;
  Area bd = 0;
  const auto write = [&]<std::size_t N>() {
    for (const std::uint32_t i : primary) {
      const Rect& r = ri[i];
      const Area d2 = items_.corner_dist2(i);
      for (std::size_t k = 0; k < N; ++k) {
        const Orientation& o = orientations_.items[k];
        // Under all but paper the zones are not the item's alone (they may
        // lie on neighbours' zones), so the fit that counts is the
        // footprint's: BR1-BR7, jaws + free jaw axis, bestfitDist 74.2 %
        // against 73.4 % scoring the enlarged box.
        const Key key = shared_ ? fit_score(objective_, r, o.w, o.h) : fit_score(objective_, r, o.enlarged.w, o.enlarged.h);
        const bool fits = (o.enlarged.w <= r.w) & (o.enlarged.h <= r.h);
        const bool better = fits & ((key < bk) | ((key == bk) & (d2 < bd)));
        // Taken by masks: GCC made a branch of the conditional moves, and
        // which candidate is better is data.
        const std::uint64_t take = std::uint64_t{0} - static_cast<std::uint64_t>(better);
        b = (m & take) | (b & ~take);
        bk = static_cast<Key>((static_cast<std::uint64_t>(key) & take) | (static_cast<std::uint64_t>(bk) & ~take));
        bd = static_cast<Area>((static_cast<std::uint64_t>(d2) & take) | (static_cast<std::uint64_t>(bd) & ~take));
        cand[m] = Candidate{key, d2, 0, i, static_cast<std::uint32_t>(k)};
        m += static_cast<std::size_t>(fits);
      }
    }
  };
  if (n_orient == 4) write.template operator()<4>();
  else write.template operator()<2>();  // one jaw axis: the item turned or not
  return m;
}

void ZonePacker::place_primary(std::span<const std::uint32_t> primary, Best& best) {
  // The paper's rule: the best candidate by (score, corner distance, tie
  // rank, scan order) that is valid wins, so the best is found first and
  // only it is checked, then the next if it is not valid: the choice of a
  // scan that kept the best valid candidate so far.
  std::size_t b = 0;
  const std::size_t m = write_candidates(primary, b);
  Candidate* cand = candidates_.data();
  const auto& ri = items_.free_rects();
  if (tie_seed_ != 0)
    for (std::size_t j = 0; j < m; ++j) cand[j].tie = rank(item_of(cand[j]), orientations_.items[cand[j].orientation]);
  if (custom_) {  // the objective of one's own ranks the candidates the scans scored
    refresh_view();
    rank_by_objective(cand, m);
  }
  Key bk = m > 0 ? cand[b].key : kTaken;
  for (bool chosen = tie_seed_ == 0 && !custom_;; chosen = false) {
    if (!chosen) {
      b = 0, bk = kTaken;
      Area bd = 0;
      std::uint64_t bt = 0;
      for (std::size_t j = 0; j < m; ++j) {
        const Candidate& c = cand[j];
        const bool better = (c.key < bk) | ((c.key == bk) & ((c.d2 < bd) | ((c.d2 == bd) & (c.tie < bt))));
        b = better ? j : b, bk = better ? c.key : bk, bd = better ? c.d2 : bd, bt = better ? c.tie : bt;
      }
    }
    if (bk == kTaken) return;
    const Candidate& c = cand[b];
    const Rect& r = ri[c.region];
    const Orientation& o = orientations_.items[c.orientation];
    const Rect item = item_of(c);
    if (geometry_.zone_len > 0 && !at_wall_on_jaw_side(r, items_.corner(c.region), o.jaw_axis)) {
      const Rect fc = box_at_corner(r, items_.corner(c.region), o.w, o.h);
      if (fc != item && clear_of_guards(fc) && zones_free_of_items(fc, o.jaw_axis, &r)) {
        best = Best{c.key, fc, &o, c.region, false, c.d2, c.tie};
        return;
      }
    }
    if (!shared_ || clear_of_guards(item)) {
      best = Best{c.key, item, &o, c.region, false, c.d2, c.tie};
      return;
    }
    cand[b].key = kTaken;  // on a neighbour's jaw zone
  }
}

void ZonePacker::place_fallback(Length fw, Length fh, Best& best) {
  // The regions are scanned in storage order (order of formation); the list
  // order decides among equal scores: the nearer corner, then the earlier
  // region. With a tie seed, equal scores at equal distances go by tie_rank.
  // `may_win` is the test before the candidate is built, `wins` after.
  const auto may_win = [&](Key key, Area dist2) {
    if (!best.o || key < best.key) return true;
    return key == best.key && (dist2 < best.dist2 || (tie_seed_ != 0 && dist2 == best.dist2));
  };
  const auto wins = [&](Key key, Area dist2, std::uint64_t tie) {
    return !best.o || key < best.key || dist2 < best.dist2 || tie < best.tie;  // after may_win
  };
  Score custom_best;
  if (custom_) refresh_view();
  const auto& ri = items_.free_rects();
  for (const std::uint32_t i : regions_at_least(fw, fh, index_list(kScanList))) {
    const Rect& r = ri[i];
    const Area d2 = items_.corner_dist2(i);
    bool near_known = false;
    std::size_t n_near = 0;
    for (const Orientation& o : orientations_) {
      if ((o.w > r.w) | (o.h > r.h)) continue;
      const Key key = custom_ ? 0 : fit_score(objective_, r, o.w, o.h);
      if ((!custom_ && !may_win(key, d2)) || !column_may_cross(r, o)) continue;
      if (!near_known) {  // the guards reaching into the region, once for its orientations
        n_near = guards_reaching_into(r);
        near_known = true;
      }
      const std::optional<Rect> item = off_the_guards(i, o, n_near);
      if (!item) continue;
      const std::uint64_t t = rank(*item, o);
      if (custom_) {  // scored where the push put it: the place the objective judges is the real one
        const Score s = checked_score(*custom_, custom_name_, candidate(i, *item, o));
        if (best.o && !(s < custom_best || (s == custom_best && (d2 < best.dist2 || (d2 == best.dist2 && t < best.tie))))) continue;
        custom_best = s;
        best = Best{0, *item, &o, i, true, d2, t};
      } else if (wins(key, d2, t)) {
        best = Best{key, *item, &o, i, true, d2, t};
      }
    }
  }
}

std::optional<Placement> ZonePacker::place(Length length, Length width, std::optional<JawsAcross> jaws) {
  const Rejected asked{length, width, jaws ? static_cast<int>(*jaws) : -1};
  if (!admit(length, width, jaws, asked)) return std::nullopt;
  // Not a std::optional: GCC zeroes its 88 bytes with `rep stos` on every
  // call, a startup cost that was 2 % of the policies' time. None yet: o null.
  Best best;
  best.o = nullptr, best.key = 0, best.dist2 = 0, best.tie = 0;
  // Quick rejects: no orientation's enlarged box (footprint) fits a region
  // narrower or lower than the smallest of them. What a placement needs
  // free of items, inside one region: the enlarged box (the paper's rule);
  // for the fallback its column.
  Length ew = kMaxLength, eh = kMaxLength, fw = kMaxLength, fh = kMaxLength;
  bool primary_possible = false, fallback_possible = false;
  for (const Orientation& o : orientations_) {
    ew = std::min(ew, o.enlarged.w), eh = std::min(eh, o.enlarged.h);
    fw = std::min(fw, o.w), fh = std::min(fh, o.h);
    primary_possible |= items_.may_fit(o.enlarged.w, o.enlarged.h);
    fallback_possible |= shared_ && items_.may_fit(o.column.w, o.column.h);
  }
  if (primary_possible) place_primary(regions_at_least(ew, eh, index_list(kScanList)), best);
  // Off a neighbour's zone only when the paper's rule finds no place: as
  // equal competitors such candidates win too often and leave slivers
  // (BR1-BR7, jaws + free jaw axis, bestfitDist: 69.7 % against 74.2 %).
  if (shared_ && !best.o && fallback_possible) place_fallback(fw, fh, best);
  if (!best.o) {
    rejected_.push_back(asked);
    return std::nullopt;
  }
  // Built at the return from values at hand: a Placement written field by
  // field and then read (by occupy(), by the copy out) stalled on store
  // forwarding (3 % of the policies' time).
  const Axis jaw_axis = best.o->jaw_axis;
  const int region_index = static_cast<int>(items_.list_position(best.region) + (best.fallback ? items_.free_region_count() : 0));
  occupy(best.item, jaw_axis);
  return Placement{.item = best.item,
                   .enlarged = geometry_.enlarge(best.item, jaw_axis),
                   .rotated = best.o->rotated,
                   .jaw_axis = jaw_axis,
                   .region_index = region_index,
                   .free_regions = static_cast<int>(items_.free_region_count())};
}

void ZonePacker::occupy(const Rect& item, Axis jaw_axis) {
  rejected_.clear();
  if (!shared_) {
    items_.occupy(geometry_.enlarge(item, jaw_axis));
    return;
  }
  items_.occupy(item);
  Rect z[2];
  for (int i = 0, n = geometry_.guarded_zones(item, jaw_axis, z); i < n; ++i) {
    guards_.push_back(z[i]);
    const std::size_t at = guards_.size() - 1;
    if (at == guard_capacity_) lay_out(2 * guard_capacity_, index_stride_);  // each block moves to twice the room
    std::int32_t* e = words_.data();
    e[at] = narrow(z[i].x), e[guard_capacity_ + at] = narrow(z[i].y);
    e[2 * guard_capacity_ + at] = narrow(z[i].x1()), e[3 * guard_capacity_ + at] = narrow(z[i].y1());
  }
}

}  // namespace graspack::packing::detail
