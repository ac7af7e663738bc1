// graspack pack: the online delivery planner over Bischoff-Ratcliff streams
// or stream files, one CSV row per (instance, algorithm, margin setting).
#include <fmt/format.h>

#include <chrono>
#include <iostream>
#include <memory>
#include <variant>

#include "commands.hpp"
#include "graspack/experiment/definition.hpp"
#include "graspack/runner/metadata.hpp"
#include "graspack/experiment/pack_sweep.hpp"
#include "graspack/io/atomic_file.hpp"
#include "graspack/packing/layout_io.hpp"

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
  std::string trace = packing::trace_header(), regions = packing::regions_header();
  const PackRow* first_layout = nullptr;
  for (const PackRow& r : rows) {
    if (!r.layout) continue;
    if (!first_layout) first_layout = &r;
    const auto& s = sweep.streams[r.stream];
    const packing::LayoutKey key{s.label, s.problem, s.stream_seed, r.algorithm, r.split, r.margins};
    if (!sweep.trace_path.empty()) packing::append_trace(trace, key, *r.layout);
    if (!sweep.regions_path.empty() && r.layout->has_free_regions) packing::append_regions(regions, key, *r.layout);
  }
  outputs.add(sweep.trace_path, std::move(trace));
  outputs.add(sweep.regions_path, std::move(regions));
  if (!sweep.svg_path.empty() && first_layout) outputs.add(sweep.svg_path, svg_of(sweep, *first_layout));
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  for (const std::string* csv : {&out, &sweep.trace_path, &sweep.regions_path})
    if (!csv->empty()) add_sidecar(outputs, *csv, "pack", wall);
  outputs.commit();
  if (out != "-") std::cout << density_table(rows) << ratio_table(rows) << bound_table(rows) << tie_table(rows);
  if (sweep.validate) return report_validation(rows, std::cerr) ? 0 : 1;
  return 0;
}

}  // namespace

Runner add_pack(CLI::App& app) {
  app.description(
      "Pack item streams online into the tray with the paper's delivery planner (firstfit, bestfitVol,\n"
      "bestfitDist) or a classic baseline, with regrasp margins. One CSV row per (instance, algorithm,\n"
      "split, margin setting); lengths in millimetres, planning times in microseconds.\n"
      "Every flag is a key of an experiment file's [instances] or [pack] (graspack list keys).\n"
      "Examples:\n"
      "  graspack pack --class BR1-BR7 --algorithm all --margins none,gripper --out results/pack.csv\n"
      "  graspack pack --class BR3 --problems 1 --algorithm bestfitDist --trace t.csv --svg layout.svg\n"
      "  graspack pack --class BR1-BR7 --problems 1-10 --margins gripper --policy paper,shared,jaws --validate\n"
      "  graspack pack --class BR3 --problems 1 --trace t.csv --out a.csv && graspack pack --class BR4 --problems 1 --tray-state t.csv --out b.csv\n"
      "  graspack pack --stream instances/streams/BR1.csv --jaw-mm 8 --clearance-mm 2");
  auto values = std::make_shared<FlagValues>();
  add_key_options(app, sweep_keys(std::type_identity<PackSweep>{}), values);
  app.callback([values] {
    if (!values->count("classes") && !values->count("stream")) throw CLI::RequiredError("--class or --stream");
  });
  return [values](const Context& ctx) { return run_pack(*values, ctx.overwrite); };
}

}  // namespace graspack::app
