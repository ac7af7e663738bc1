#include "graspack/executor/observe.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <tuple>

namespace graspack::executor {
namespace {

using Corners = std::array<Eigen::Vector2d, 4>;

Corners corners(const vision::Box& b) {
  const Eigen::Vector2d u(std::cos(b.angle) * b.w / 2, std::sin(b.angle) * b.w / 2);
  const Eigen::Vector2d v(-std::sin(b.angle) * b.h / 2, std::cos(b.angle) * b.h / 2);
  const Eigen::Vector2d c(b.cx, b.cy);
  return {c - u - v, c + u - v, c + u + v, c - u + v};
}

/// How far the box reaches past the walls (<= 0 inside).
double outside_by(const vision::Box& b, double w, double h) {
  double out = -1e18;
  for (const auto& p : corners(b)) out = std::max({out, -p.x(), p.x() - w, -p.y(), p.y() - h});
  return out;
}

packing::TrayItem tray_item(const vision::Box& b) {
  const double c = std::abs(std::cos(b.angle)), s = std::abs(std::sin(b.angle));
  const double ex = c * b.w / 2 + s * b.h / 2, ey = s * b.w / 2 + c * b.h / 2;
  // Outward to whole micrometres: the planner must keep clear of all of it.
  const packing::Length x0 = packing::from_mm(b.cx - ex), y0 = packing::from_mm(b.cy - ey);
  const packing::Length x1 = packing::from_mm(b.cx + ex) + 1, y1 = packing::from_mm(b.cy + ey) + 1;
  // Long side along x: the jaws close across y.
  return {packing::Rect{x0, y0, x1 - x0, y1 - y0}, c >= s ? packing::Axis::y : packing::Axis::x};
}

}  // namespace

vision::Box square_to(vision::Box b, double angle, double square_ratio) {
  // A nearly square box (a shaker) has no telling long side: its angle is
  // the modeller's whim.
  const auto turn = [](double a, double b2) { return std::abs(std::remainder(a - b2, M_PI)); };
  if (b.h > square_ratio * b.w && turn(b.angle + M_PI / 2, angle) < turn(b.angle, angle)) {
    std::swap(b.w, b.h);
    b.angle = std::fmod(b.angle + M_PI / 2, M_PI);
  }
  return b;
}

double zone_offset(const vision::Box& b, const ZonePlace& place) {
  return std::cos(b.angle - place.angle) >= 0 ? place.u_mm : -place.u_mm;
}

std::array<vision::Box, 2> jaw_zone_boxes(const vision::Box& b, double depth, const ZonePlace& place) {
  const double off = b.h / 2 + depth / 2;
  const double ux = std::cos(b.angle), uy = std::sin(b.angle);
  const double len = place.length_mm > 0 ? place.length_mm : b.w;
  const double u = place.length_mm > 0 ? zone_offset(b, place) : 0;
  const double cx = b.cx + u * ux, cy = b.cy + u * uy;
  return {vision::Box{cx - off * uy, cy + off * ux, len, depth, b.angle},
          vision::Box{cx + off * uy, cy - off * ux, len, depth, b.angle}};
}

double box_penetration(const vision::Box& a, const vision::Box& b) {
  const Corners ca = corners(a), cb = corners(b);
  double least = 1e18;
  for (const double angle : {a.angle, a.angle + M_PI / 2, b.angle, b.angle + M_PI / 2}) {
    const Eigen::Vector2d axis(std::cos(angle), std::sin(angle));
    double lo_a = 1e18, hi_a = -1e18, lo_b = 1e18, hi_b = -1e18;
    for (const auto& p : ca) {
      lo_a = std::min(lo_a, p.dot(axis));
      hi_a = std::max(hi_a, p.dot(axis));
    }
    for (const auto& p : cb) {
      lo_b = std::min(lo_b, p.dot(axis));
      hi_b = std::max(hi_b, p.dot(axis));
    }
    least = std::min(least, std::min(hi_a, hi_b) - std::max(lo_a, lo_b));
  }
  return least;
}

std::string describe(const TrayIssue& i, const std::vector<std::string>& names) {
  const auto who = [&](int slot) {
    return slot >= 0 && static_cast<std::size_t>(slot) < names.size() ? names[static_cast<std::size_t>(slot)] : fmt::format("slot {}", slot);
  };
  using K = TrayIssue::Kind;
  switch (i.kind) {
    // A negative depth: closer than the clearance, not yet touching.
    case K::outside:
      return i.mm >= 0 ? fmt::format("{} reaches {:.1f} mm past the wall", who(i.slot), i.mm)
                       : fmt::format("{} is {:.1f} mm from the wall", who(i.slot), -i.mm);
    case K::overlap:
      return i.mm >= 0 ? fmt::format("{} overlaps {} by {:.1f} mm", who(i.slot), who(i.other), i.mm)
                       : fmt::format("{} is {:.1f} mm from {}", who(i.slot), -i.mm, who(i.other));
    case K::zone_blocked:
      return i.mm >= 0 ? fmt::format("{} lies {:.1f} mm in a jaw zone of {}", who(i.slot), i.mm, who(i.other))
                       : fmt::format("{} is {:.1f} mm from a jaw zone of {}", who(i.slot), -i.mm, who(i.other));
    case K::zone_outside:
      return i.mm >= 0 ? fmt::format("a jaw zone of {} reaches {:.1f} mm past the wall", who(i.slot), i.mm)
                       : fmt::format("a jaw zone of {} is {:.1f} mm from the wall", who(i.slot), -i.mm);
    case K::unseen:
      return i.other >= 0 ? fmt::format("{} not seen (under {})", who(i.slot), who(i.other)) : fmt::format("{} not seen", who(i.slot));
    case K::unexplained: return fmt::format("an unexplained blob lies over {}", who(i.slot));
    case K::no_regrasp: return fmt::format("no regrasp planned for {}", who(i.slot));
    case K::off_target: return fmt::format("{} lies {:.1f} mm off its place", who(i.slot), i.mm);
  }
  return "?";
}

TrayObservation observe_tray(const std::vector<vision::ObjectModel>& models, const std::vector<vision::Box>& expected,
                             const ObserveParams& p, const std::vector<ZonePlace>& zone_places) {
  const std::size_t n = expected.size(), m = models.size();
  TrayObservation o;
  o.model_of.assign(n, -1);
  std::vector<int> object_of(m, -1);
  std::vector<std::tuple<double, std::size_t, std::size_t>> pairs;  // distance, object, model
  pairs.reserve(n * m);
  for (std::size_t j = 0; j < n; ++j)
    for (std::size_t k = 0; k < m; ++k)
      pairs.emplace_back(std::hypot(expected[j].cx - models[k].box_mm.cx, expected[j].cy - models[k].box_mm.cy), j, k);
  std::sort(pairs.begin(), pairs.end());
  for (const bool gated : {true, false})
    for (const auto& [d, j, k] : pairs) {
      if (o.model_of[j] >= 0 || object_of[k] >= 0) continue;
      if (gated && d > std::max(expected[j].w, models[k].box_mm.w) / 2 + 15) continue;
      o.model_of[j] = static_cast<int>(k);
      object_of[k] = static_cast<int>(j);
    }
  o.boxes.resize(n);
  for (std::size_t j = 0; j < n; ++j) {
    if (o.model_of[j] < 0) {
      o.boxes[j] = expected[j];
      continue;
    }
    o.boxes[j] = square_to(models[static_cast<std::size_t>(o.model_of[j])].box_mm, expected[j].angle, p.square_ratio);
  }
  const auto place_of = [&](std::size_t j) { return j < zone_places.size() ? zone_places[j] : ZonePlace{}; };
  const double tol = -p.clearance_mm;  // a penetration beyond this is a violation
  using K = TrayIssue::Kind;
  const auto add = [&](K kind, std::size_t slot, int other, double mm) { o.issues.push_back({kind, static_cast<int>(slot), other, mm}); };
  // Something seen that is nobody: blame the newest object it lies on.
  for (std::size_t k = 0; k < m; ++k) {
    if (object_of[k] >= 0) continue;
    ++o.unexplained_models;
    for (std::size_t j = n; j-- > 0;)
      if (box_penetration(models[k].box_mm, o.boxes[j]) > tol) {
        add(K::unexplained, j, -1, 0);
        break;
      }
  }
  for (std::size_t j = 0; j < n; ++j) {
    if (o.model_of[j] < 0) {  // hidden under (or merged with) the newest object over it
      int over = -1;
      for (std::size_t i = n; i-- > 0;)
        if (i != j && o.model_of[i] >= 0 && box_penetration(o.boxes[i], expected[j]) > tol) {
          over = static_cast<int>(i);
          break;
        }
      add(K::unseen, j, over, 0);
      continue;
    }
    if (const double out = outside_by(o.boxes[j], p.tray_w_mm, p.tray_h_mm); out > tol) add(K::outside, j, -1, out);
    for (const auto& z : jaw_zone_boxes(o.boxes[j], p.zone_depth_mm, place_of(j)))
      if (const double out = outside_by(z, p.tray_w_mm, p.tray_h_mm); out > tol) {
        add(K::zone_outside, j, -1, out);
        break;
      }
    if (const double off = std::hypot(o.boxes[j].cx - expected[j].cx, o.boxes[j].cy - expected[j].cy); off > p.off_mm)
      add(K::off_target, j, -1, off);
  }
  for (std::size_t j = 0; j < n; ++j)
    for (std::size_t i = 0; i < n; ++i) {
      if (i == j || o.model_of[i] < 0 || o.model_of[j] < 0) continue;
      if (i < j) {
        if (const double d = box_penetration(o.boxes[i], o.boxes[j]); d > tol) add(K::overlap, j, static_cast<int>(i), d);
      }
      // Object j in a jaw zone of object i: blocks i's regrasp.
      double worst = -1e18;
      for (const auto& z : jaw_zone_boxes(o.boxes[i], p.zone_depth_mm, place_of(i))) worst = std::max(worst, box_penetration(z, o.boxes[j]));
      if (worst > tol) add(K::zone_blocked, j, static_cast<int>(i), worst);
    }
  o.tray_items.reserve(n);
  for (const auto& b : o.boxes) o.tray_items.push_back(tray_item(b));
  return o;
}

}  // namespace graspack::executor
