#pragma once
// The grasp success and timing experiment, shared by `graspack grasp` and
// `graspack run` (kind = "grasp").
#include <cstdint>
#include <string>
#include <vector>

#include "graspack/experiment/cells.hpp"
#include "graspack/packing/online_packer.hpp"

namespace graspack::experiment {


struct GraspOptions {
  std::string objects = "paper";  ///< paper, all, or a comma list of shape names and overlapping
  /// A scene of the user's (file or inline JSON) instead of `objects`: every
  /// trial renders it with the trial's seed and noise and grasps its top
  /// (last) object. The CSV's object column is the file's name.
  std::string scene;
  std::string planner = "hough";   ///< a registered grasp planner (graspack/grasp/grasp_planner.hpp)
  int trials = 100;               ///< per object and noise level
  std::string noise_list = "2";
  std::vector<double> noises = {2.0};
  double illumination = 0.25;
  bool shadow = true;
  std::uint64_t seed = 1;
  int jobs = 0;                   ///< the definition's thread count (timing runs use 1); --jobs overrides
  bool timing = true;
  bool no_timing = false;
  packing::Gripper gripper;       ///< the paper's defaults unless set
  std::string out = "results/grasp.csv";
  std::string draw;
};

/// Runs the trials, writes the CSV (with a leading experiment column when
/// `experiment` is not empty); the summary is the Figure-4 style table.
/// One cell per trial; `identity` (default: from the options) guards resume and merge.
ExperimentRun run_grasp_experiment(const GraspOptions& o, const std::string& experiment, const RunControl& control,
                         const std::string& identity = {});

}  // namespace graspack::experiment
