// The only translation unit that includes CGAL (see validator.hpp).
#include "graspack/validation/validator.hpp"

#include <CGAL/Boolean_set_operations_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_set_2.h>
#include <CGAL/Polygon_with_holes_2.h>
#include <CGAL/version.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace graspack::validation {
namespace {

using K = CGAL::Exact_predicates_exact_constructions_kernel;
using FT = K::FT;
using P2 = K::Point_2;
using Poly = CGAL::Polygon_2<K>;
using PolyH = CGAL::Polygon_with_holes_2<K>;
using PSet = CGAL::Polygon_set_2<K>;

// Sums of many lazily exact numbers are kept as exact rationals: a lazy sum
// of n terms is an expression DAG of depth n whose evaluation recurses once
// per term, which overflowed the stack at about 50,000 placements.
class ExactSum {
 public:
  void add(const FT& x) { sum_ += CGAL::exact(x); }
  [[nodiscard]] FT value() const { return FT(sum_); }

 private:
  K::Exact_kernel::FT sum_ = 0;
};

/// A polygon prepared for the checks: its doubles, their bounding box (exact:
/// comparing input doubles involves no rounding) and, unless it is an
/// axis-aligned rectangle, its CGAL polygon (counter-clockwise).
struct Shape {
  Polygon pts;
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool rect = false;
  bool ok = false;
  std::string why;  ///< why it is not ok
  Poly poly;
  FT area;
};

Shape make_shape(const Polygon& in) {
  Shape s;
  s.pts = in;
  if (in.size() < 3) {
    s.why = fmt::format("has {} vertices", in.size());
    return s;
  }
  for (const Point& p : in)
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) {
      s.why = "has a coordinate that is not a finite number";
      return s;
    }
  s.x0 = s.x1 = in[0].x;
  s.y0 = s.y1 = in[0].y;
  for (const Point& p : in) {
    s.x0 = std::min(s.x0, p.x);
    s.x1 = std::max(s.x1, p.x);
    s.y0 = std::min(s.y0, p.y);
    s.y1 = std::max(s.y1, p.y);
  }
  if (in.size() == 4) {
    bool axis = true;
    for (std::size_t i = 0; i < 4; ++i) {
      const Point& a = in[i];
      const Point& b = in[(i + 1) % 4];
      axis = axis && ((a.x == b.x) != (a.y == b.y));
      axis = axis && (a.x == s.x0 || a.x == s.x1) && (a.y == s.y0 || a.y == s.y1);
    }
    s.rect = axis && s.x0 < s.x1 && s.y0 < s.y1;
  }
  if (s.rect) {
    s.area = (FT(s.x1) - FT(s.x0)) * (FT(s.y1) - FT(s.y0));
    s.ok = true;
    return s;
  }
  for (const Point& p : in) s.poly.push_back(P2(p.x, p.y));
  if (!s.poly.is_simple()) {
    s.why = "is not a simple polygon (edges cross or vertices repeat)";
    return s;
  }
  if (s.poly.orientation() == CGAL::CLOCKWISE) s.poly.reverse_orientation();
  s.area = s.poly.area();
  if (s.area <= 0) {
    s.why = "has zero area";
    return s;
  }
  s.ok = true;
  return s;
}

Poly as_poly(const Shape& s) {
  if (!s.rect) return s.poly;
  Poly p;
  p.push_back(P2(s.x0, s.y0));
  p.push_back(P2(s.x1, s.y0));
  p.push_back(P2(s.x1, s.y1));
  p.push_back(P2(s.x0, s.y1));
  return p;
}

FT area_of(const PolyH& h) {
  FT a = h.outer_boundary().area();
  for (auto it = h.holes_begin(); it != h.holes_end(); ++it) a -= CGAL::abs(it->area());
  return a;
}

FT area_of(const PSet& s) {
  std::vector<PolyH> parts;
  s.polygons_with_holes(std::back_inserter(parts));
  ExactSum a;
  for (const auto& h : parts) a.add(area_of(h));
  return a.value();
}

/// Area of the intersection of the interiors (0 when they only touch).
FT overlap(const Shape& a, const Shape& b) {
  if (a.x1 <= b.x0 || b.x1 <= a.x0 || a.y1 <= b.y0 || b.y1 <= a.y0) return 0;
  if (a.rect && b.rect) {
    const FT w = FT(std::min(a.x1, b.x1)) - FT(std::max(a.x0, b.x0));
    const FT h = FT(std::min(a.y1, b.y1)) - FT(std::max(a.y0, b.y0));
    return w * h;  // both positive here: the bounding boxes overlap strictly
  }
  std::vector<PolyH> parts;
  CGAL::intersection(as_poly(a), as_poly(b), std::back_inserter(parts));
  ExactSum sum;
  for (const auto& h : parts) sum.add(area_of(h));
  return sum.value();
}

struct Checker {
  const LayoutInput& in;
  Shape tray;
  Report report;

  double mm2(const FT& a) const { return CGAL::to_double(a) / (in.units_per_mm * in.units_per_mm); }

  void add(Check c, int a, int b, const FT& area, std::string msg) {
    report.violations.push_back(Violation{c, a, b, mm2(area), fmt::format("{}: {}", name(c), msg)});
  }
  static std::string area_text(double mm2) { return fmt::format("{:.6g} mm²", mm2); }

  bool same_group(std::size_t i, std::size_t j) const {
    return in.items[i].group >= 0 && in.items[i].group == in.items[j].group;
  }

  bool inside_tray(const Shape& s) const {
    return std::all_of(s.pts.begin(), s.pts.end(),
                       [&](const Point& p) { return p.x >= 0 && p.y >= 0 && p.x <= in.tray_w && p.y <= in.tray_h; });
  }
  FT outside_area(const Shape& s) const { return s.area - overlap(s, tray); }

  // The shapes of every item, prepared once; an item with a bad shape of any
  // kind is reported and left out of the other checks.
  std::vector<Shape> items, enlarged;
  std::vector<std::vector<Shape>> zones;
  std::vector<std::optional<Shape>> clear;
  std::vector<bool> usable;

  void run() {
    tray = make_shape(rectangle(0, 0, in.tray_w, in.tray_h));
    if (!tray.ok || !(in.tray_w > 0) || !(in.tray_h > 0)) {
      add(Check::bad_polygon, -1, -1, 0, "the tray must have positive, finite sides");
      report.density_exact = "0";
      return;
    }
    for (std::size_t i = 0; i < in.items.size(); ++i) prepare(in.items[i]);
    bool overlapping = false;
    for (std::size_t i = 0; i < items.size(); ++i) {
      if (!usable[i]) continue;
      overlapping |= check_item(i);
      if (clear[i]) check_safety_gap(i);
      for (std::size_t z = 0; z < zones[i].size(); ++z) check_jaw_zone(i, z);
    }
    if (in.check_free_regions) check_free_regions();
    density(overlapping);
  }

  /// A usable shape from `poly`, or one reported as `what` of the item.
  Shape prepared(const Polygon& poly, const std::string& what, bool& ok) {
    Shape s = make_shape(poly);
    if (!s.ok) {
      add(Check::bad_polygon, int(items.size()), -1, 0, fmt::format("{} {}", what, s.why));
      ok = false;
    }
    return s;
  }

  void prepare(const ItemInput& it) {
    bool ok = true;
    Shape item = prepared(it.footprint, it.name, ok);
    enlarged.push_back(it.enlarged ? prepared(*it.enlarged, "enlarged box of " + it.name, ok) : item);
    clear.push_back(it.keep_clear ? std::optional(prepared(*it.keep_clear, "safety gap of " + it.name, ok)) : std::nullopt);
    zones.emplace_back();
    for (const Polygon& z : it.jaw_zones) zones.back().push_back(prepared(z, "jaw zone of " + it.name, ok));
    items.push_back(std::move(item));
    usable.push_back(ok);
  }

  /// The item inside the tray and clear of the later items; whether it
  /// overlaps any (the density then needs the union).
  bool check_item(std::size_t i) {
    const std::string& ni = in.items[i].name;
    if (!inside_tray(items[i])) {
      const FT a = outside_area(items[i]);
      add(Check::item_outside_tray, int(i), -1, a, fmt::format("{} lies {} outside the tray", ni, area_text(mm2(a))));
    }
    bool overlapping = false;
    for (std::size_t j = i + 1; j < items.size(); ++j) {
      if (!usable[j]) continue;
      if (same_group(i, j)) {
        overlapping = true;
        continue;
      }
      const FT a = overlap(items[i], items[j]);
      if (a > 0) {
        overlapping = true;
        add(Check::items_overlap, int(i), int(j), a,
            fmt::format("{} and {} overlap by {}", ni, in.items[j].name, area_text(mm2(a))));
      }
    }
    return overlapping;
  }

  void check_safety_gap(std::size_t i) {
    const std::string& ni = in.items[i].name;
    if (!inside_tray(*clear[i])) {
      const FT a = outside_area(*clear[i]);
      add(Check::too_close, int(i), -1, a,
          fmt::format("the safety gap of {} reaches {} beyond the tray wall", ni, area_text(mm2(a))));
    }
    for (std::size_t j = 0; j < items.size(); ++j) {
      if (j == i || !usable[j] || same_group(i, j)) continue;
      const FT a = overlap(*clear[i], items[j]);
      if (a > 0)
        add(Check::too_close, int(i), int(j), a,
            fmt::format("{} reaches {} into the safety gap of {}", in.items[j].name, area_text(mm2(a)), ni));
    }
  }

  void check_jaw_zone(std::size_t i, std::size_t z) {
    const std::string& ni = in.items[i].name;
    const Shape& zone = zones[i][z];
    if (!inside_tray(zone)) {
      const FT a = outside_area(zone);
      add(Check::jaw_zone_outside_tray, int(i), -1, a,
          fmt::format("jaw zone {} of {} reaches {} beyond the tray wall", z + 1, ni, area_text(mm2(a))));
    }
    for (std::size_t j = 0; j < items.size(); ++j) {
      if (j == i || !usable[j] || same_group(i, j)) continue;
      const FT a = overlap(zone, items[j]);
      if (a > 0)
        add(Check::jaw_zone_blocked, int(i), int(j), a,
            fmt::format("jaw zone {} of {} is blocked by {} ({})", z + 1, ni, in.items[j].name, area_text(mm2(a))));
      else if (const FT g = clear[j] ? overlap(zone, *clear[j]) : FT(0); g > 0)
        add(Check::too_close, int(i), int(j), g,
            fmt::format("jaw zone {} of {} reaches {} into the safety gap of {}", z + 1, ni, area_text(mm2(g)),
                        in.items[j].name));
    }
  }

  void check_free_regions() {
    std::vector<Shape> regions;
    bool all_ok = true;
    for (std::size_t r = 0; r < in.free_regions.size(); ++r) {
      regions.push_back(make_shape(in.free_regions[r]));
      const Shape& s = regions.back();
      if (!s.ok) {
        add(Check::bad_polygon, int(r), -1, 0, fmt::format("free region {} {}", r, s.why));
        all_ok = false;
        continue;
      }
      if (!inside_tray(s)) {
        const FT a = outside_area(s);
        add(Check::free_region_outside_tray, int(r), -1, a,
            fmt::format("free region {} lies {} outside the tray", r, area_text(mm2(a))));
      }
      for (std::size_t i = 0; i < enlarged.size(); ++i) {
        if (!usable[i]) continue;
        const FT a = overlap(s, enlarged[i]);
        if (a > 0)
          add(Check::free_region_covers_item, int(r), int(i), a,
              fmt::format("free region {} covers {} of {} (with its margins)", r, area_text(mm2(a)),
                          in.items[i].name));
      }
    }
    if (!all_ok || std::find(usable.begin(), usable.end(), false) != usable.end()) return;
    const bool rectilinear = std::all_of(regions.begin(), regions.end(), [](const Shape& s) { return s.rect; }) &&
                             std::all_of(enlarged.begin(), enlarged.end(), [](const Shape& s) { return s.rect; });
    if (rectilinear)
      free_space_on_grid(regions, enlarged);
    else
      free_space_general(regions, enlarged);
  }

  /// Union of free regions vs tray minus enlarged items, for axis-aligned
  /// rectangles: on the grid of all their coordinates each cell is wholly in
  /// or out of every rectangle, so comparing cells is exact.
  void free_space_on_grid(const std::vector<Shape>& regions, const std::vector<Shape>& boxes) {
    std::vector<double> xs = {0, in.tray_w}, ys = {0, in.tray_h};
    for (const auto* v : {&regions, &boxes})
      for (const Shape& s : *v) {
        xs.insert(xs.end(), {s.x0, s.x1});
        ys.insert(ys.end(), {s.y0, s.y1});
      }
    for (auto* v : {&xs, &ys}) {
      std::sort(v->begin(), v->end());
      v->erase(std::unique(v->begin(), v->end()), v->end());
    }
    const std::size_t nx = xs.size() - 1, ny = ys.size() - 1;
    const auto ix = [&](double x) { return static_cast<std::size_t>(std::lower_bound(xs.begin(), xs.end(), x) - xs.begin()); };
    const auto iy = [&](double y) { return static_cast<std::size_t>(std::lower_bound(ys.begin(), ys.end(), y) - ys.begin()); };
    // 2D difference arrays: +1 at a rectangle's low corner, -1 past it, prefix sums give coverage.
    auto coverage = [&](const std::vector<Shape>& rs) {
      std::vector<int> d((nx + 1) * (ny + 1), 0);
      for (const Shape& s : rs) {
        const std::size_t a = ix(s.x0), b = ix(s.x1), c = iy(s.y0), e = iy(s.y1);
        d[c * (nx + 1) + a] += 1;
        d[c * (nx + 1) + b] -= 1;
        d[e * (nx + 1) + a] -= 1;
        d[e * (nx + 1) + b] += 1;
      }
      for (std::size_t y = 0; y <= ny; ++y)
        for (std::size_t x = 0; x <= nx; ++x) {
          int v = d[y * (nx + 1) + x];
          if (x) v += d[y * (nx + 1) + x - 1];
          if (y) v += d[(y - 1) * (nx + 1) + x];
          if (x && y) v -= d[(y - 1) * (nx + 1) + x - 1];
          d[y * (nx + 1) + x] = v;
        }
      return d;
    };
    const std::vector<int> free = coverage(regions), occupied = coverage(boxes);
    const std::size_t tx0 = ix(0), tx1 = ix(in.tray_w), ty0 = iy(0), ty1 = iy(in.tray_h);
    ExactSum lost, invented;
    std::string lost_at, invented_at;
    for (std::size_t y = 0; y < ny; ++y)
      for (std::size_t x = 0; x < nx; ++x) {
        const bool in_tray = x >= tx0 && x < tx1 && y >= ty0 && y < ty1;
        const bool should_be_free = in_tray && occupied[y * (nx + 1) + x] == 0;
        const bool is_free = free[y * (nx + 1) + x] > 0;
        if (should_be_free == is_free) continue;
        const FT a = (FT(xs[x + 1]) - FT(xs[x])) * (FT(ys[y + 1]) - FT(ys[y]));
        std::string& at = should_be_free ? lost_at : invented_at;
        if (at.empty())
          at = fmt::format("[{}, {}] x [{}, {}] mm", xs[x] / in.units_per_mm, xs[x + 1] / in.units_per_mm,
                           ys[y] / in.units_per_mm, ys[y + 1] / in.units_per_mm);
        (should_be_free ? lost : invented).add(a);
      }
    report_free_space(lost.value(), lost_at, invented.value(), invented_at);
  }

  void free_space_general(const std::vector<Shape>& regions, const std::vector<Shape>& boxes) {
    PSet free, expected(as_poly(tray));
    for (const Shape& s : regions) free.join(as_poly(s));
    for (const Shape& s : boxes) expected.difference(as_poly(s));
    PSet lost = expected, invented = free;
    lost.difference(free);
    invented.difference(expected);
    report_free_space(area_of(lost), "", area_of(invented), "");
  }

  void report_free_space(const FT& lost, const std::string& lost_at, const FT& invented, const std::string& invented_at) {
    if (lost > 0)
      add(Check::free_space_lost, -1, -1, lost,
          fmt::format("{} of free space lies in no free region{}", area_text(mm2(lost)),
                      lost_at.empty() ? "" : ", e.g. " + lost_at));
    if (invented > 0)
      add(Check::free_space_invented, -1, -1, invented,
          fmt::format("free regions cover {} that is not free{}", area_text(mm2(invented)),
                      invented_at.empty() ? "" : ", e.g. " + invented_at));
  }

  void density(bool overlapping) {
    FT covered = 0;
    if (!overlapping) {
      ExactSum sum;
      for (std::size_t i = 0; i < items.size(); ++i)
        if (usable[i]) sum.add(items[i].area);
      covered = sum.value();
    } else {
      PSet u;
      for (std::size_t i = 0; i < items.size(); ++i)
        if (usable[i]) u.join(as_poly(items[i]));
      covered = area_of(u);
    }
    const FT d = covered / tray.area;
    report.density = CGAL::to_double(d);
    using ET = decltype(CGAL::exact(d));
    typename CGAL::Fraction_traits<std::decay_t<ET>>::Numerator_type num;
    typename CGAL::Fraction_traits<std::decay_t<ET>>::Denominator_type den;
    typename CGAL::Fraction_traits<std::decay_t<ET>>::Decompose()(CGAL::exact(d), num, den);
    std::ostringstream s;
    s << num;
    if (!(den == 1)) s << "/" << den;
    report.density_exact = s.str();
  }
};

}  // namespace

Polygon rectangle(double x0, double y0, double x1, double y1) { return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}; }

std::string_view name(Check c) {
  switch (c) {
    case Check::bad_polygon: return "bad_polygon";
    case Check::item_outside_tray: return "item_outside_tray";
    case Check::items_overlap: return "items_overlap";
    case Check::jaw_zone_outside_tray: return "jaw_zone_outside_tray";
    case Check::jaw_zone_blocked: return "jaw_zone_blocked";
    case Check::too_close: return "too_close";
    case Check::free_region_outside_tray: return "free_region_outside_tray";
    case Check::free_region_covers_item: return "free_region_covers_item";
    case Check::free_space_lost: return "free_space_lost";
    case Check::free_space_invented: return "free_space_invented";
  }
  return "?";
}

std::string_view cgal_version() noexcept { return CGAL_VERSION_STR; }

Report validate(const LayoutInput& layout) {
  Checker c{layout, {}, {}, {}, {}, {}, {}, {}};
  c.run();
  return std::move(c.report);
}

}  // namespace graspack::validation
