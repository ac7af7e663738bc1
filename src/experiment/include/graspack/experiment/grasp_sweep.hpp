#pragma once
// The grasp success and timing experiment, shared by `graspack grasp` and
// `graspack run` (kind = "grasp").
#include <cstdint>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "graspack/runner/cells.hpp"
#include "graspack/runner/keys.hpp"
#include "graspack/packing/online_packer.hpp"

namespace graspack::experiment {


struct GraspOptions {
  static constexpr std::string_view kind = "grasp";  ///< the experiment file's kind and section
  static constexpr std::string_view about = "Plan grasps on rendered scenes (or a photo) and judge them on the exact footprints";
  std::string objects = "paper";  ///< paper, all, families, or a comma list of shape names and overlapping
  /// A scene of the user's (file or inline JSON) instead of `objects`: every
  /// trial renders it with the trial's seed and noise and grasps its top
  /// (last) object. The CSV's object column is the file's name.
  std::string scene;
  /// A folder of the user's objects instead of `objects`: polygon files
  /// (.csv, .json) and silhouette images (traced at mask_length_mm), one
  /// object per file named by its stem (graspack/vision/outline_io.hpp).
  std::string objects_dir;
  double mask_length_mm = 80;
  /// Registered grasp planners (graspack/grasp/grasp_planner.hpp), a comma
  /// list: every planner meets the same scenes (the seed does not depend on
  /// the planner), so their rows pair up.
  std::string planner = "hough";
  /// Also search the exact footprints for any grasp the judge accepts
  /// (grasp/oracle.hpp): the graspable column, the bound on success.
  bool bound = false;
  int trials = 100;               ///< per object and noise level
  std::string noise_list = "2";
  std::vector<double> noises = {2.0};
  double illumination = 0.25;
  bool shadow = true;
  /// The render engine (vision::render_engines()). Under "povray" the trials
  /// also sweep the objects' materials, the tables and the camera's tilt
  /// (deg; the camera turned about the table's x axis to look at the
  /// table's centre), renders come from `render_cache`, and the rows gain
  /// those columns and the modeller's accuracy on the target.
  std::string engine = "synthetic";
  std::vector<std::string> materials = {"matte"}, tables = {"grey"};
  std::vector<double> tilts_deg = {0};
  double thickness_mm = 20;
  std::string render_cache;
  std::uint64_t seed = 1;
  int jobs = 0;                   ///< the definition's thread count (timing runs use 1); --jobs overrides
  bool timing = true;
  bool no_timing = false;
  packing::Gripper gripper;       ///< the paper's defaults unless set
  std::string out = "results/grasp.csv";
  std::string draw;
  int draw_trial = 0;             ///< the trial drawn: of the first planner, look, noise level and object
  /// A real photo instead of rendered trials (graspack grasp --image): it is
  /// modelled and every whole object planned; `camera` is its JSON (optional),
  /// `table_roi` the table's region (optional; vision::parse_table_region).
  std::string image, camera, table_roi;
};

/// Runs the trials into target.out (one cell per trial); the summary is the
/// Figure-4 style table.
runner::ExperimentRun run_sweep(const GraspOptions& sweep, const runner::RunTarget& target);
struct SweepReader;
/// Reads the [grasp] section of an experiment file.
GraspOptions read_sweep(std::type_identity<GraspOptions>, const SweepReader& in);
/// Its keys: the files' [grasp], graspack grasp's flags.
const std::vector<runner::Key>& sweep_keys(std::type_identity<GraspOptions>);
/// The command's help: what a run does, and examples (graspack grasp --help).
std::string_view sweep_help(std::type_identity<GraspOptions>);
/// What a run writes into `out` and beside it, by role ("rows", "trace", "summary", "drawing", ...).
std::vector<io::OutputSpec> sweep_outputs(const GraspOptions& sweep, const std::string& out);

}  // namespace graspack::experiment
