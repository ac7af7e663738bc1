// graspack run FILE: one experiment from its TOML definition, whole or as
// one shard, resumable after a kill.
#include <fmt/format.h>

#include "graspack/runner/cells.hpp"
#include "commands.hpp"
#include "graspack/experiment/definition.hpp"

namespace graspack::app {
namespace {

struct RunOptions {
  std::string file;
  std::string out;
  std::string shard = "1/1";
  RunControl control;
};

int run_run(RunOptions& o, io::Overwrite overwrite) {
  o.control.shard = parse_shard(o.shard);
  o.control.overwrite = overwrite;
  std::string path;
  const ExperimentRun run = run_experiment_file(o.file, o.out, o.control, &path);
  fmt::print("{}", run.summary);
  return run.ok ? 0 : 1;
}

}  // namespace

void add_run_control(CLI::App& app, RunControl& c, bool with_jobs) {
  if (with_jobs)
    app.add_option("--jobs", c.jobs, "Threads (0: all cores); results do not depend on it")
        ->check(CLI::Range(0, 1024))
        ->capture_default_str();
  app.add_flag("--resume", c.resume,
               "Continue an interrupted run from its journal (OUT.journal): finished cells are not redone and "
               "the final CSV equals an uninterrupted run's");
}

Runner add_run(CLI::App& app) {
  auto o = std::make_shared<RunOptions>();
  app.description(
      "Run one experiment defined in a TOML file (see experiments/*.toml and docs/experiments.md): write its CSV,\n"
      "a metadata sidecar NAME.meta.json beside it, and print its summary. Every finished cell is journalled\n"
      "(OUT.journal) so a killed run continues with --resume. --shard K/N runs the K-th of N slices, for\n"
      "cluster job arrays; `graspack merge` joins the shards into the CSV of an unsharded run.\n"
      "Examples:\n"
      "  graspack run experiments/density.toml --force              # the checkout ships results/density.csv\n"
      "  graspack run experiments/density.toml --shard 3/8          # writes results/density.part-3-of-8.csv\n"
      "  graspack run experiments/density.toml --out d.csv --resume # after a kill: goes on from d.csv.journal");
  app.add_option("file", o->file, "Experiment definition (TOML)")->required()->check(CLI::ExistingFile);
  app.add_option("--out", o->out, "Write the CSV here instead of the file's 'output'");
  app.add_option("--shard", o->shard,
                 "Run only the K-th of N contiguous slices of the cells (1 <= K <= N); the output gets "
                 ".part-K-of-N before .csv")
      ->capture_default_str();
  add_run_control(app, o->control);
  return [o](const Context& ctx) { return run_run(*o, ctx.overwrite); };
}

}  // namespace graspack::app
