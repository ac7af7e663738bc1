#pragma once
// Each subcommand registers its flags on the CLI11 app and returns the
// function that runs it (exit code).
#include <CLI/CLI.hpp>

#include <functional>
#include <memory>

#include "graspack/runner/keys.hpp"
#include "graspack/io/atomic_file.hpp"

#include "graspack/packing/online_packer.hpp"

namespace graspack::runner {
struct RunControl;
}
namespace graspack::experiment {
struct KindInfo;
}
namespace graspack::analysis {}

namespace graspack::app {

// The commands are thin: flags, help and printing over the experiment kinds,
// the runner and the analysis.
using namespace graspack::experiment;
using namespace graspack::runner;
using namespace graspack::analysis;

/// What every command is told besides its own flags.
struct Context {
  io::Overwrite overwrite = io::Overwrite::refuse;  ///< --force: outputs may replace existing files
};
using Runner = std::function<int(const Context&)>;

Runner add_generate(CLI::App& app);
Runner add_paper(CLI::App& app);
Runner add_pack(CLI::App& app);
Runner add_run(CLI::App& app);
Runner add_validate(CLI::App& app);
Runner add_render(CLI::App& app);
Runner add_calibrate(CLI::App& app);
Runner add_regress(CLI::App& app);
Runner add_merge(CLI::App& app);
Runner add_compare(CLI::App& app);
Runner add_list(CLI::App& app);



/// A number flag in [lo, hi]; unlike CLI::Range it refuses NaN.
CLI::Validator finite_in(double lo, double hi);
/// A seed flag: 0..2^64-1, refusing what would wrap (-1, 2^64).
CLI::Validator seed_check();
/// A switch flag: 1 or 0 (true or false).
CLI::Validator zero_or_one();

/// Every key of a kind that has a flag, as an option of `app`; the values
/// given land in `values` by key name (experiment_from_flags reads them).
void add_key_options(CLI::App& app, const std::vector<Key>& keys, const std::shared_ptr<FlagValues>& values);

/// --resume (and --jobs, unless the command's keys give it), shared by the commands that run experiments.
void add_run_control(CLI::App& app, RunControl& control, bool with_jobs = true);
/// Runs the experiment of kind `kind` that the flags `given` describe (the
/// definition an experiment file would hold), as a one-shot command: prints its summary.
int run_kind(const std::string& kind, const FlagValues& given, RunControl control, const Context& ctx);
/// An experiment kind as a command: its keys as flags, its help, run_kind.
Runner add_kind(CLI::App& app, const experiment::KindInfo& kind);

}  // namespace graspack::app
