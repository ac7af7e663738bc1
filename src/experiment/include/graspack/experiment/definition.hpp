#pragma once
// Experiments as data: a TOML file names what a run sweeps and where its CSV
// goes; `graspack run FILE` executes it. A new experiment is a new file.
#include <string>
#include <string_view>
#include <map>
#include <variant>
#include <vector>

#include "graspack/experiment/grasp_sweep.hpp"
#include "graspack/runner/keys.hpp"
#include "graspack/experiment/model_sweep.hpp"
#include "graspack/experiment/tidy_sweep.hpp"
#include "graspack/experiment/pack_sweep.hpp"

namespace graspack::experiment {

/// Every kind of experiment: a sweep type with a `kind` name, a read_sweep()
/// for its section and a run_sweep() (docs/extending.md).
using Sweep = std::variant<PackSweep, GraspOptions, TidyOptions, ModelSweep>;

/// A kind of experiment: its name (the file's `kind` and section), what it
/// measures, and its keys (its reader reads them, its command takes them as flags).
struct KindInfo {
  std::string_view name;     ///< the file's kind and section, and the command (graspack NAME)
  std::string_view summary;  ///< one line
  std::string_view help;     ///< the command's help: what a run does, and examples
  const std::vector<runner::Key>& (*keys)();
};
/// Every kind, in the variant's order.
const std::vector<KindInfo>& experiment_kind_infos();
/// The kinds' names, in the variant's order ("pack", "grasp", "tidy", "model").
std::vector<std::string> experiment_kinds();
/// The keys every experiment file has (name, description, kind, output, plugins).
const std::vector<runner::Key>& common_keys();

struct Experiment {
  std::string file;
  std::string name;
  std::string description;
  std::string kind;    ///< "pack", "grasp" or "tidy": which sweep the file holds
  std::string output;  ///< CSV path, relative to the working folder
  Sweep sweep;         ///< what the experiment sweeps
  std::vector<std::string> classes;  ///< labels, for the summary
  std::vector<std::string> plugins;  ///< shared libraries it loads first (`plugins`, relative to the file)
};

/// Runs the experiment into `out` (a shard's path when sharded) and returns
/// its summary; `identity` guards resume and merge (see cells.hpp).
runner::ExperimentRun run_experiment(const Experiment& x, const std::string& out, const runner::RunControl& control,
                             const std::string& identity);

/// What `graspack run FILE` does: reads the definition, runs it into `out`
/// (empty: the file's own output), the shard's path when control.shard
/// slices it, with the experiment's name and a hash of the file's text as
/// identity; `path` gets the CSV's path.
runner::ExperimentRun run_experiment_file(const std::string& file, const std::string& out, runner::RunControl control, std::string* path);

/// Reads and checks an experiment file; throws io::InputError naming file,
/// line and key on malformed input or unknown keys.
Experiment read_experiment(const std::string& path);
/// The same from text in memory; `path` names it in errors. Without
/// `make_streams` the item streams are checked but not generated and no
/// plugin is loaded (fuzzing).
Experiment parse_experiment(const std::string& text, const std::string& path, bool make_streams = true,
                            const std::map<long, runner::FlagOfLine>* flags = nullptr);
/// The experiment a command's flags describe (`graspack pack|grasp|tidy|model`):
/// the definition an experiment file of that kind would hold, read by the
/// same reader; errors name the flag. Paths are relative to the working folder.
Experiment experiment_from_flags(const std::string& kind, const runner::FlagValues& given);

}  // namespace graspack::experiment
