#pragma once
// The grasp planner interface and its registry. Every consumer — `graspack
// grasp`, the regression set, the tidy-up executor — asks the registry for a
// planner by name and calls plan(); none calls a planner's functions directly.
// A new planner is one file pair (a class derived from GraspPlanner) plus one
// row in src/grasp/src/registry.cpp (docs/extending.md).
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <opencv2/core/types.hpp>

#include "graspack/core/gripper.hpp"
#include "graspack/grasp/grasp.hpp"
#include "graspack/vision/camera.hpp"
#include "graspack/vision/modeller.hpp"

namespace graspack::grasp {

/// Outlines in image pixels (other objects the open jaws must not touch).
using Outlines = std::vector<std::vector<cv::Point>>;

class GraspPlanner {
 public:
  virtual ~GraspPlanner() = default;
  /// Ranked grasps (best first) for one object model seen by `camera`, or a
  /// status other than ok saying why there are none. Must be callable from
  /// several threads at once (experiments share one planner per run).
  [[nodiscard]] virtual PlanResult plan(const vision::ObjectModel& object, const Outlines& obstacles,
                                        const vision::Camera& camera, const core::Gripper& gripper) const = 0;
};

struct PlannerInfo {
  std::string_view name;          ///< as on the command line and in experiment files
  std::string_view summary;       ///< one line for --help and graspack list
  bool builtin = true;            ///< compiled into graspack (false: registered at run time)
  std::string_view version = {};  ///< of a registered planner: its author's version string
  std::string_view origin = {};   ///< of a registered planner: the plugin's path, or "program"
};

/// Every registered planner: the built-ins (the paper's first), then those
/// registered at run time.
const std::vector<PlannerInfo>& grasp_planners();
/// The built-in planners only: what graspack's own results and regression set hold.
std::vector<PlannerInfo> builtin_grasp_planners();
/// "hough, hough_unrefined, ..." for help texts and errors.
std::string grasp_planner_names(std::string_view separator = ", ");
/// The registered planner of that name with its default parameters; throws
/// std::invalid_argument listing the names otherwise.
std::unique_ptr<GraspPlanner> make_grasp_planner(std::string_view name);

/// Registers a grasp planner of one's own under `name` (a label): `make`
/// builds one with its default parameters; it runs wherever a built-in runs
/// (graspack grasp --planner, [grasp] planner, the tidy-up). Throws
/// std::invalid_argument when the name is taken or not a label. Register
/// before planning starts (not synchronised with running experiments).
void register_planner(const std::string& name, std::function<std::unique_ptr<GraspPlanner>()> make, const std::string& summary,
                      const std::string& version = "", const std::string& origin = "program");
/// Records where a registered planner came from (the plugin loader's path).
void set_planner_origin(const std::string& name, const std::string& origin);

}  // namespace graspack::grasp
