#pragma once
// A whole-contour antipodal planner for a parallel-jaw gripper
// ("antipodal"), for objects nobody modelled in advance.
//
// The paper's planner (planner.hpp) needs two straight parallel edges; many
// objects have none (stars, forks, organic outlines), and where parts of the
// object stick out past the two chosen edges the open jaws hit them. This
// planner reasons about the whole outline instead, in the spirit of the
// antipodal samplers of Dex-Net / GQ-CNN (Mahler et al. 2017), without
// learning: for every closing direction and every jaw position along the
// jaws it takes the *outermost* contacts of the object inside the jaw strip
// (the jaws wrap the object, they need not sit on detected edges), so the
// open jaws never come down on the object itself; then it rates the grasp
// the way the judge (evaluate.hpp) will:
//  - contact: the outline within the pads' compliance of each face must run
//    at least min_contact_mm along the jaw;
//  - friction: the two contact intervals must overlap or lie within the
//    friction cones (gap <= mu x width, mu from the gripper);
//  - the gripper must open wide enough for the object plus clearance, with
//    the strip searched `jaw_end_margin_mm` beyond the jaws' ends, so a part
//    just past a jaw's end is not hit when the pose is a little off;
//  - neighbours: no other outline inside the jaws' swept strip;
//  - robustness: the share of perturbed grasps (yaw and position off by the
//    modeller's errors) that still hold on the model, and on the raw
//    contour: at 0.8 mm a pixel, the fitted lines cut chords across bumps
//    and toes up to a pixel high, so a jaw the fitted outline shows flush on
//    a long face may stop on a bump the pixels show and touch 1-3 mm of it.
// Contour pixels sit about half a pixel inside the object's 50 % edge, and
// sharp tips thinner than a pixel are not segmented at all: the searched
// outline is the simplified contour pushed out by `edge_bias_px` with mitred
// corners, which gives spikes their tips back. The open jaws of every
// candidate that reaches the robustness checks must also clear the raw
// contour (where noisy pixels scatter outside the fitted lines); the opening
// is widened for it.
//
// Speed (one thread): the outline is projected once per direction onto the
// jaw axis and binned (bin_mm); the reach of the object in every jaw strip
// is a sliding-window maximum over the bins, so one direction costs
// O(contour + bins). Directions are searched coarse to fine.
#include "graspack/grasp/grasp_planner.hpp"

namespace graspack::grasp {

struct AntipodalParams {
  double coarse_step_deg = 5;      ///< closing directions over [0, 180) at this step
  double fine_step_deg = 1;        ///< then around the best coarse directions at this step
  int fine_directions = 4;         ///< how many directions are refined (+- half the coarse step)
  double stretch_simplify_px = 1.0;///< straight stretches: the contour simplified to this (Douglas-Peucker) ...
  double stretch_min_mm = 4.0;     ///< ... edges at least this long add their normal as a direction
  double bin_mm = 0.5;             ///< resolution along the jaws
  /// The searched outline is the contour simplified to this (Douglas-Peucker),
  /// a line fitted to each stretch's pixels. Above 1 px on purpose: a
  /// straight edge a few degrees off the pixel grid is a staircase of 1 px
  /// steps, and a tolerance under a step keeps every step as an axis-aligned
  /// stretch, so a jaw nearly parallel to the edge sees a long flat contact
  /// the object does not have (convex polygons: 93 % at 0.7 px, 96 % at
  /// 1.3-1.8 px, bound 97 %).
  double simplify_px = 1.5;
  double fit_px = 0.75;            ///< a stretch whose pixels stray further from its fitted line is a curve: split (fitted_outline.hpp)
  int per_direction = 6;           ///< best jaw positions kept per direction
  double offset_step_mm = 1.0;     ///< jaw positions tried along the jaws
  double jaw_end_margin_mm = 1.5;  ///< the object's reach is taken this far beyond the jaws' ends
  double edge_bias_px = 0.5;       ///< outline pushed out by this, corners mitred (pixel centres lie inside the edge)
  double mitre_limit = 5;          ///< a corner moves at most this x edge_bias_px
  double check_spacing_mm = 0.5;   ///< the robustness checks sample the outline this densely
  double compliance_mm = 0.9;      ///< contact = outline within this of the face (the judge's pads give 1 mm)
  double min_contact_mm = 5.0;     ///< contact the search asks for (the judge holds with 5 mm); robustness ranks the rest
  double friction_share = 0.8;     ///< the search asks for a gap <= this x mu x width
  double obstacle_margin_mm = 1.5; ///< neighbours keep this far from the jaws' swept strip
  double centroid_sigma_mm = 15;   ///< torque term: 1 / (1 + (offset of the jaw centre from the centroid / sigma)^2)
  // Robustness: each of the best candidates is checked on the model under
  // these perturbations (a 3 x 3 grid of yaw x shift along the jaws, plus
  // shifts across), with the judge's rules and slightly stricter thresholds.
  int robust_candidates = 8;       ///< checked per batch ...
  int robust_batches = 4;          ///< ... and further batches while none is robust_enough
  double robust_enough = 0.8;
  double check_pads_mm = 0.8;      ///< the checks' pad compliance (the judge's is 1 mm) ...
  double check_contact_mm = 5.5;   ///< ... and shortest contact (the judge's is 5 mm): a margin for the model's error
  /// ... and the contact each variant needs on the raw contour, pushed out
  /// by edge_bias_px (the judge's 5 mm: the pixels are the model's evidence,
  /// not a margin). 300 scenes per family: animal 96.0 % with the check and
  /// 90.3 % without (0), insect 96.3 / 95.3 %, no family lower with it.
  double raw_contact_mm = 5.0;
  double contact_margin_mm = 2.0;  ///< a variant that holds counts half, rising to fully with this much contact to spare
  double perturb_yaw_deg = 2.0;
  double perturb_along_mm = 1.5;
  double perturb_across_mm = 0.8;
  int max_grasps = 8;
  double duplicate_yaw_deg = 3, duplicate_mm = 3;  ///< grasps this close to a better one are dropped
};

class AntipodalPlanner final : public GraspPlanner {
 public:
  explicit AntipodalPlanner(AntipodalParams params = {}) : params_(params) {}
  /// Status when there is no grasp: too_wide (in no direction does the whole
  /// object fit the opening, or no jaw strip does),
  /// edges_too_short (contacts everywhere shorter than min_contact_mm),
  /// no_parallel_pair (long contacts, but never inside the friction cones),
  /// collision (every remaining grasp blocked by a neighbour). Timings:
  /// pairing_us is the direction search, refine_us the robustness checks.
  PlanResult plan(const vision::ObjectModel& object, const Outlines& obstacles, const vision::Camera& camera,
                  const core::Gripper& gripper) const override;
  [[nodiscard]] const AntipodalParams& params() const noexcept { return params_; }

 private:
  AntipodalParams params_;
};

}  // namespace graspack::grasp
