#pragma once
// The modeller judged against the ground truth of rendered scenes: how far a
// modelled box is from the true minimum box, and which object a model shows.
// Used by the model and tidy experiments and the tests, never by the robot.
#include <vector>

#include "graspack/vision/modeller.hpp"

namespace graspack::vision {

struct TruthObject;

/// How far a modelled box is from the ground truth's minimum box.
struct BoxError {
  double centre_mm = 0;
  double angle_deg = 0;    ///< of the long side, folded to [0, 90]; NaN when the truth has no box angle
  double width_mm = 0;     ///< modelled minus true, long side
  double height_mm = 0;    ///< modelled minus true, short side
};

/// The truth's box angle is meaningless for curved shapes and ambiguous for
/// squares (sides within 2 mm): angle_deg is NaN for the first and folded to
/// [0, 45] for the second.
BoxError compare_box(const Box& model_mm, const TruthObject& truth);

/// Intersection over union, on the table, of the model's outline (its
/// outer contour's pixels taken to the table, filled) and the truth's
/// footprint (its parts' union: the outer outline too, holes filled),
/// rasterised at 0.25 mm. 1 is a perfect outline.
double outline_iou(const ObjectModel& model, const TruthObject& truth, const Camera& camera);

/// Distance (mm) of a table point outside an object's footprint; <= 0 inside.
double outside_by(const TruthObject& truth, double x_mm, double y_mm);

/// The truth object a model shows: the one that holds most of its outline
/// (within 2 mm), the topmost on ties; -1 when none. The box centre alone
/// would miss L-shapes and the rattle, whose box centre may lie outside them.
int shown_truth(const ObjectModel& model, const std::vector<TruthObject>& truth, const Camera& camera);

}  // namespace graspack::vision
