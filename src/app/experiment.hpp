#pragma once
// Experiments as data: a TOML file names what a run sweeps and where its CSV
// goes; `graspack run FILE` executes it. A new experiment is a new file.
#include <string>
#include <vector>

#include "grasp_sweep.hpp"
#include "tidy_sweep.hpp"
#include "pack_sweep.hpp"

namespace graspack::app {

struct Experiment {
  std::string file;
  std::string name;
  std::string description;
  std::string kind;    ///< "pack", "grasp" or "tidy"
  std::string output;  ///< CSV path, relative to the working folder
  PackSweep pack;
  GraspOptions grasp;
  TidyOptions tidy;
  std::vector<std::string> classes;  ///< labels, for the summary
};

/// Reads and checks an experiment file; throws io::InputError naming file,
/// line and key on malformed input or unknown keys.
Experiment read_experiment(const std::string& path);
/// The same from text in memory; `path` names it in errors. Without
/// `make_streams` the item streams are checked but not generated (fuzzing).
Experiment parse_experiment(const std::string& text, const std::string& path, bool make_streams = true);

/// The metadata sidecar written beside every result CSV (NAME.meta.json).
std::string metadata_json(const std::string& experiment, const std::string& config_file, int threads,
                          double wall_seconds);
std::string metadata_path(const std::string& csv_path);
/// The sidecar of a command's CSV output: metadata_path(csv), or "" when the
/// CSV goes to standard output or a device (nothing to sit beside).
std::string sidecar_for(const std::string& csv_path);
/// Writes sidecar_for(csv_path) (if any) for a one-shot command.
void write_sidecar(const std::string& csv_path, const std::string& what, double wall_seconds);
/// The command line recorded in every sidecar (set once by main).
void set_command_line(std::vector<std::string> argv);
[[nodiscard]] const std::vector<std::string>& command_line();

}  // namespace graspack::app
