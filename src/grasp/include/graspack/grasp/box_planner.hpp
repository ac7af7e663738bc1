#pragma once
// The bounding-box grasp: the baseline every edge-based planner must beat.
// The object modeller already gives the minimum-area box (Baumgartl &
// Henrich, section 3, "object model"); this planner closes the jaws across
// the box's shorter side at its centre, or across the longer side when the
// shorter one is blocked, without looking at the outline. It is right for
// boxes and fails where an object is narrower than its box under the jaws
// (a rattle's handle, an L-shape), which is what it is there to show.
// graspack's own baseline; the paper plans on edges (planner.hpp).
#include "graspack/grasp/grasp_planner.hpp"

namespace graspack::grasp {

class BoxPlanner final : public GraspPlanner {
 public:
  PlanResult plan(const vision::ObjectModel& object, const Outlines& obstacles, const vision::Camera& camera,
                  const core::Gripper& gripper) const override;
};

}  // namespace graspack::grasp
