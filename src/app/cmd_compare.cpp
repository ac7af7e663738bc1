// graspack compare: paired statistics of one factor's levels in a results CSV.
#include <fmt/format.h>

#include <chrono>

#include "graspack/analysis/compare.hpp"
#include "graspack/runner/metadata.hpp"
#include "graspack/runner/options.hpp"
#include "graspack/io/atomic_file.hpp"
#include "commands.hpp"

namespace graspack::app {

Runner add_compare(CLI::App& app) {
  struct Options {
    std::string file, out, by, keys, average;
    CompareOptions compare;
  };
  auto o = std::make_shared<Options>();
  app.description(
      "Compare the levels of one factor (algorithm, split, policy, planner, noise, ...) in any results CSV,\n"
      "paired: rows that agree on every key column except the factor are one observation under each level\n"
      "(the same problem, stream seed and margins packed by two algorithms). For every pair of levels (or\n"
      "every level against --baseline), per group of --by: the mean paired difference level - baseline with\n"
      "its 95 % t interval, wins/ties/losses (higher counts as better), Wilcoxon's signed-rank test (zero\n"
      "differences dropped; exact up to 50 pairs without tied magnitudes, else the normal approximation with\n"
      "tie and continuity correction) and the p-value Holm-adjusted over the pairs of the group.\n"
      "Key columns by default: the parameter columns graspack writes (class, problem, stream_seed, split,\n"
      "jaw_mm, clearance_mm, safety_mm, policy, free_jaw_axis, planner, object, trial, seed, noise, scene,\n"
      "errors, ...) that the file has, minus the factor, the metric and --by; --keys names them instead.\n"
      "Examples:\n"
      "  graspack compare results/density.csv --factor algorithm --baseline bestfitDist --by jaw_mm,split --average stream_seed\n"
      "  graspack compare results/grasp_planners.csv --factor planner --metric outcome=success --by noise\n"
      "  graspack compare results/policies.csv --factor policy --baseline paper --out policy_pairs.csv");
  app.add_option("file", o->file, "Results CSV with a header (graspack's or your own)")->required();
  app.add_option("--factor", o->compare.factor, "The column whose levels are compared")->required();
  app.add_option("--metric", o->compare.metric,
                 "A numeric column (higher is better; empty cells are unmeasured), or COLUMN=VALUE: 1 where the "
                 "column holds VALUE, else 0 (e.g. outcome=success)")
      ->capture_default_str();
  app.add_option("--baseline", o->compare.baseline, "Compare every level with this one (default: every pair of levels)");
  app.add_option("--by", o->by, "Comma list of columns: one table per combination of their values");
  app.add_option("--keys", o->keys, "Comma list of the columns that identify an observation (default: see above)");
  app.add_option("--average", o->average,
                 "Comma list of key columns averaged away before pairing (e.g. stream_seed: one value per problem over "
                 "its arrival orders, so the pairs are independent problems)");
  app.add_option("--out", o->out, "Also write the comparisons as tidy CSV (one row per pair of levels and group)");
  return [o](const Context& ctx) {
    o->compare.by = parse_name_list(o->by);
    o->compare.keys = parse_name_list(o->keys);
    o->compare.average = parse_name_list(o->average);
    if (!o->out.empty()) io::check_outputs({{"--out", o->out}, {"--out's sidecar", sidecar_for(o->out)}}, ctx.overwrite);
    const auto t0 = std::chrono::steady_clock::now();
    const CompareResult res = compare_csv(o->file, o->compare);
    if (res.rows.empty())
      throw std::invalid_argument(fmt::format("{}: fewer than two levels of {} to compare", o->file, o->compare.factor));
    io::OutputSet outputs(ctx.overwrite);
    if (!o->out.empty()) {
      outputs.add(o->out, comparison_csv(o->compare, res));
      add_sidecar(outputs, o->out, "compare", std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
    outputs.commit();
    fmt::print("{}", comparison_table(o->compare, res));
    return 0;
  };
}

}  // namespace graspack::app
