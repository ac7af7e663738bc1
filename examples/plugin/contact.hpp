#pragma once
// A delivery objective graspack does not have: contact perimeter. Put the
// box where its edges touch the most of the tray's walls and of the boxes
// already in the tray (the "touching perimeter" rule of Lodi, Martello and
// Vigo, 1999, for 2D bin packing), so items form compact blocks and leave
// few slivers. Ties follow the paper's list order (graspack does that).
#include <algorithm>

#include "graspack/packing/objective.hpp"

namespace contact {
using namespace graspack::packing;

// Length of the shared stretch of [a0, a1] and [b0, b1].
inline double overlap(Length a0, Length a1, Length b0, Length b1) {
  return static_cast<double>(std::max<Length>(0, std::min(a1, b1) - std::max(a0, b0)));
}

inline Score contact(const PlacementCandidate& c) {
  const Rect& b = c.box;  // with its margins: the margins are what touches
  double touching = 0;
  if (b.x == 0 || b.x1() == c.tray->width) touching += static_cast<double>(b.h);
  if (b.y == 0 || b.y1() == c.tray->height) touching += static_cast<double>(b.w);
  for (const TrayItem& t : c.tray->items) {
    const Rect r = enlarge(t.item, t.jaw_axis, *c.tray->margins);
    if (r.x1() == b.x || r.x == b.x1()) touching += overlap(r.y, r.y1(), b.y, b.y1());
    if (r.y1() == b.y || r.y == b.y1()) touching += overlap(r.x, r.x1(), b.x, b.x1());
  }
  return -touching / static_cast<double>(2 * (b.w + b.h));  // the share of its perimeter; more is better
}

inline const char* kSummary = "share of the box's perimeter touching walls and placed boxes";
}  // namespace contact
