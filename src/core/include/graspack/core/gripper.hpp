#pragma once
// The parallel-jaw gripper, the one thing the delivery planner (its regrasp
// margins), the grasp planner and the executor all describe the same way.
// It lives here, below every module, so that grasping does not depend on
// packing only for this struct.

namespace graspack::core {

/// A parallel-jaw gripper. Defaults are a small industrial gripper (like the
/// paper's Schunk); all lengths in millimetres.
struct Gripper {
  double jaw_thickness_mm = 8.0;   ///< depth of each jaw, across the closing direction
  double jaw_clearance_mm = 2.0;   ///< room left beside each jaw for positioning error
  double jaw_length_mm = 20.0;     ///< extent of a jaw along the object's edge
  double max_opening_mm = 110.0;   ///< largest distance between the open jaws
  double friction = 0.4;           ///< jaw-object Coulomb friction coefficient
};

}  // namespace graspack::core
