#include "graspack/packing/maxrects.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>

#include "maximal_split.hpp"

namespace graspack::packing {

MaxRectsPacker::MaxRectsPacker(Length tray_w, Length tray_h, MaxRectsHeuristic heuristic, std::uint64_t tie_seed)
    : tray_w_(tray_w), tray_h_(tray_h), heuristic_(heuristic), tie_seed_(tie_seed) {
  check_tray(tray_w, tray_h);
  free_.reserve(64);
  pieces_.reserve(64);
  free_.push_back(Rect{0, 0, tray_w, tray_h});
}

Length MaxRectsPacker::contact_score(const Rect& r) const {
  const auto overlap = [](Length a0, Length a1, Length b0, Length b1) {
    return std::max<Length>(0, std::min(a1, b1) - std::max(a0, b0));
  };
  Length score = 0;
  if (r.x == 0 || r.x1() == tray_w_) score += r.h;
  if (r.y == 0 || r.y1() == tray_h_) score += r.w;
  for (const Rect& u : used_) {
    if (u.x == r.x1() || u.x1() == r.x) score += overlap(u.y, u.y1(), r.y, r.y1());
    if (u.y == r.y1() || u.y1() == r.y) score += overlap(u.x, u.x1(), r.x, r.x1());
  }
  return score;
}

std::optional<MaxRectsPacker::Candidate> MaxRectsPacker::find(Length w, Length h) const {
  if (w <= 0 || h <= 0) throw std::invalid_argument("box sides must be positive");
  constexpr Length kInf = std::numeric_limits<Length>::max();
  Length best1 = kInf, best2 = kInf;
  int best = -1;
  bool best_rot = false;
  std::uint64_t best_tie = 0;
  for (std::size_t i = 0; i < free_.size(); ++i) {
    const Rect& f = free_[i];
    for (int rot = 0; rot < 2; ++rot) {
      const Length bw = rot ? h : w, bh = rot ? w : h;
      if (bw > f.w || bh > f.h) continue;
      const Length lw = f.w - bw, lh = f.h - bh;
      Length s1 = 0, s2 = 0;
      switch (heuristic_) {
        case MaxRectsHeuristic::BSSF: s1 = std::min(lw, lh); s2 = std::max(lw, lh); break;
        case MaxRectsHeuristic::BLSF: s1 = std::max(lw, lh); s2 = std::min(lw, lh); break;
        case MaxRectsHeuristic::BAF: s1 = f.area() - bw * bh; s2 = std::min(lw, lh); break;
        case MaxRectsHeuristic::BL: s1 = f.y + bh; s2 = f.x; break;
        case MaxRectsHeuristic::CP: s1 = -contact_score(Rect{f.x, f.y, bw, bh}); s2 = 0; break;
      }
      const bool tie = s1 == best1 && s2 == best2;
      if (tie && tie_seed_ == 0) continue;
      const std::uint64_t t = tie_seed_ != 0 ? tie_rank(tie_seed_, f, static_cast<std::uint64_t>(rot)) : 0;
      if (s1 < best1 || (s1 == best1 && s2 < best2) || (tie && t < best_tie)) {
        best1 = s1;
        best2 = s2;
        best = static_cast<int>(i);
        best_rot = rot != 0;
        best_tie = t;
      }
    }
  }
  if (best < 0) return std::nullopt;
  return Candidate{best1, best2, best, best_rot};
}

Fit MaxRectsPacker::insert_at(const Candidate& c, Length w, Length h) {
  const Rect& f = free_[static_cast<std::size_t>(c.index)];
  const Rect box{f.x, f.y, c.rotated ? h : w, c.rotated ? w : h};
  place(box);
  return Fit{box, c.rotated, c.index};
}

std::optional<Fit> MaxRectsPacker::insert(Length w, Length h) {
  const std::optional<Candidate> c = find(w, h);
  if (!c) return std::nullopt;
  return insert_at(*c, w, h);
}

void MaxRectsPacker::place(const Rect& box) {
  pieces_.clear();
  std::size_t kept = 0;
  for (std::size_t i = 0; i < free_.size(); ++i) {
    if (free_[i].overlaps(box))
      detail::maximal_pieces(free_[i], box, pieces_);
    else
      free_[kept++] = free_[i];
  }
  free_.resize(kept);
  detail::prune_pieces(pieces_, free_, [](const Rect& r) -> const Rect& { return r; });
  free_.insert(free_.end(), pieces_.begin(), pieces_.end());
  if (heuristic_ == MaxRectsHeuristic::CP) used_.push_back(box);
}

}  // namespace graspack::packing
