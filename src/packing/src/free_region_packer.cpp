#include "graspack/packing/free_region_packer.hpp"

#include "flat_tests.hpp"
#include "graspack/packing/objective.hpp"

#include <algorithm>
#include <array>
#include <limits>
#include <stdexcept>


namespace graspack::packing {

namespace {
using Key = std::pair<Area, Area>;  // a built-in objective's measure, lexicographic (fit_key)
}  // namespace

FreeRegionPacker::FreeRegionPacker(Length tray_w, Length tray_h, Objective objective, SplitRule split,
                                   std::uint64_t tie_seed)
    : tray_w_(tray_w), tray_h_(tray_h), objective_(objective), split_(split), tie_seed_(tie_seed) {
  check_tray(tray_w, tray_h);
  // Sized once for a full tray: grown in every stream, these vectors cost
  // a malloc per doubling (BR7 under jaws: 50 per stream).
  for (auto* v : {&rects_, &pieces_}) v->reserve(64);
  meta_.reserve(64);
  piece_dist2_.reserve(64);
  for (std::size_t side = 0; side < 4; ++side) {
    touching_[side].reserve(16);
    by_side_[side].reserve(16);
    side_edges_[side].reserve(16);
  }
  rects_.push_back(Rect{0, 0, tray_w, tray_h});
  meta_.push_back(make_meta(rects_.back()));
  update_side_bounds();
}

void FreeRegionPacker::update_side_bounds() {
  Length a = 0, b = 0;
  for (const Rect& r : rects_) {
    a = std::max(a, std::min(r.w, r.h));
    b = std::max(b, std::max(r.w, r.h));
  }
  max_short_ = a, max_long_ = b;
}

FreeRegionPacker::Meta FreeRegionPacker::make_meta(const Rect& r) {
  // The squared distance separates by axis, so the nearest corner pairs the
  // nearer vertical edge with the nearer horizontal one; on ties the bottom
  // and then the left edge, the first in Corner's order among the nearest.
  const Length dx0 = std::min(r.x, tray_w_ - r.x), dx1 = std::min(r.x1(), tray_w_ - r.x1());
  const Length dy0 = std::min(r.y, tray_h_ - r.y), dy1 = std::min(r.y1(), tray_h_ - r.y1());
  const bool left = dx0 <= dx1, bottom = dy0 <= dy1;
  const Length dx = left ? dx0 : dx1, dy = bottom ? dy0 : dy1;
  // Corner's order: bit 0 right, bit 1 top (arithmetic: which corner is data).
  const auto c = static_cast<Corner>(static_cast<int>(!left) | (static_cast<int>(!bottom) << 1));
  return Meta{next_id_++, dx * dx + dy * dy, c};
}

std::vector<std::size_t> FreeRegionPacker::list_order() const {
  std::vector<std::size_t> order(rects_.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  // Storage order is formation order, so a stable sort by distance is the list.
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return meta_[a].corner_dist2 < meta_[b].corner_dist2; });
  return order;
}

std::vector<FreeRegion> FreeRegionPacker::regions() const {
  std::vector<FreeRegion> out;
  out.reserve(rects_.size());
  for (const std::size_t i : list_order())
    out.push_back(FreeRegion{rects_[i], meta_[i].id, meta_[i].corner_dist2, meta_[i].corner});
  return out;
}

std::vector<Rect> FreeRegionPacker::list_rects() const {
  std::vector<Rect> out;
  out.reserve(rects_.size());
  for (const std::size_t i : list_order()) out.push_back(rects_[i]);
  return out;
}

std::size_t FreeRegionPacker::list_position(std::size_t i) const noexcept {
  // Before it: the regions formed earlier (stored before it) as near or
  // nearer, and those formed later that are nearer.
  const Area d = meta_[i].corner_dist2;
  std::size_t before = 0;
  for (std::size_t j = 0; j < i; ++j) before += static_cast<std::size_t>(meta_[j].corner_dist2 <= d);
  for (std::size_t j = i + 1; j < meta_.size(); ++j) before += static_cast<std::size_t>(meta_[j].corner_dist2 < d);
  return before;
}

void FreeRegionPacker::add_pieces() {
  for (const Rect& p : pieces_) {
    rects_.push_back(p);
    meta_.push_back(make_meta(p));
  }
}

std::optional<Fit> FreeRegionPacker::insert(Length w, Length h) {
  const std::optional<Candidate> c = find(w, h);
  if (!c) return std::nullopt;
  return insert_at(*c, w, h);
}

void FreeRegionPacker::set_objective(std::shared_ptr<const ObjectiveFunction> objective, std::string name) {
  custom_ = std::move(objective);
  custom_name_ = std::move(name);
}

std::optional<FreeRegionPacker::Candidate> FreeRegionPacker::find_by_objective(Length w, Length h) const {
  // Every fit, 0 degrees before 90, in storage order; the lowest score wins,
  // then the nearer corner, then (with a tie seed) the tie rank, then the
  // earlier region: the order the built-in objectives keep.
  TrayView view = context_ && context_->tray ? *context_->tray : TrayView{tray_w_, tray_h_, {}, {}, nullptr};
  view.free_regions = rects_;
  int best = -1;
  bool best_rot = false;
  Score best_score;
  Area best_d2 = 0;
  std::uint64_t best_tie = 0;
  for (std::size_t i = 0; i < rects_.size(); ++i)
    for (int rot = 0; rot < 2; ++rot) {
      const Length bw = rot ? h : w, bh = rot ? w : h;
      if (bw > rects_[i].w || bh > rects_[i].h) continue;
      const PlacementCandidate c = candidate_at(rects_[i], meta_[i].corner, meta_[i].corner_dist2, bw, bh, rot != 0, context_, view);
      const Score s = checked_score(*custom_, custom_name_, c);
      const Area d2 = meta_[i].corner_dist2;
      const std::uint64_t tie = tie_seed_ != 0 ? tie_rank(tie_seed_, rects_[i], static_cast<std::uint64_t>(rot)) : 0;
      if (best < 0 || s < best_score || (s == best_score && (d2 < best_d2 || (d2 == best_d2 && tie < best_tie)))) {
        best = static_cast<int>(i), best_rot = rot != 0, best_score = s, best_d2 = d2, best_tie = tie;
      }
    }
  if (best < 0) return std::nullopt;
  return Candidate{{0, 0}, best_d2, best, best_rot};
}

std::optional<FreeRegionPacker::Candidate> FreeRegionPacker::find(Length w, Length h) const {
  if (w <= 0 || h <= 0) throw std::invalid_argument("box sides must be positive");
  if (!may_fit(w, h)) return std::nullopt;
  if (custom_) return find_by_objective(w, h);
  if (tie_seed_ != 0) return find_with_ties(w, h);
  return objective_ == Objective::firstfit ? find_nearest_fit(w, h) : find_best_score(w, h);
}

std::optional<FreeRegionPacker::Candidate> FreeRegionPacker::find_nearest_fit(Length w, Length h) const {
  // firstfit: the fitting region nearest a tray corner, the earliest of equals.
  int best = -1;
  bool best_rot = false;
  Area nearest = std::numeric_limits<Area>::max();
  for (std::size_t i = 0; i < rects_.size(); ++i) {
    const Rect& f = rects_[i];
    const bool fits0 = (w <= f.w) & (h <= f.h), fits1 = (h <= f.w) & (w <= f.h);
    const Area d2 = meta_[i].corner_dist2;
    if ((fits0 | fits1) & (d2 < nearest)) best = static_cast<int>(i), best_rot = !fits0, nearest = d2;
  }
  if (best < 0) return std::nullopt;
  return Candidate{Key{0, 0}, nearest, best, best_rot};
}

std::optional<FreeRegionPacker::Candidate> FreeRegionPacker::find_best_score(Length w, Length h) const {
  // bestfitVol and bestfitDist: one integer per candidate (fit_score), one
  // compare; a box that does not fit scores the maximum.
  constexpr Area kNone = std::numeric_limits<Area>::max();
  Area best_score = kNone, best_d2 = 0;
  int best = -1;
  bool best_rot = false;
  const auto scan_scores = [&](auto score_of) {
    for (std::size_t i = 0; i < rects_.size(); ++i) {
      const Rect& f = rects_[i];
      for (int rot = 0; rot < 2; ++rot) {
        const Length bw = rot ? h : w, bh = rot ? w : h;
        const Area s = ((bw <= f.w) & (bh <= f.h)) ? score_of(f, bw, bh) : kNone;
        if (s < best_score || (s == best_score && s != kNone && meta_[i].corner_dist2 < best_d2))
          best_score = s, best = static_cast<int>(i), best_rot = rot != 0, best_d2 = meta_[i].corner_dist2;
      }
    }
  };
  // One lambda per objective, so each scan's score is inlined.
  if (objective_ == Objective::bestfitDist)
    scan_scores([](const Rect& f, Length bw, Length bh) { return fit_score(Objective::bestfitDist, f, bw, bh); });
  else
    scan_scores([](const Rect& f, Length bw, Length bh) { return fit_score(Objective::bestfitVol, f, bw, bh); });
  if (best < 0) return std::nullopt;
  const Key key = fit_key(objective_, rects_[static_cast<std::size_t>(best)], best_rot ? h : w, best_rot ? w : h);
  return Candidate{key, best_d2, best, best_rot};
}

std::optional<FreeRegionPacker::Candidate> FreeRegionPacker::find_with_ties(Length w, Length h) const {
  int best = -1;
  bool best_rot = false;
  Key best_key{std::numeric_limits<Area>::max(), std::numeric_limits<Area>::max()};
  Area best_d2 = 0;
  std::uint64_t best_tie = 0;
  const auto take = [&](std::size_t i, int rot, const Key& key) {
    best = static_cast<int>(i), best_rot = rot != 0, best_key = key, best_d2 = meta_[i].corner_dist2;
    best_tie = tie_rank(tie_seed_, rects_[i], static_cast<std::uint64_t>(rot));
  };
  // An equal key: the nearer corner decides, then among equal distances
  // the tie rank.
  const auto on_tie = [&](std::size_t i, int rot, const Key& key) {
    const Area d2 = meta_[i].corner_dist2;
    if (d2 < best_d2 || (d2 == best_d2 && tie_rank(tie_seed_, rects_[i], static_cast<std::uint64_t>(rot)) < best_tie))
      take(i, rot, key);
  };
  for (std::size_t i = 0; i < rects_.size(); ++i) {
    const Rect& f = rects_[i];
    for (int rot = 0; rot < 2; ++rot) {
      const Length bw = rot ? h : w, bh = rot ? w : h;
      if (bw > f.w || bh > f.h) continue;
      const Key key = objective_ == Objective::firstfit ? Key{0, 0} : fit_key(objective_, f, bw, bh);
      if (key < best_key) take(i, rot, key);
      else if (key == best_key) on_tie(i, rot, key);
    }
  }
  if (best < 0) return std::nullopt;
  return Candidate{best_key, best_d2, best, best_rot};
}

Fit FreeRegionPacker::insert_at(const Candidate& c, Length w, Length h) {
  const std::size_t chosen = static_cast<std::size_t>(c.index);
  const int position = static_cast<int>(list_position(chosen));
  const Rect box = box_at_corner(rects_[chosen], meta_[chosen].corner, c.rotated ? h : w, c.rotated ? w : h);
  if (split_ == SplitRule::maximal)
    split_maximal(box);
  else
    split_guillotine(c.index, box);
  return Fit{box, c.rotated, position};
}

void FreeRegionPacker::occupy(const Rect& r) {
  if (split_ != SplitRule::maximal)
    throw std::invalid_argument("taking an arbitrary rectangle needs the maximal split rule (guillotine regions cut only at a corner)");
  if (!r.empty()) split_maximal(r);
}

void FreeRegionPacker::split_maximal(const Rect& box) {
  // Pieces left, right, below and above the box from every region it
  // overlaps, as in MaxRects; then each piece contained in another is dropped.
  // The containment test is where the time goes (the corner rule cuts more
  // regions per box than MaxRects' bottom-left: 8.5 pieces per insert
  // against 5.8 on BR7), and two facts make it cheap without changing its
  // answer: a piece lies inside another piece only if both are on the same
  // side of the box (a left piece spans the box's rows and ends at its left
  // edge, which no right, lower or upper piece reaches), and inside a
  // surviving region only if that region ends exactly at the box's edge on
  // that side (it spans rows the box spans, so it cannot reach past the edge
  // without overlapping the box).
  cut_overlapping(box);
  drop_contained_pieces();
  keep_surviving_pieces();
  add_pieces();
}

void FreeRegionPacker::cut_overlapping(const Rect& box) {
  pieces_.clear();
  piece_dist2_.clear();
  for (auto& v : by_side_) v.clear();
  for (auto& v : side_edges_) v.clear();
  for (auto& v : touching_) v.clear();
  std::size_t kept = 0;
  Length short_side = 0, long_side = 0;  // over the survivors; the pieces follow in keep_surviving_pieces()
  const std::size_t n = rects_.size();
  const Length bx0 = box.x, by0 = box.y, bx1 = box.x1(), by1 = box.y1();
  for (std::size_t i = 0; i < n; ++i) {
    const Rect f = rects_[i];
    const Length fx1 = f.x1(), fy1 = f.y1();
    // One branch, not four: whether the box overlaps a region is mostly
    // no, but each of the four compares alone is data the predictor cannot learn.
    if ((f.x < bx1) & (bx0 < fx1) & (f.y < by1) & (by0 < fy1)) {
      const Area d2 = meta_[i].corner_dist2;
      const auto piece = [&](const Rect& r, std::size_t side, SideEdges e) __attribute__((always_inline)) {
        by_side_[side].push_back(static_cast<std::uint32_t>(pieces_.size()));
        side_edges_[side].push_back(e);
        pieces_.push_back(r);
        piece_dist2_.push_back(d2);
      };
      if (bx0 > f.x) piece(Rect{f.x, f.y, bx0 - f.x, f.h}, 0, {f.x, f.y, fy1, d2});
      if (bx1 < fx1) piece(Rect{bx1, f.y, fx1 - bx1, f.h}, 1, {-fx1, f.y, fy1, d2});
      if (by0 > f.y) piece(Rect{f.x, f.y, f.w, by0 - f.y}, 2, {f.y, f.x, fx1, d2});
      if (by1 < fy1) piece(Rect{f.x, by1, f.w, fy1 - by1}, 3, {-fy1, f.x, fx1, d2});
      continue;
    }
    if (fx1 == bx0) touching_[0].push_back(kept);
    if (f.x == bx1) touching_[1].push_back(kept);
    if (fy1 == by0) touching_[2].push_back(kept);
    if (f.y == by1) touching_[3].push_back(kept);
    short_side = std::max(short_side, std::min(f.w, f.h));
    long_side = std::max(long_side, std::max(f.w, f.h));
    rects_[kept] = f;
    meta_[kept++] = meta_[i];
  }
  rects_.resize(kept);
  meta_.resize(kept);
  max_short_ = short_side, max_long_ = long_side;
}

void FreeRegionPacker::drop_contained_pieces() {
  // A piece goes when another piece of its side contains it (of two equal
  // ones the later goes) or a survivor touching that side does. Pieces
  // dropped earlier still count as containers: whatever one contains, its
  // own container contains too, so the answer is the order-free one that
  // detail::prune_pieces gives, and each side's test is a branch-free scan
  // of three edges.
  for (std::size_t side = 0; side < 4; ++side) {
    const std::vector<std::uint32_t>& ids = by_side_[side];
    const SideEdges* e = side_edges_[side].data();
    const std::size_t m = ids.size();
    for (std::size_t i = 0; i < m; ++i) {
      const SideEdges p = e[i];
      bool dropped = false;
      for (std::size_t j = 0; j < m; ++j) {
        const bool contains = (e[j].reach <= p.reach) & (e[j].lo <= p.lo) & (e[j].hi >= p.hi);
        const bool equal = (e[j].reach == p.reach) & (e[j].lo == p.lo) & (e[j].hi == p.hi);
        const bool formed_earlier = (e[j].parent_dist2 < p.parent_dist2) | ((e[j].parent_dist2 == p.parent_dist2) & (j < i));
        dropped |= contains & (j != i) & (formed_earlier | !equal);
      }
      const Rect pr = pieces_[ids[i]];
      for (const std::size_t t : touching_[side]) dropped |= detail::contains_flat(rects_[t], pr);
      pieces_[ids[i]].w &= -static_cast<Length>(!dropped);  // zeroed without a branch: which pieces go is data
    }
  }
}

void FreeRegionPacker::keep_surviving_pieces() {
  // The survivors moved up without a branch (which pieces went is data),
  // then put into list order of the regions they were cut from (insertion:
  // a handful of pieces).
  Length short_side = max_short_, long_side = max_long_;
  std::size_t out = 0;
  for (std::size_t i = 0; i < pieces_.size(); ++i) {
    const Rect p = pieces_[i];
    const Length keep = -static_cast<Length>((p.w > 0) & (p.h > 0));  // all ones or zero: not empty()
    short_side = std::max(short_side, std::min(p.w, p.h) & keep);
    long_side = std::max(long_side, std::max(p.w, p.h) & keep);
    pieces_[out] = p;
    piece_dist2_[out] = piece_dist2_[i];
    out += static_cast<std::size_t>(keep & 1);
  }
  for (std::size_t i = 1; i < out; ++i) {
    const Rect p = pieces_[i];
    const Area d2 = piece_dist2_[i];
    std::size_t at = i;
    for (; at > 0 && piece_dist2_[at - 1] > d2; --at) {
      pieces_[at] = pieces_[at - 1];
      piece_dist2_[at] = piece_dist2_[at - 1];
    }
    pieces_[at] = p;
    piece_dist2_[at] = d2;
  }
  pieces_.resize(out);
  max_short_ = short_side, max_long_ = long_side;
}

void FreeRegionPacker::split_guillotine(int index, const Rect& box) {
  const Rect f = rects_[static_cast<std::size_t>(index)];
  rects_.erase(rects_.begin() + index);
  meta_.erase(meta_.begin() + index);
  const Length rest_w = f.w - box.w, rest_h = f.h - box.h;
  const Length side_x = box.x == f.x ? box.x1() : f.x;  // x of the strip beside the box
  const Length side_y = box.y == f.y ? box.y1() : f.y;  // y of the strip above/below it
  const Length box_x = box.x, box_y = box.y;
  // A: cut along the box's vertical side (full-height strip beside it).
  const Rect a1{side_x, f.y, rest_w, f.h}, a2{box_x, side_y, box.w, rest_h};
  // B: cut along its horizontal side (full-width strip above or below it).
  const Rect b1{f.x, side_y, f.w, rest_h}, b2{side_x, box_y, rest_w, box.h};
  const bool use_a = std::max(a1.area(), a2.area()) >= std::max(b1.area(), b2.area());
  pieces_.clear();
  for (const Rect& r : use_a ? std::array{a1, a2} : std::array{b1, b2})
    if (!r.empty()) pieces_.push_back(r);
  add_pieces();
  update_side_bounds();
}

}  // namespace graspack::packing
