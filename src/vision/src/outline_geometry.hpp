#pragma once
// Outline primitives the shape library and the seeded families build
// footprints from (object frame, counter-clockwise). Curves are sampled
// finely enough that the renderer and the exact judge see smooth outlines.
#include "graspack/vision/shapes.hpp"

namespace graspack::vision::detail {

/// An ellipse with semi-axes a, b about (cx, cy), turned by `turn` radians.
Polygon2 ellipse(double cx, double cy, double a, double b, int n = 240, double turn = 0);
/// A w x h rectangle centred on the origin with corners rounded by r.
Polygon2 rounded_rect(double w, double h, double r, int per_corner = 24);
/// p scaled by (sx, sy), then moved by (dx, dy).
Polygon2 scaled(const Polygon2& p, double sx, double sy, double dx = 0, double dy = 0);
/// The stadium of radius r around segment ab: a thin limb, a handle, a neck.
Polygon2 capsule(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double r, int per_cap = 16);
/// A bent limb: one capsule per segment of the polyline (they overlap at the joints).
std::vector<Polygon2> limb(const std::vector<Eigen::Vector2d>& joints, double r);

}  // namespace graspack::vision::detail
