#pragma once
// A footprint as an exact region, for the grasp evaluator. The only CGAL in
// the grasp module lives behind this header (CGAL's headers cost ~30 s and
// 1.2 GB per translation unit); the evaluator sees doubles only.
//
// Why exact: the questions the evaluator asks — does a jaw's rectangle
// overlap the object with positive area, how far does the object reach into
// the closing strip, which points lie within the pads' compliance of a face —
// are questions about the intersection of a non-convex region with a
// rectangle. A polygon clip (Sutherland–Hodgman) answers them with extra
// zero-area bridge edges along the clip lines whose vertices are not points
// of the object, which made about 8 % of non-convex verdicts wrong. The
// regularised intersection here has no such edges: its vertices are object
// vertices inside the window, crossings of object edges with the window's
// edges, and window corners inside the object, computed with exact
// arithmetic and rounded to double only when returned.
#include <array>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "graspack/vision/shapes.hpp"

namespace graspack::grasp::detail {

class ExactRegion {
 public:
  /// The union of `parts` less the union of `holes` (table mm). Each polygon
  /// must be simple; either orientation is accepted. Throws
  /// std::invalid_argument on a polygon that is not simple.
  ExactRegion(const std::vector<vision::Polygon2>& parts, const std::vector<vision::Polygon2>& holes);
  ExactRegion(ExactRegion&&) noexcept;
  ExactRegion& operator=(ExactRegion&&) noexcept;
  ~ExactRegion();

  /// Vertices (outer boundaries and holes) of the region's regularised
  /// intersection with the convex quadrilateral `window` (corners in either
  /// order around it); empty when the intersection has no area, so touching
  /// is not overlapping.
  [[nodiscard]] std::vector<Eigen::Vector2d> clip(const std::array<Eigen::Vector2d, 4>& window) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace graspack::grasp::detail
