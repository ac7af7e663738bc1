#pragma once
// Ground-truth check of a planned grasp against the scene's exact footprints
// (mm), with the gripper as two rectangular jaws (jaw length x thickness).
//
//  1. The open jaws, lowered at the planned pose, must not intersect any
//     object (collision_on_descent; also when a closing jaw meets another
//     object before the target). Objects the target lies on (earlier in the
//     scene and overlapping it) are below the jaws, which stop at the
//     target's height (the paper's force-controlled approach): they do not
//     count. This is the one place where the 2D check reasons in 2.5D.
//  2. Closing, each jaw stops at its first contact with the target; both must
//     touch it (no_contact) and the final width must not exceed the maximum
//     opening (too_wide).
//  3. Contact: the points of the target within `compliance_mm` of each closed
//     jaw face (rubber pads) form two intervals along the jaw. For flat jaws
//     the grasp is antipodal when some pair of contact points lies inside both
//     friction cones: the intervals are at most friction x width apart
//     (not_antipodal), and each is at least `min_contact_mm` long
//     (contact_too_short).
#include <string_view>
#include <vector>

#include "graspack/grasp/planner.hpp"
#include "graspack/vision/scene.hpp"

namespace graspack::grasp {

enum class Outcome { success, collision_on_descent, no_contact, too_wide, not_antipodal, contact_too_short };
std::string_view name(Outcome o);
const std::vector<Outcome>& all_outcomes();

struct EvalParams {
  double compliance_mm = 1.0;   ///< how far the jaw pads give: contact = target within this of the face
  double min_contact_mm = 5.0;  ///< shortest contact that holds
};

struct Evaluation {
  Outcome outcome = Outcome::no_contact;
  double final_width_mm = 0;   ///< jaw distance at contact
  double centre_offset_mm = 0; ///< planned centre minus the middle of the two contacts, across the object
  double contact_mm[2] = {0, 0};
  int collided_with = -1;      ///< object index for collisions
};

/// Checks grasp `g` on object `target` of `objects` (all exact footprints).
Evaluation evaluate_grasp(const Grasp& g, const std::vector<vision::TruthObject>& objects, int target,
                          const Gripper& gripper = {}, const EvalParams& params = {});

/// The Cornell rectangle metric: the grasp rectangle (opening x jaw length)
/// overlaps a ground-truth one (the box's short-side and, when it fits,
/// long-side grasp) with IoU > 25 % and yaw within 30 degrees.
struct CornellResult {
  bool match = false;
  double best_iou = 0;
  double yaw_err_deg = 0;  ///< to the ground-truth rectangle closest in yaw
};
CornellResult cornell(const Grasp& g, const vision::TruthObject& truth, const Gripper& gripper = {});

}  // namespace graspack::grasp
