#pragma once
// The tidy-up experiment, shared by `graspack tidy` and `graspack run`
// (kind = "tidy").
#include <cstdint>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "graspack/executor/tidy.hpp"
#include "graspack/runner/cells.hpp"
#include "graspack/runner/keys.hpp"
#include "graspack/packing/online_packer.hpp"

namespace graspack::experiment {


struct TidyOptions {
  static constexpr std::string_view kind = "tidy";  ///< the experiment file's kind and section
  static constexpr std::string_view about = "Tidy tables into a tray end to end with the mock executor, under seeded robot errors";
  std::string scene;                 ///< a scene spec, or empty for random tables
  std::string objects = "10";        ///< objects per random table: N or a range like 5-25
  int scenes = 1;                    ///< tables per error level (seeds seed, seed+1, ...)
  std::uint64_t seed = 1;
  std::vector<std::string> errors = {"none"};  ///< error levels: none, low, medium, high
  std::string errors_list = "none";
  std::string tray = "380x280";
  /// Safety margins to compare, each a sweep level: "4" (mm, fixed) or
  /// "errors" / "errors:K" (executor::error_safety_mm of the error level,
  /// k = 2 or K). Empty: the executor's fixed 4 mm, and no safety columns.
  std::vector<std::string> safety;
  /// Tray loops to compare, each a sweep level: open, observe, correct
  /// (executor::TrayLoop). Empty: open, and none of the loop's columns.
  std::vector<std::string> loops;
  /// Delivery planners' margin policies to compare, each a sweep level:
  /// paper, shared, jaws, jaws_outer (packing::MarginPolicy; the jaw zones
  /// the tray check and the regrasps use follow it). Empty: the executor's
  /// default (shared), and no policy column.
  std::vector<std::string> policies;
  /// Pick orders to compare, each a sweep level: paper (the topmost object
  /// first) and best_place (the one the delivery planner places best;
  /// executor::PickOrder). Empty: paper, and no pick_order column.
  std::vector<std::string> pick_orders;
  /// Seeded faults, executor::Faults::parse's form ("slip:0.1,drop:0.05,noise:0.1");
  /// empty: none. Loops or faults add the loop's columns.
  std::string faults;
  bool regrasp = true;
  std::string planner = "hough";     ///< a registered grasp planner
  bool timing = true;
  bool no_timing = false;
  int jobs = 0;                      ///< the definition's thread count; --jobs overrides
  packing::Gripper gripper;          ///< grasping and the tray's jaw margins
  std::string out = "results/tidy.csv";
  std::string summary;               ///< default: OUT with _summary.csv
  std::string draw;                  ///< folder for step images and the final tray (first table only)
};

/// A TidyOptions::safety level's margin under errors `e` (mm); throws
/// std::invalid_argument naming the level when it is none of the forms.
double tidy_safety_mm(const std::string& level, const executor::ExecutionErrors& e);
/// With an error-sized margin (errors, errors:K) the picks' jaw clearance is
/// sized from the errors too (executor::error_clearance_mm, same K); 0 (the
/// gripper's own) with a fixed margin; throws as tidy_safety_mm does.
double tidy_pick_clearance_mm(const std::string& level, const executor::ExecutionErrors& e, const packing::Gripper& g);
/// A TidyOptions::policies level: paper, shared, jaws or jaws_outer;
/// throws std::invalid_argument naming the choices otherwise.
packing::MarginPolicy tidy_policy(const std::string& name);

/// One cell per table; `identity` (default: from the options) guards resume and merge.
runner::ExperimentRun run_sweep(const TidyOptions& sweep, const runner::RunTarget& target);
struct SweepReader;
/// Reads the [tidy] section of an experiment file.
TidyOptions read_sweep(std::type_identity<TidyOptions>, const SweepReader& in);
/// Its keys: the files' [tidy], graspack tidy's flags.
const std::vector<runner::Key>& sweep_keys(std::type_identity<TidyOptions>);
/// The command's help: what a run does, and examples (graspack tidy --help).
std::string_view sweep_help(std::type_identity<TidyOptions>);
/// What a run writes into `out` and beside it, by role ("rows", "trace", "summary", "drawing", ...).
std::vector<io::OutputSpec> sweep_outputs(const TidyOptions& sweep, const std::string& out);

}  // namespace graspack::experiment
