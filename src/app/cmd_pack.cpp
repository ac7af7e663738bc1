// graspack pack: the online delivery planner over Bischoff-Ratcliff streams
// or stream files, one CSV row per (instance, algorithm, margin setting).
#include <fmt/format.h>

#include <chrono>
#include <iostream>
#include <variant>

#include "commands.hpp"
#include "graspack/experiment/definition.hpp"
#include "graspack/runner/metadata.hpp"
#include "graspack/experiment/pack_sweep.hpp"
#include "graspack/io/atomic_file.hpp"

namespace graspack::app {
namespace {

// The command's own runner: a one-shot in memory (the CSV may go to standard
// output), with the trace, regions and SVG files and the density tables printed.
int run_pack(const FlagValues& given, io::Overwrite overwrite) {
  const auto t0 = std::chrono::steady_clock::now();
  const Experiment x = experiment_from_flags("pack", given);
  const PackSweep& sweep = std::get<PackSweep>(x.sweep);
  const std::string& out = x.output;
  io::check_outputs({{"--out", out},
                     {"--out's sidecar", sidecar_for(out)},
                     {"--trace", sweep.trace_path},
                     {"--trace's sidecar", sidecar_for(sweep.trace_path)},
                     {"--regions", sweep.regions_path},
                     {"--regions' sidecar", sidecar_for(sweep.regions_path)},
                     {"--svg", sweep.svg_path}}, overwrite);
  const std::vector<PackRow> rows = run_pack_sweep(sweep);

  // Every output is complete in memory before any file is replaced.
  io::OutputSet outputs(overwrite);
  outputs.add(out, pack_csv(sweep, rows));
  add_layout_outputs(outputs, sweep, rows);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  for (const std::string* csv : {&out, &sweep.trace_path, &sweep.regions_path})
    if (!csv->empty()) add_sidecar(outputs, *csv, "pack", wall);
  outputs.commit();
  if (out != "-") std::cout << pack_summary(rows);
  if (sweep.validate) return report_validation(rows, std::cerr) ? 0 : 1;
  return 0;
}

}  // namespace

Runner add_pack(CLI::App& app) {
  app.description(std::string(sweep_help(std::type_identity<PackSweep>{})));
  auto values = std::make_shared<FlagValues>();
  add_key_options(app, sweep_keys(std::type_identity<PackSweep>{}), values);
  app.callback([values] {
    if (!values->count("classes") && !values->count("stream")) throw CLI::RequiredError("--class or --stream");
  });
  return [values](const Context& ctx) { return run_pack(*values, ctx.overwrite); };
}

}  // namespace graspack::app
