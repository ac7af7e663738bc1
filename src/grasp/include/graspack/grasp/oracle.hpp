#pragma once
// The exhaustive search for a grasp on the exact footprints: the bound a
// planner that sees only an image is measured against. Where no grasp the
// judge (evaluate.hpp) accepts exists — a triangle's corner faces every side,
// so no 5 mm contact exists — no planner can succeed, and a family's success
// rate is read against the share of its objects that admit one.
//
// Every closing direction at `step_deg` and every jaw position along the
// jaws at `offset_step_mm`, with the jaws opened just wider than the object
// within the jaw strip (a wider opening can only add collisions), is screened
// on the exact footprint's reach per bin with thresholds relaxed by the
// bins' error; the candidates that pass are put to the judge in order of
// their estimated margin, and the first the judge accepts is returned. A
// coarse pass (4x the steps, 16 judged) runs first, since most objects admit
// many grasps. Holes are not searched for room for a jaw
// (the jaws close on the outside), so the bound ignores grasps of a ring's
// wall from inside its hole.
#include <optional>
#include <vector>

#include "graspack/core/gripper.hpp"
#include "graspack/grasp/evaluate.hpp"
#include "graspack/grasp/grasp.hpp"
#include "graspack/vision/scene.hpp"

namespace graspack::grasp {

struct OracleParams {
  double step_deg = 0.5;        ///< closing directions over [0, 180)
  double offset_step_mm = 0.25; ///< jaw positions along the jaws
  double bin_mm = 0.125;        ///< screening resolution along the jaws
  double margin_mm = 0.05;      ///< the jaws open this much wider than the object on each side
  int max_judged = 2000;        ///< judge calls in the full pass before giving up (reported as not found)
};

struct OracleResult {
  std::optional<Grasp> grasp;  ///< a grasp the judge accepts, when one was found
  int judged = 0;              ///< candidates put to the judge
};

/// Searches for a grasp of object `target` of `objects` that evaluate_grasp
/// accepts with `gripper` and `eval`.
OracleResult exhaustive_grasp(const std::vector<vision::TruthObject>& objects, int target, const core::Gripper& gripper = {},
                              const EvalParams& eval = {}, const OracleParams& params = {});

}  // namespace graspack::grasp
