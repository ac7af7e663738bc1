#include "outline_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace graspack::vision::detail {
namespace {
constexpr double kPi = std::numbers::pi;
}

Polygon2 ellipse(double cx, double cy, double a, double b, int n, double turn) {
  const double c = std::cos(turn), s = std::sin(turn);
  Polygon2 p;
  for (int i = 0; i < n; ++i) {
    const double t = 2 * kPi * i / n, x = a * std::cos(t), y = b * std::sin(t);
    p.emplace_back(cx + c * x - s * y, cy + s * x + c * y);
  }
  return p;
}

Polygon2 rounded_rect(double w, double h, double r, int per_corner) {
  r = std::min({r, w / 2, h / 2});
  if (r <= 0) return {{-w / 2, -h / 2}, {w / 2, -h / 2}, {w / 2, h / 2}, {-w / 2, h / 2}};
  Polygon2 p;
  const double cx[4] = {w / 2 - r, -w / 2 + r, -w / 2 + r, w / 2 - r};
  const double cy[4] = {h / 2 - r, h / 2 - r, -h / 2 + r, -h / 2 + r};
  for (int c = 0; c < 4; ++c)
    for (int i = 0; i <= per_corner; ++i) {
      const double t = kPi / 2 * (c + static_cast<double>(i) / per_corner);
      p.emplace_back(cx[c] + r * std::cos(t), cy[c] + r * std::sin(t));
    }
  return p;
}

Polygon2 scaled(const Polygon2& p, double sx, double sy, double dx, double dy) {
  Polygon2 out;
  for (const auto& v : p) out.emplace_back(sx * v.x() + dx, sy * v.y() + dy);
  return out;
}

Polygon2 capsule(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double r, int per_cap) {
  const Eigen::Vector2d d = b - a;
  const double dir = d.norm() > 0 ? std::atan2(d.y(), d.x()) : 0;
  Polygon2 p;
  for (const auto& [centre, from] : {std::pair{b, dir - kPi / 2}, std::pair{a, dir + kPi / 2}})
    for (int i = 0; i <= per_cap; ++i) {
      const double t = from + kPi * i / per_cap;
      p.push_back(centre + r * Eigen::Vector2d(std::cos(t), std::sin(t)));
    }
  return p;
}

std::vector<Polygon2> limb(const std::vector<Eigen::Vector2d>& joints, double r) {
  std::vector<Polygon2> parts;
  for (std::size_t i = 0; i + 1 < joints.size(); ++i) parts.push_back(capsule(joints[i], joints[i + 1], r));
  return parts;
}

}  // namespace graspack::vision::detail
