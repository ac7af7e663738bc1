// graspack pack: the online delivery planner over Bischoff-Ratcliff streams
// or stream files, one CSV row per (instance, algorithm, margin setting).
#include <fmt/format.h>

#include <chrono>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "graspack/experiment/metadata.hpp"
#include "graspack/experiment/definition.hpp"
#include "graspack/instances/br_generator.hpp"
#include "graspack/io/atomic_file.hpp"
#include "graspack/io/error.hpp"
#include "graspack/io/text.hpp"
#include "graspack/packing/layout_io.hpp"
#include "graspack/experiment/options.hpp"
#include "graspack/experiment/pack_sweep.hpp"

namespace graspack::app {
namespace {

using namespace instances;

struct PackOptions {
  std::string classes;
  std::string stream_file;
  std::string problems;
  std::uint64_t stream_seed = kDefaultStreamSeed;
  std::string order = "shuffled";
  std::string tray = "587x233";
  std::string algorithms = "bestfitDist";
  std::string splits = "maximal";
  double jaw_mm = 0, clearance_mm = 0, safety_mm = 0;
  std::string margins;
  std::string policies = "paper";
  std::string jaw_axes = "fixed";
  std::string tie_seeds = "0";
  bool reference = false;
  bool knapsack_bound = false;
  int bound_nodes = packing::BoundParameters{}.node_limit;
  double bound_seconds = packing::BoundParameters{}.time_limit_s;
  bool stop_at_first_reject = false;
  bool no_timing = false;
  bool validate = false;
  int jobs = 0;
  std::string out = "-";
  std::string trace, regions, svg;
  std::string tray_state;
};

int run_pack(const PackOptions& o, io::Overwrite overwrite) {
  const auto t0 = std::chrono::steady_clock::now();
  io::check_outputs({{"--out", o.out},
                     {"--out's sidecar", sidecar_for(o.out)},
                     {"--trace", o.trace},
                     {"--trace's sidecar", sidecar_for(o.trace)},
                     {"--regions", o.regions},
                     {"--regions' sidecar", sidecar_for(o.regions)},
                     {"--svg", o.svg}}, overwrite);
  PackSweep sweep;
  if (!o.stream_file.empty()) {
    const auto [tl, tw] = parse_tray(o.tray);
    auto all = read_stream_csv_file(o.stream_file, tl, tw);
    if (!o.problems.empty()) {
      const std::vector<int> wanted = parse_ranges(o.problems, 1, Limits::kMaxProblems, "--problems");
      for (auto& s : all)
        if (std::binary_search(wanted.begin(), wanted.end(), s.problem)) sweep.streams.push_back(std::move(s));
      if (sweep.streams.empty()) throw std::invalid_argument("--problems selects no stream of " + o.stream_file);
    } else {
      sweep.streams = std::move(all);
    }
  } else {
    sweep.streams = br_streams(parse_classes(o.classes, "--class"), parse_ranges(o.problems.empty() ? "1-100" : o.problems, 1, 100, "--problems"),
                               o.order == "file" ? StreamOrder::file : StreamOrder::shuffled, o.stream_seed);
  }
  sweep.algorithms = naming("--algorithm", [&] { return parse_algorithms(o.algorithms); });
  sweep.splits = naming("--split", [&] { return parse_splits(o.splits); });
  if (o.margins.empty()) {
    naming("--jaw-mm", [&] { return parse_margin_values(o.jaw_mm, 0, 0); });
    naming("--clearance-mm", [&] { return parse_margin_values(0, o.clearance_mm, 0); });
    naming("--safety-mm", [&] { return parse_margin_values(0, 0, o.safety_mm); });
    sweep.margins = {parse_margin_values(o.jaw_mm, o.clearance_mm, o.safety_mm)};
  } else {
    sweep.margins = naming("--margins", [&] { return parse_margins(o.margins); });
  }
  const auto flag = [](const char* name, auto parse) {
    try {
      return parse();
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(fmt::format("{}: {}", name, e.what()));
    }
  };
  sweep.policies = flag("--policy", [&] { return parse_policies(o.policies); });
  sweep.free_jaw_axis = flag("--jaw-axis", [&] { return parse_jaw_axes(o.jaw_axes); });
  sweep.tie_seeds.clear();
  for (const int s : parse_ranges(o.tie_seeds, 0, 1'000'000, "--tie-seeds")) sweep.tie_seeds.push_back(static_cast<std::uint64_t>(s));
  if (!o.tray_state.empty()) {
    packing::Length tw = 0, th = 0;
    sweep.tray_state = read_tray_state(o.tray_state, &tw, &th, &sweep.tray_state_lines);
    sweep.tray_state_file = o.tray_state;
    for (const auto& s : sweep.streams)
      if (s.tray_length_um != tw || s.tray_width_um != th)
        throw io::InputError(o.tray_state, sweep.tray_state_lines.front(),
                             fmt::format("the tray state's tray is {} x {} mm, the stream's {} x {} mm",
                                         packing::format_mm(tw), packing::format_mm(th),
                                         packing::format_mm(s.tray_length_um), packing::format_mm(s.tray_width_um)));
  }
  sweep.reference = o.reference;
  sweep.knapsack_bound = o.knapsack_bound;
  sweep.bound.node_limit = o.bound_nodes;
  sweep.bound.time_limit_s = o.bound_seconds;
  sweep.stop_at_first_reject = o.stop_at_first_reject;
  sweep.timing = !o.no_timing;
  sweep.keep_layouts = !o.trace.empty() || !o.regions.empty() || !o.svg.empty();
  flag("--tie-seeds", [&] {
    check_tie_seeds(sweep);
    return 0;
  });
  sweep.jobs = o.jobs;
  sweep.validate = o.validate;

  const std::vector<PackRow> rows = run_pack_sweep(sweep);

  // Every output is complete in memory before any file is replaced.
  io::OutputSet outputs(overwrite);
  outputs.add(o.out, pack_csv(sweep, rows));
  std::string trace = packing::trace_header(), regions = packing::regions_header();
  const PackRow* first_layout = nullptr;
  for (const PackRow& r : rows) {
    if (!r.layout) continue;
    if (!first_layout) first_layout = &r;
    const auto& s = sweep.streams[r.stream];
    const packing::LayoutKey key{s.label, s.problem, s.stream_seed, r.algorithm, r.split, r.margins};
    if (!o.trace.empty()) packing::append_trace(trace, key, *r.layout);
    if (!o.regions.empty() && r.layout->has_free_regions) packing::append_regions(regions, key, *r.layout);
  }
  outputs.add(o.trace, std::move(trace));
  outputs.add(o.regions, std::move(regions));
  if (!o.svg.empty() && first_layout) {
    const auto& s = sweep.streams[first_layout->stream];
    outputs.add(o.svg, packing::layout_svg(*first_layout->layout,
                                           fmt::format("{} problem {} · {} ({}) · density {:.1f}%", s.label, s.problem,
                                                       first_layout->algorithm, first_layout->split,
                                                       100 * first_layout->density)));
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  for (const std::string* csv : {&o.out, &o.trace, &o.regions})
    if (!csv->empty()) add_sidecar(outputs, *csv, "pack", wall);
  outputs.commit();
  if (o.out != "-") std::cout << density_table(rows) << ratio_table(rows) << bound_table(rows) << tie_table(rows);
  if (o.validate) return report_validation(rows, std::cerr) ? 0 : 1;
  return 0;
}

}  // namespace

Runner add_pack(CLI::App& app) {
  auto o = std::make_shared<PackOptions>();
  app.description(
      "Pack item streams online into the tray with the paper's delivery planner (firstfit, bestfitVol,\n"
      "bestfitDist) or a classic baseline, with regrasp margins. One CSV row per (instance, algorithm,\n"
      "split, margin setting); lengths in millimetres, planning times in microseconds.\n"
      "Examples:\n"
      "  graspack pack --class BR1-BR7 --algorithm all --margins none,gripper --out results/pack.csv\n"
      "  graspack pack --class BR3 --problems 1 --algorithm bestfitDist --trace t.csv --svg layout.svg\n"
      "  graspack pack --class BR1-BR7 --problems 1-10 --margins gripper --policy paper,shared,jaws --validate\n"
      "  graspack pack --class BR3 --problems 1 --trace t.csv --out a.csv && graspack pack --class BR4 --problems 1 --tray-state t.csv --out b.csv\n"
      "  graspack pack --stream instances/streams/BR1.csv --jaw-mm 8 --clearance-mm 2");
  auto* cls = app.add_option("--class", o->classes, "Bischoff-Ratcliff classes to generate streams for: BR1-BR7, BR3 or BR1,BR5");
  auto* stream = app.add_option("--stream", o->stream_file, "Stream CSV to pack instead (graspack generate --stream)")
                     ->check(CLI::ExistingFile);
  cls->excludes(stream);
  stream->excludes(cls);
  app.add_option("--problems", o->problems, "Problems to pack, as a range list like 1-100 or 1-5,7 (default: all)");
  auto* seed = app.add_option("--stream-seed", o->stream_seed, "Arrival-order seed for --class streams")->check(seed_check())->capture_default_str();
  auto* order = app.add_option("--order", o->order, "Arrival order for --class streams: shuffled or file")
                    ->check(CLI::IsMember({"shuffled", "file"}))
                    ->capture_default_str();
  auto* tray = app.add_option("--tray", o->tray,
                              "Tray size LxW in mm (decimals allowed) for --stream files; --class streams use their "
                              "container floor, so the two are refused together")
                   ->capture_default_str();
  tray->excludes(cls);
  seed->excludes(stream);
  order->excludes(stream);
  app.add_option("--algorithm", o->algorithms,
                 "Comma list of algorithms, or all, paper (the three objectives), baselines. Names: " +
                     packing::algorithm_names())
      ->capture_default_str();
  app.add_option("--split", o->splits,
                 "Free-region split rule(s) for the paper's objectives: maximal (split every overlapped region "
                 "into maximal rectangles) and/or guillotine (disjoint regions)")
      ->capture_default_str();
  auto* jaw = app.add_option("--jaw-mm", o->jaw_mm, "Jaw thickness added on each jaw side (mm)")->capture_default_str();
  auto* clear = app.add_option("--clearance-mm", o->clearance_mm, "Clearance added on each jaw side (mm)")->capture_default_str();
  auto* safety = app.add_option("--safety-mm", o->safety_mm, "Uniform safety margin on all four sides (mm)")->capture_default_str();
  auto* margins = app.add_option("--margins", o->margins,
                                 "Comma list of margin settings instead of the three flags above (refused together "
                                 "with them): none, gripper (the default gripper: jaw 8 mm + clearance 2 mm), or "
                                 "JAW/CLEARANCE/SAFETY in mm, e.g. 8/2/1");
  for (auto* f : {jaw, clear, safety}) margins->excludes(f);
  app.add_option("--policy", o->policies,
                 "Comma list of margin policies: paper (enlarged boxes disjoint, the reproduction), shared (items "
                 "the safety margin apart, jaw zones free of other items but free to overlap other zones), jaws "
                 "(like shared, zones only jaw length + 2 x clearance long, centred on the side), jaws_outer (like "
                 "jaws, each zone at its side's end nearer the tray wall the side runs toward: denser, the regrasp "
                 "off the side's middle). All but paper need the paper's objectives with the maximal split")
      ->capture_default_str();
  app.add_option("--jaw-axis", o->jaw_axes,
                 "Comma list: fixed (the jaws close across the shorter side) and/or free (per placement, either pair "
                 "of sides that fits the 110 mm opening with clearance; paper's objectives only)")
      ->capture_default_str();
  app.add_option("--tie-seeds", o->tie_seeds,
                 "Exact ties: 0 keeps each algorithm's list order (as published); a range list like 0-10 packs every "
                 "stream once per seed, ties then taken in a seeded order, and the summary shows how far each class "
                 "mean moves (column tie_seed; one seed only with --trace, --regions, --svg)")
      ->capture_default_str();
  app.add_flag("--reference", o->reference,
               "Add the offline reference rows: offline_maxrects (stream sorted by decreasing area, best MaxRects "
               "rule), offline_global (global best fit: each step the best item, region and rotation over all "
               "remaining items, best of the MaxRects rules, bestfitVol and bestfitDist), area_bound "
               "(min(1, item area / tray area)) and lp_bound (with margins tighter: the LP relaxation of the knapsack "
               "of footprint area whose enlarged boxes fit the tray's area)");
  app.add_flag("--knapsack-bound", o->knapsack_bound,
               "Add a knapsack_bound row per stream (no margins, or the paper's policy with a fixed jaw axis): an "
               "upper bound on any layout's density, the bar relaxation of the 2D knapsack solved as an integer "
               "program with GLPK (both strip directions, one program); columns bound_lp (its LP relaxation), "
               "bound_status (optimal: a layout reaches it; bound: solved; time-out: node or time limit hit, the "
               "value still a bound), bound_nodes. Up to a few seconds per stream on the large classes");
  app.add_option("--bound-nodes", o->bound_nodes,
                 "Most branch-and-bound nodes per knapsack bound (fewer on large programs: 100,000 / columns); a "
                 "deterministic limit")
      ->check(CLI::Range(1, 1'000'000))
      ->capture_default_str();
  app.add_option("--bound-seconds", o->bound_seconds,
                 "Wall-clock safety limit per knapsack bound, seconds (a hit makes the row depend on the machine)")
      ->check(finite_in(0.001, 86'400.0))
      ->capture_default_str();
  app.add_flag("--stop-at-first-reject", o->stop_at_first_reject,
               "End each stream at the first item that fits nowhere (default: reject it and go on)");
  app.add_flag("--no-timing", o->no_timing, "Leave the timing columns empty (byte-identical CSV across runs)");
  app.add_flag("--validate", o->validate,
               "Check every layout exactly with CGAL (inside tray, no overlaps, jaw zones free, free regions "
               "exact) and add the columns valid, exact_density (p/q), violations; exit 1 if any fails");
  app.add_option("--jobs", o->jobs, "Threads (0: all cores); results do not depend on it")
      ->check(CLI::Range(0, 1024))
      ->capture_default_str();
  app.add_option("--out", o->out, "CSV output file; - is standard output")->capture_default_str();
  app.add_option("--trace", o->trace, "Write one row per placement of every layout to this CSV");
  app.add_option("--regions", o->regions, "Write the final free regions of every layout to this CSV");
  app.add_option("--svg", o->svg, "Draw the first layout (free regions numbered in list order) as SVG");
  app.add_option("--tray-state", o->tray_state,
                 "Start every stream from a partly filled tray: the --trace CSV of one earlier layout (its footprints "
                 "and jaw axes; zones from this run's margins and policy). The paper's objectives (maximal split) and "
                 "MaxRects only; --validate then checks the old items too")
      ->check(CLI::ExistingFile);
  app.callback([cls, stream] {
    if (cls->count() == 0 && stream->count() == 0) throw CLI::RequiredError("--class or --stream");
  });
  return [o](const Context& ctx) { return run_pack(*o, ctx.overwrite); };
}

}  // namespace graspack::app
