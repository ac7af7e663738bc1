#pragma once
// Which object of a camera image to grasp, and what the open jaws must avoid:
// the one top-object rule shared by `graspack grasp`, the regression set and
// the executor.
//
// The modeller lists unoccluded models first (largest first); the top object
// is the first model the caller accepts. Other unoccluded objects are
// obstacles for the open jaws; occluded ones lie under the target, below the
// jaws (Baumgartl & Henrich, section 3: only the uppermost object is grasped).
#include <cstddef>
#include <functional>
#include <optional>
#include <vector>

#include "graspack/grasp/grasp_planner.hpp"
#include "graspack/vision/modeller.hpp"

namespace graspack::grasp {

struct TargetRule {
  /// Only whole outlines: skip occluded models and those cut by the image
  /// border (their box is a visible part only; delivering on it collides).
  bool whole_outline_only = false;
};

struct Target {
  std::size_t model = 0;  ///< index into the models
  Outlines obstacles;
};

/// The first model that passes `rule` and `accept` (all, when empty), with its
/// obstacles; nullopt when there is none.
std::optional<Target> choose_target(const std::vector<vision::ObjectModel>& models, const TargetRule& rule = {},
                                    const std::function<bool(std::size_t)>& accept = {});

/// The obstacles for grasping model `target`: the other models' outlines,
/// occluded ones too when `include_occluded` (in a tray, nothing lies under
/// anything, so an "occluded" model is a mistaken split and still in the way).
Outlines obstacles_for(const std::vector<vision::ObjectModel>& models, std::size_t target, bool include_occluded = false);

}  // namespace graspack::grasp
