// graspack run FILE: one experiment from its TOML definition.
#include <fmt/format.h>
#include <tbb/task_arena.h>

#include <chrono>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "experiment.hpp"
#include "graspack/io/atomic_file.hpp"

namespace graspack::app {
namespace {

struct RunOptions {
  std::string file;
  std::string out;
  int jobs = 0;
};

int run_run(const RunOptions& o) {
  Experiment x = read_experiment(o.file);
  const std::string out = o.out.empty() ? x.output : o.out;
  // Grasp and tidy experiments write their own CSVs; the sidecar is common.
  const auto timed = [&](auto& opts, auto run) {
    opts.out = out;
    if (o.jobs > 0) opts.jobs = o.jobs;
    const auto t0 = std::chrono::steady_clock::now();
    const int rc = run(opts, x.name);
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    io::write_file_atomically(metadata_path(out),
                              metadata_json(x.name, o.file, opts.jobs > 0 ? opts.jobs : tbb::this_task_arena::max_concurrency(), secs));
    return rc;
  };
  if (x.kind == "tidy") return timed(x.tidy, run_tidy_experiment);
  if (x.kind == "grasp") return timed(x.grasp, run_grasp_experiment);
  x.pack.jobs = o.jobs;
  const int threads = o.jobs > 0 ? o.jobs : tbb::this_task_arena::max_concurrency();
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<PackRow> rows = run_pack_sweep(x.pack);
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  io::AtomicFile csv(out);
  write_pack_csv(csv.stream(), x.pack, rows, x.name);
  io::AtomicFile meta(metadata_path(out));
  meta.stream() << metadata_json(x.name, o.file, threads, secs);
  csv.commit();
  meta.commit();
  fmt::print("{}: {} rows in {:.1f} s -> {}\n\n{}", x.name, rows.size(), secs, out, density_table(x.pack, rows));
  if (x.pack.validate) {
    std::fflush(stdout);
    return report_validation(rows, std::cout) ? 0 : 1;
  }
  return 0;
}

}  // namespace

Runner add_run(CLI::App& app) {
  auto o = std::make_shared<RunOptions>();
  app.description(
      "Run one experiment defined in a TOML file (see experiments/*.toml and the README): write its CSV,\n"
      "a metadata sidecar NAME.meta.json beside it, and print its summary.\n"
      "Example:\n"
      "  graspack run experiments/density.toml");
  app.add_option("file", o->file, "Experiment definition (TOML)")->required()->check(CLI::ExistingFile);
  app.add_option("--out", o->out, "Write the CSV here instead of the file's 'output'");
  app.add_option("--jobs", o->jobs, "Threads (0: all cores); results do not depend on it")
      ->check(CLI::Range(0, 1024))
      ->capture_default_str();
  return [o] { return run_run(*o); };
}

}  // namespace graspack::app
