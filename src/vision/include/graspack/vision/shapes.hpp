#pragma once
// Object footprints on the table, modelled after the paper's test objects
// (Figure 4: baby's rattle, salt and pepper shakers, remote control, music
// player, a box) plus generic shapes. A footprint is a union of simple
// polygons in the object's own frame (mm, counter-clockwise), less its holes; curved
// boundaries are sampled finely (every 1.5 degrees or better).
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace graspack::vision {

using Polygon2 = std::vector<Eigen::Vector2d>;

struct ShapeSpec {
  std::string name;           ///< a library name (see shape_names()), or "polygon" for `outline`
  double width_mm = 0;        ///< 0: the library default
  double height_mm = 0;       ///< 0: the library default
  double radius_mm = 0;       ///< corner or disc radius, 0: default
  std::uint64_t seed = 0;     ///< the member of a random family (see shape_families())
  /// name "polygon": the user's own footprint, object frame (mm), each
  /// polygon simple (see polygon_problem); `label` names it in results.
  std::vector<Polygon2> outline, outline_holes;
  std::string label;
};

struct Shape {
  std::string name;
  std::vector<Polygon2> parts;  ///< union of these, object frame, mm
  std::vector<Polygon2> holes;  ///< cut out of the union (a ring's hole, a handle's eye), object frame, mm
  bool straight_sides = true;   ///< false for discs, ellipses and the rattle (no box angle to speak of)
  std::array<int, 3> colour{};  ///< default BGR colour
};

/// Names the library knows, paper's objects first.
const std::vector<std::string>& shape_names();
/// The seeded random families (ShapeSpec::seed picks the member): the
/// generic polygons and the unknown-object families — star, crown, comb,
/// fork, fourier (organic outlines), ring (a hole), wrench (thin handle, hole,
/// open jaw), bone, insect (thin jointed legs and antennae), lobes (a disc
/// edged with small round lobes), neck (blobs joined by narrow necks), notch
/// (a plate with near-parallel slots), truncated_triangle (cut tips), animal
/// (a four-legged silhouette) and tool (hammer, spoon, key, spatula). A
/// family member's longer side is 60-100 mm unless width_mm gives it.
const std::vector<std::string>& shape_families();
/// The paper's Figure 4 objects.
const std::vector<std::string>& paper_objects();
/// Builds a shape; throws std::invalid_argument on an unknown name or a bad size.
Shape make_shape(const ShapeSpec& spec);
/// A library shape at its default size (seed 0 for the families).
Shape make_shape(const std::string& name);

/// What is wrong with a polygon as a footprint outline, or empty when it is
/// fine: fewer than 3 distinct points, a non-finite coordinate, no area, or
/// edges that cross or touch (not simple). O(n^2) in the vertex count.
std::string polygon_problem(const Polygon2& p);

/// What is wrong with `hole` as a hole of `outline`, or empty when it lies
/// strictly inside one of the outline's polygons.
std::string hole_problem(const std::vector<Polygon2>& outline, const Polygon2& hole);

/// Transforms object-frame points by the pose (x, y, theta).
Polygon2 place(const Polygon2& p, double x, double y, double theta);

}  // namespace graspack::vision
