#pragma once
// The Hough-transform grasp planner for a parallel-jaw gripper.
//
// Baumgartl & Henrich, section 3 "Grasp Planning": straight edges of the
// object's contour are found with a Hough transform; parallel edges on
// opposite sides form candidate pairs of grasp regions; pairs are rated by
// jaw length (longer common edge is better) and by how well the object fits
// between the open jaws (more clearance is better); the best pair is projected
// onto the table to give gripper position, yaw and opening.
//
// graspack's own choices, where the paper is silent or where it departs:
//  - The accumulator is graspack's own, over the object's contour pixels only,
//    in (outward normal angle theta in [0, 2 pi), signed distance rho from the
//    object's centroid). Using the outward normal separates the two sides of
//    an object: a parallel pair is a peak at theta and one at theta + pi.
//    Each pixel votes only within +-vote_spread_deg of its local contour normal
//    (the "one angle range"), which keeps peaks sharp and the cost low.
//    Resolution: 1 degree and 1 pixel. At 1 degree the ends of a 120 px edge
//    drift 1 px from the bin's line, the same as the pixel quantisation.
//  - Supporting pixels of a peak lie within `line_tolerance_px` of its line;
//    gaps longer than `gap_px` split them into segments. The tolerance also
//    lets nearly straight runs of curved contours (the rattle) count as edges.
//  - A third metric (paper's "supporting line", Figure 5): the line joining
//    the two grasp regions should pass near the centroid (small torque).
//  - The chosen pair is refined with Ceres: two parallel lines sharing one
//    direction fitted to the supporting pixels with a Huber loss; the jaws
//    are checked again after the fit (the unrefined pair is kept when the
//    refined one would collide).
//  - Open jaws: contour pixels are taken half a pixel further out (they sit
//    inside the 50 % edge), must keep a margin from the jaws' inner faces,
//    and are checked a little beyond the jaws' ends: without this, most of
//    the paper planner's descent collisions are sub-millimetre near misses.
#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "graspack/core/gripper.hpp"
#include "graspack/grasp/grasp.hpp"
#include "graspack/grasp/grasp_planner.hpp"
#include "graspack/vision/camera.hpp"
#include "graspack/vision/modeller.hpp"

namespace graspack::grasp {

using core::Gripper;

/// Every constant of the planner, by stage. Defaults are the values all of
/// graspack's results were made with; the accumulator resolution (1 degree,
/// 1 pixel) is fixed.
struct PlannerParams {
  // Stage 1, outline normals.
  int normal_step_px = 4;          ///< tangent from the contour points this many before and after
  // Stage 2, Hough accumulator.
  int vote_spread_deg = 8;         ///< a pixel votes within +- this of its local normal
  // Stage 3, peaks.
  int peak_window_bins = 3;        ///< a peak is the maximum over +- this many bins in theta and rho
  int max_peaks = 40;              ///< strongest peaks kept (before the opposite sides are added)
  int opposite_window_deg = 2;     ///< the opposite side is looked up within +- this of theta + pi
  // Stage 4, edge segments.
  double line_tolerance_px = 2.0;  ///< supporting pixels lie this close to the line
  double edge_normal_tolerance_deg = 20.0;  ///< ... and their normal this close to the line's
  double gap_px = 4.0;             ///< larger gaps along a line split it into segments
  // Stage 5, pairing and rating.
  double min_contact_mm = 6.0;     ///< shortest common edge the jaws may hold
  double parallel_tolerance_deg = 3.0;
  double centroid_sigma_mm = 10.0; ///< torque metric: exp(-(offset / sigma)^2)
  double weight_length = 0.4, weight_clearance = 0.3, weight_centroid = 0.3;
  // Open jaws (stages 5 and 6): see jaws_blocked in planner.cpp.
  double edge_bias_px = 0.5;       ///< contour pixels lie this far inside the true edge
  double descent_margin_px = 0.0;  ///< an outline pixel keeps this far from a jaw's inner face
  double jaw_end_margin_mm = 0.5;  ///< the jaws' strip is checked this far beyond their ends
  // Stage 6, refinement.
  bool refine = true;              ///< Ceres refinement of the chosen pair
  int refine_max_support = 64;     ///< evenly spaced pixels per edge in the fit (more add time, not accuracy)
  int refine_max_iterations = 20;
  double refine_max_turn_deg = 5;  ///< a fit that turns the pair further is discarded
  // Stage 7, projection onto the table.
  int max_grasps = 8;              ///< how many ranked grasps to return
  double duplicate_yaw_deg = 3, duplicate_mm = 3;  ///< grasps this close to a better one are dropped
};

/// The Ceres version the refinement was built with (for run metadata; Ceres
/// itself stays private to this module).
std::string_view ceres_version() noexcept;

/// Plans grasps for one object model. `obstacles` are the outlines (pixels)
/// of other objects the open jaws must not touch.
PlanResult plan_grasps(const vision::ObjectModel& object, const vision::Camera& camera, const Gripper& gripper = {},
                       const PlannerParams& params = {},
                       const std::vector<std::vector<cv::Point>>& obstacles = {});

/// The Hough planner behind the GraspPlanner interface (registered as
/// "hough", and as "hough_unrefined" without the Ceres step).
class HoughPlanner final : public GraspPlanner {
 public:
  explicit HoughPlanner(PlannerParams params = {}) : params_(params) {}
  PlanResult plan(const vision::ObjectModel& object, const Outlines& obstacles, const vision::Camera& camera,
                  const Gripper& gripper) const override {
    return plan_grasps(object, camera, gripper, params_, obstacles);
  }
  [[nodiscard]] const PlannerParams& params() const noexcept { return params_; }

 private:
  PlannerParams params_;
};

}  // namespace graspack::grasp
