#pragma once
// Shared by the free-region packer and MaxRects: the maximal rectangles of
// what remains of a free rectangle once a box is cut out of it.
#include <vector>

#include "graspack/packing/geometry.hpp"

namespace graspack::packing::detail {

/// Appends to `out` the up to four maximal rectangles of `free` minus `box`
/// (left, right, bottom, top), assuming their interiors overlap.
template <typename Out>
inline void maximal_pieces(const Rect& free, const Rect& box, Out& out) {
  if (box.x > free.x) out.push_back(Rect{free.x, free.y, box.x - free.x, free.h});
  if (box.x1() < free.x1()) out.push_back(Rect{box.x1(), free.y, free.x1() - box.x1(), free.h});
  if (box.y > free.y) out.push_back(Rect{free.x, free.y, free.w, box.y - free.y});
  if (box.y1() < free.y1()) out.push_back(Rect{free.x, box.y1(), free.w, free.y1() - box.y1()});
}

/// Removes from `pieces` every rectangle contained in another piece (of two
/// equal ones the earlier stays) or in one of `others`. Surviving old free
/// rectangles cannot lie inside a new piece (each piece lies inside an old
/// rectangle, and old ones were pruned), so only new pieces need checking.
template <typename Others, typename GetRect>
inline void prune_pieces(std::vector<Rect>& pieces, const Others& others, GetRect rect_of) {
  const auto inside_other = [&](const Rect& p) {
    for (const auto& o : others)
      if (rect_of(o).contains(p)) return true;
    return false;
  };
  // A dropped piece is zeroed in place (no allocation on the hot path); it
  // can no longer contain anything, which is fine: whatever it contained is
  // also inside its own container (containment is transitive).
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    const Rect p = pieces[i];
    bool dropped = false;
    for (std::size_t j = 0; j < pieces.size() && !dropped; ++j)
      dropped = j != i && !pieces[j].empty() && pieces[j].contains(p) && (pieces[j] != p || j < i);
    if (dropped || inside_other(p)) pieces[i].w = 0;
  }
  std::size_t kept = 0;
  for (std::size_t i = 0; i < pieces.size(); ++i)
    if (!pieces[i].empty()) pieces[kept++] = pieces[i];
  pieces.resize(kept);
}

}  // namespace graspack::packing::detail
