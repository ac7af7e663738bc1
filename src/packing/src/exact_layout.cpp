// The densest layout of a small stream by an exhaustive search over the
// sides rectangles lie on of each other (exact_layout.hpp).
#include "graspack/packing/exact_layout.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>

#include "zone_geometry.hpp"

namespace graspack::packing {

namespace {

/// Where a shape's zones sit under jaws_outer: anywhere (centred zones), or
/// at the start or the end of the long sides, which the item's centre
/// decides (ZoneGeometry::zone_start()).
enum class EndRule { any, start, end };

/// One way to place an item: its rectangles at offsets from its corner.
/// Under the paper's policy the solid and the core box are both the
/// enlarged box and there are no zones. Under the others the solid box is
/// the footprint grown by the safety margin (which other footprints and
/// zones keep out of), the core the footprint itself, and two jaw zones.
struct Shape {
  Length w = 0, h = 0;  ///< the footprint
  bool rotated = false;
  Axis jaw_axis = Axis::y;
  Rect solid, core;
  std::vector<Rect> zones;
  EndRule end = EndRule::any;
};

/// The shapes of item `it` under margins `m`: each rotation, each jaw axis
/// the gripper may take, and under jaws_outer each end its zones may take.
std::vector<Shape> shapes_of(const ItemBox& it, const Margins& m) {
  const detail::ZoneGeometry g(m);
  std::vector<Shape> out;
  for (const bool rotated : {false, true}) {
    const Length w = rotated ? it.width : it.length, h = rotated ? it.length : it.width;
    const auto turned = [](Axis a) { return a == Axis::y ? Axis::x : Axis::y; };
    const Axis unrotated = default_jaw_axis(it.length, it.width);
    const Axis by_default = rotated ? turned(unrotated) : unrotated;  // rotation turns the jaws with the item
    const Axis other = turned(by_default);
    std::vector<Axis> axes{by_default};
    const Length across = other == Axis::y ? h : w;  // the side the jaws would close across
    if (m.free_jaw_axis && across + 2 * from_mm(m.clearance_mm) <= from_mm(m.max_opening_mm)) axes.push_back(other);
    const Rect f{0, 0, w, h};
    for (const Axis a : axes) {
      const Rect solid = g.paper ? g.enlarge(f, a) : g.safety_zone(f);
      Shape s{w, h, rotated, a, solid, g.paper ? solid : f, {}, EndRule::any};
      const bool along_y = a == Axis::y;
      const Length side = along_y ? w : h;
      if (g.paper || g.depth <= 0) {
        out.push_back(s);
      } else if (!g.outer || side <= g.zone_len) {
        Rect z[2];
        g.zones_grown(f, a, g.centred_start(f, along_y), 0, z);
        s.zones = {z[0], z[1]};
        out.push_back(s);
      } else {
        for (const EndRule e : {EndRule::start, EndRule::end}) {
          Rect z[2];
          g.zones_grown(f, a, e == EndRule::start ? 0 : side - g.zone_len, 0, z);
          s.zones = {z[0], z[1]};
          s.end = e;
          out.push_back(s);
        }
      }
    }
  }
  // A square turned is itself, its jaws turned with it (kept: a fixed axis
  // may take the other one so), so only exact repeats go.
  std::vector<Shape> unique;
  for (const Shape& s : out)
    if (std::none_of(unique.begin(), unique.end(), [&](const Shape& u) {
          return u.w == s.w && u.h == s.h && u.jaw_axis == s.jaw_axis && u.end == s.end;
        }))
      unique.push_back(s);
  return unique;
}

/// One rectangle of a placed piece (an item in one shape): piece index and rectangle.
struct PieceRect {
  std::size_t piece;
  Rect r;
};

/// Two rectangles of different pieces that must lie apart.
struct Apart {
  PieceRect a, b;
};

/// x_to >= x_from + gap, along one axis.
struct Edge {
  std::size_t from, to;
  Length gap;
};

/// The corners' ranges, per axis: [lo, hi] for each piece.
struct Ranges {
  std::array<std::vector<Length>, 2> lo, hi;
};

class Search {
 public:
  /// `kind[i]`: the first item of item i's size (items of one size are interchangeable).
  Search(Length tray_w, Length tray_h, const std::vector<std::vector<Shape>>& shapes, std::vector<std::size_t> kind,
         const ExactLimits& limits)
      : tray_{tray_w, tray_h}, shapes_(shapes), kind_(std::move(kind)), node_limit_(limits.nodes),
        deadline_(std::chrono::steady_clock::now() + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                          std::chrono::duration<double>(limits.seconds))) {}

  /// Whether the items `chosen` all fit; then piece p is item(p) in shape(p) at corner(p, axis).
  bool fits(const std::vector<std::size_t>& chosen) {
    // The largest first: their pairs leave the fewest sides open.
    chosen_ = chosen;
    std::stable_sort(chosen_.begin(), chosen_.end(), [&](std::size_t a, std::size_t b) {
      return shapes_[a].front().solid.area() > shapes_[b].front().solid.area();
    });
    shape_.assign(chosen.size(), 0);
    ranges_ = Ranges{};
    edges_[0].clear();
    edges_[1].clear();
    apart_.clear();
    return shape_next(0);
  }
  [[nodiscard]] bool timed_out() const { return timed_out_; }
  [[nodiscard]] std::uint64_t nodes() const { return nodes_; }
  [[nodiscard]] std::size_t item(std::size_t piece) const { return chosen_[piece]; }
  [[nodiscard]] const Shape& shape(std::size_t piece) const { return shapes_[chosen_[piece]][shape_[piece]]; }
  [[nodiscard]] Length corner(std::size_t piece, int axis) const { return solution_.lo[axis][piece]; }

 private:
  /// Gives piece t a shape and resolves its pairs with the earlier pieces.
  bool shape_next(std::size_t t) {
    if (t == chosen_.size()) {
      solution_ = ranges_;
      return true;
    }
    if (!tick()) return false;
    const std::vector<Shape>& options = shapes_[chosen_[t]];
    for (std::size_t k = 0; k < options.size(); ++k) {
      const Ranges saved = ranges_;
      const std::size_t apart_before = apart_.size(), x_edges_before = edges_[0].size();
      shape_[t] = k;
      if (add_piece(t, options[k]) && resolve(apart_before, t)) return true;
      ranges_ = saved;
      apart_.resize(apart_before);
      edges_[0].resize(x_edges_before);
      if (timed_out_) return false;
    }
    return false;
  }

  /// The corner range that keeps every rectangle of `s` in the tray (and,
  /// under jaws_outer, its zones at the end its centre rules), and the
  /// rectangle pairs with the earlier pieces; false when no corner fits.
  bool add_piece(std::size_t t, const Shape& s) {
    std::vector<Rect> rects{s.solid};
    rects.insert(rects.end(), s.zones.begin(), s.zones.end());
    for (int axis = 0; axis < 2; ++axis) {
      Length lo = 0, hi = tray_[axis];
      for (const Rect& r : rects) {
        lo = std::max(lo, -(axis == 0 ? r.x : r.y));
        hi = std::min(hi, tray_[axis] - (axis == 0 ? r.x1() : r.y1()));
      }
      ranges_.lo[axis].resize(t + 1);
      ranges_.hi[axis].resize(t + 1);
      ranges_.lo[axis][t] = lo;
      ranges_.hi[axis][t] = hi;
    }
    if (s.end != EndRule::any) {
      // Zones at the start need 2c < tray (integers: 2 corner + side <= tray - 1), at the end 2c >= tray.
      const int axis = s.jaw_axis == Axis::y ? 0 : 1;
      const Length side = axis == 0 ? s.w : s.h;
      if (s.end == EndRule::start) ranges_.hi[axis][t] = std::min(ranges_.hi[axis][t], floor_half(tray_[axis] - 1 - side));
      else ranges_.lo[axis][t] = std::max(ranges_.lo[axis][t], -floor_half(side - tray_[axis]));
    }
    if (ranges_.lo[0][t] > ranges_.hi[0][t] || ranges_.lo[1][t] > ranges_.hi[1][t]) return false;
    for (std::size_t u = 0; u < t; ++u) add_pairs(u, t);
    // Of interchangeable items the earlier lies no further right: any layout
    // becomes one that does by swapping their labels.
    for (std::size_t u = t; u-- > 0;)
      if (kind_[chosen_[u]] == kind_[chosen_[t]]) {
        edges_[0].push_back({u, t, 0});
        return propagate(0);
      }
    return true;
  }

  /// Counts a node; false once the node limit is reached or the time
  /// limit has passed (looked at every 1024 nodes).
  bool tick() {
    if (++nodes_ >= node_limit_ || ((nodes_ & 1023) == 0 && std::chrono::steady_clock::now() >= deadline_)) timed_out_ = true;
    return !timed_out_;
  }

  static Length floor_half(Length a) { return a >= 0 ? a / 2 : -((1 - a) / 2); }

  /// Pieces u and t: one's solid box against the other's core, and each
  /// one's zones against the other's solid box.
  void add_pairs(std::size_t u, std::size_t t) {
    const Shape &su = shape(u), &st = shape(t);
    apart_.push_back({{u, su.solid}, {t, st.core}});
    for (const Rect& z : su.zones) apart_.push_back({{u, z}, {t, st.solid}});
    for (const Rect& z : st.zones) apart_.push_back({{t, z}, {u, su.solid}});
  }

  /// Puts every pair from index k on one side of each other, then shapes
  /// the next piece. A pair the ranges already keep apart needs no choice.
  bool resolve(std::size_t k, std::size_t t) {
    while (k < apart_.size() && kept_apart(apart_[k])) ++k;
    if (k == apart_.size()) return shape_next(t + 1);
    if (!tick()) return false;
    const Apart p = apart_[k];  // a copy: deeper levels append to apart_
    for (int side = 0; side < 4; ++side) {
      const int axis = side / 2;
      const PieceRect &first = side % 2 == 0 ? p.a : p.b, &second = side % 2 == 0 ? p.b : p.a;
      const Edge e{first.piece, second.piece, far(first.r, axis) - near(second.r, axis)};
      const Ranges saved = ranges_;
      const std::size_t edges_before = edges_[axis].size();
      edges_[axis].push_back(e);
      if (propagate(axis) && resolve(k + 1, t)) return true;
      ranges_ = saved;
      edges_[axis].resize(edges_before);
      if (timed_out_) return false;
    }
    return false;
  }

  static Length near(const Rect& r, int axis) { return axis == 0 ? r.x : r.y; }
  static Length far(const Rect& r, int axis) { return axis == 0 ? r.x1() : r.y1(); }

  /// Whether every corner in the ranges keeps the pair apart along some axis.
  [[nodiscard]] bool kept_apart(const Apart& p) const {
    for (int axis = 0; axis < 2; ++axis) {
      const auto& lo = ranges_.lo[axis];
      const auto& hi = ranges_.hi[axis];
      if (hi[p.a.piece] + far(p.a.r, axis) <= lo[p.b.piece] + near(p.b.r, axis)) return true;
      if (hi[p.b.piece] + far(p.b.r, axis) <= lo[p.a.piece] + near(p.a.r, axis)) return true;
    }
    return false;
  }

  /// Tightens the ranges along `axis` until every edge holds for its lows
  /// and highs; false when a range empties (a cycle of edges that cannot
  /// close, or no room). Lows rise and highs fall only, so it ends.
  bool propagate(int axis) {
    auto& lo = ranges_.lo[axis];
    auto& hi = ranges_.hi[axis];
    for (bool changed = true; changed;) {
      changed = false;
      for (const Edge& e : edges_[axis]) {
        if (lo[e.from] + e.gap > lo[e.to]) lo[e.to] = lo[e.from] + e.gap, changed = true;
        if (hi[e.to] - e.gap < hi[e.from]) hi[e.from] = hi[e.to] - e.gap, changed = true;
        if (lo[e.to] > hi[e.to] || lo[e.from] > hi[e.from]) return false;
      }
    }
    return true;
  }

  std::array<Length, 2> tray_;
  const std::vector<std::vector<Shape>>& shapes_;
  std::vector<std::size_t> kind_;
  std::uint64_t node_limit_;
  std::chrono::steady_clock::time_point deadline_;
  std::vector<std::size_t> chosen_, shape_;
  Ranges ranges_, solution_;
  std::array<std::vector<Edge>, 2> edges_;
  std::vector<Apart> apart_;
  std::uint64_t nodes_ = 0;
  bool timed_out_ = false;
};

/// The area a shape takes by the area argument of margin_lp_bound and
/// zone_lp_bound: its enlarged box (paper), or its footprint and a quarter
/// of its zones. A set of items whose smallest weights exceed the tray
/// cannot fit (docs/method.md), and is never searched.
double weight(const Shape& s) {
  double w = static_cast<double>(s.core.area());
  for (const Rect& z : s.zones) w += 0.25 * static_cast<double>(z.area());
  return w;
}

/// The item sets to try, densest first (ties: the earlier items first);
/// items with no shape that fits the empty tray are left out. Items of one
/// size are interchangeable, so of the sets holding the same sizes only the
/// first is tried (BR streams repeat a few box types: a six-item stream of
/// two types has 64 sets but 16 distinct ones); `kind` as Search takes it.
std::vector<std::vector<std::size_t>> sets_by_area(const std::vector<ItemBox>& items,
                                                   const std::vector<std::vector<Shape>>& shapes,
                                                   const std::vector<std::size_t>& kind, double tray) {
  std::vector<std::size_t> usable;
  for (std::size_t i = 0; i < items.size(); ++i)
    if (!shapes[i].empty()) usable.push_back(i);
  std::vector<std::pair<Area, std::vector<std::size_t>>> sets;
  std::set<std::vector<std::size_t>> seen;  // each set's kinds, sorted
  for (std::uint32_t mask = 0; mask < (1u << usable.size()); ++mask) {
    std::vector<std::size_t> set;
    std::vector<std::size_t> kinds;
    Area area = 0;
    double need = 0;
    for (std::size_t b = 0; b < usable.size(); ++b) {
      if (!(mask >> b & 1u)) continue;
      const std::size_t i = usable[b];
      set.push_back(i);
      kinds.push_back(kind[i]);
      area += items[i].length * items[i].width;
      double least = weight(shapes[i].front());
      for (const Shape& s : shapes[i]) least = std::min(least, weight(s));
      need += least;
    }
    std::sort(kinds.begin(), kinds.end());
    if (need <= tray && seen.insert(kinds).second) sets.emplace_back(area, std::move(set));
  }
  std::stable_sort(sets.begin(), sets.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  std::vector<std::vector<std::size_t>> out;
  for (auto& s : sets) out.push_back(std::move(s.second));
  return out;
}

/// Only the shapes whose rectangles fit the empty tray.
std::vector<Shape> fitting(std::vector<Shape> all, Length tray_w, Length tray_h) {
  std::erase_if(all, [&](const Shape& s) {
    Rect box = s.solid;
    for (const Rect& z : s.zones) box = detail::bounding_box(box, z);
    return box.w > tray_w || box.h > tray_h;
  });
  return all;
}

}  // namespace

ExactLayout solve_exact_layout(Length tray_w, Length tray_h, const std::vector<ItemBox>& items, const Margins& m,
                               const ExactLimits& limits) {
  if (items.size() > kExactMaxItems)
    throw std::invalid_argument("exact layout: at most " + std::to_string(kExactMaxItems) + " items");
  if (limits.nodes < 1 || !(limits.seconds > 0))
    throw std::invalid_argument("exact layout: the node and time limits must be positive");
  const double tray = static_cast<double>(tray_w) * static_cast<double>(tray_h);
  std::vector<std::vector<Shape>> shapes;
  for (const ItemBox& it : items) shapes.push_back(fitting(shapes_of(it, m), tray_w, tray_h));
  ExactLayout out;
  Layout& l = out.layout;
  l.tray_w = tray_w;
  l.tray_h = tray_h;
  l.params.margins = m;
  l.offered = items.size();
  l.placements.assign(items.size(), std::nullopt);
  std::vector<std::size_t> kind(items.size());
  for (std::size_t i = 0; i < items.size(); ++i) {
    const auto same = [&](const ItemBox& o) {
      return std::minmax(o.length, o.width) == std::minmax(items[i].length, items[i].width);
    };
    kind[i] = static_cast<std::size_t>(std::find_if(items.begin(), items.end(), same) - items.begin());
  }
  const std::vector<std::vector<std::size_t>> sets = sets_by_area(items, shapes, kind, tray);
  Search search(tray_w, tray_h, shapes, std::move(kind), limits);
  for (const std::vector<std::size_t>& set : sets) {
    Area area = 0;
    for (const std::size_t i : set) area += items[i].length * items[i].width;
    const bool fits = search.fits(set);
    out.nodes = search.nodes();
    if (!fits) {
      if (!search.timed_out()) continue;
      out.bound = static_cast<double>(area) / tray;  // every denser set was ruled out
      return out;
    }
    for (std::size_t p = 0; p < set.size(); ++p) {
      const Shape& s = search.shape(p);
      Placement pl;
      pl.item = Rect{search.corner(p, 0), search.corner(p, 1), s.w, s.h};
      pl.enlarged = enlarge(pl.item, s.jaw_axis, m);
      pl.rotated = s.rotated;
      pl.jaw_axis = s.jaw_axis;
      l.placements[search.item(p)] = pl;
    }
    out.optimal = true;
    out.bound = l.density();
    return out;
  }
  out.optimal = true;  // not even one item fits
  return out;
}

}  // namespace graspack::packing
