#pragma once
// What every grasp planner returns: ranked parallel-jaw grasps on the table
// plane, with a status saying why there are none.
#include <array>
#include <string_view>
#include <vector>

namespace graspack::grasp {

struct Segment2 {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

struct Grasp {
  double x_mm = 0, y_mm = 0;  ///< gripper centre on the table
  double yaw = 0;             ///< direction in which the jaws close (rad, table frame)
  double width_mm = 0;        ///< object width between the two grasp regions
  double opening_mm = 0;      ///< width + 2 clearance: how far the jaws open before closing
  double contact_mm = 0;      ///< common length of the two grasp regions
  std::array<Segment2, 2> regions_px{}, regions_mm{};  ///< the two grasp regions
  double score_length = 0, score_clearance = 0, score_centroid = 0, score = 0;
  double robustness = -1;     ///< share of perturbed grasps that still hold on the model; -1: not checked (planner-specific)
  bool refined = false;
};

enum class PlanStatus { ok, no_contour, no_parallel_pair, edges_too_short, too_wide, collision };
std::string_view name(PlanStatus s);

struct PlanTimings {
  double hough_us = 0, pairing_us = 0, refine_us = 0;
};

struct PlanResult {
  PlanStatus status = PlanStatus::no_contour;
  std::vector<Grasp> grasps;  ///< best first
  PlanTimings timings;
  int peaks = 0, candidates = 0;
  bool refine_rejected = false;  ///< the refinement's pair would collide; the unrefined one was kept
};

}  // namespace graspack::grasp
