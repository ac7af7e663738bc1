// The grasp module's only CGAL translation unit (see exact_region.hpp).
#include "exact_region.hpp"

#include <CGAL/Boolean_set_operations_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_set_2.h>
#include <CGAL/Polygon_with_holes_2.h>

#include <iterator>
#include <stdexcept>

namespace graspack::grasp::detail {
namespace {

using K = CGAL::Exact_predicates_exact_constructions_kernel;
using Point = K::Point_2;
using Poly = CGAL::Polygon_2<K>;
using PolyH = CGAL::Polygon_with_holes_2<K>;
using PSet = CGAL::Polygon_set_2<K>;

/// Counter-clockwise CGAL polygon without repeated consecutive vertices.
Poly to_cgal(const vision::Polygon2& p) {
  Poly out;
  for (const auto& v : p) {
    const Point q(v.x(), v.y());
    if (out.is_empty() || (q != *(out.vertices_end() - 1))) out.push_back(q);
  }
  while (out.size() > 1 && *out.vertices_begin() == *(out.vertices_end() - 1)) out.erase(out.vertices_end() - 1);
  if (out.size() < 3 || !out.is_simple()) throw std::invalid_argument("footprint polygon is not simple");
  if (out.orientation() == CGAL::ZERO) throw std::invalid_argument("footprint polygon has no area");
  if (out.orientation() == CGAL::CLOCKWISE) out.reverse_orientation();
  return out;
}

void append_vertices(const Poly& p, std::vector<Eigen::Vector2d>& out) {
  for (auto v = p.vertices_begin(); v != p.vertices_end(); ++v) out.emplace_back(CGAL::to_double(v->x()), CGAL::to_double(v->y()));
}

}  // namespace

struct ExactRegion::Impl {
  std::vector<PolyH> pieces;  // the region as disjoint polygons with holes
};

ExactRegion::ExactRegion(const std::vector<vision::Polygon2>& parts, const std::vector<vision::Polygon2>& holes)
    : impl_(std::make_unique<Impl>()) {
  PSet set;
  for (const auto& p : parts) set.join(to_cgal(p));
  for (const auto& h : holes) set.difference(to_cgal(h));
  set.polygons_with_holes(std::back_inserter(impl_->pieces));
}

ExactRegion::ExactRegion(ExactRegion&&) noexcept = default;
ExactRegion& ExactRegion::operator=(ExactRegion&&) noexcept = default;
ExactRegion::~ExactRegion() = default;

std::vector<Eigen::Vector2d> ExactRegion::clip(const std::array<Eigen::Vector2d, 4>& window) const {
  Poly w;
  for (const auto& c : window) w.push_back(Point(c.x(), c.y()));
  std::vector<Eigen::Vector2d> out;
  if (w.orientation() == CGAL::ZERO) return out;
  if (w.orientation() == CGAL::CLOCKWISE) w.reverse_orientation();
  const CGAL::Bbox_2 wb = w.bbox();
  for (const PolyH& piece : impl_->pieces) {
    if (!CGAL::do_overlap(wb, piece.outer_boundary().bbox())) continue;
    std::vector<PolyH> cut;
    CGAL::intersection(piece, w, std::back_inserter(cut));
    for (const PolyH& c : cut) {
      append_vertices(c.outer_boundary(), out);
      for (auto h = c.holes_begin(); h != c.holes_end(); ++h) append_vertices(*h, out);
    }
  }
  return out;
}

}  // namespace graspack::grasp::detail
