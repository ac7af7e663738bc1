// The pack kind's keys, its outputs and its reader (an experiment file's [instances] and [pack]).
#include "graspack/runner/options.hpp"
#include "graspack/instances/br_generator.hpp"
#include "sweep_reader.hpp"
#include "graspack/experiment/pack_sweep.hpp"
#include "graspack/analysis/compare.hpp"
#include "graspack/core/prng.hpp"

#include <fmt/format.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <map>
#include <numeric>
#include <sstream>

#include "graspack/io/csv.hpp"
#include "graspack/io/text.hpp"
#include "graspack/io/error.hpp"
#include "graspack/io/units.hpp"
#include "graspack/packing/layout_io.hpp"
#include "graspack/validation/packing_adapter.hpp"

namespace graspack::experiment {
using namespace graspack::runner;  // the kinds run on the runner

using packing::Length;

// The [pack] section of an experiment file.
std::vector<io::OutputSpec> sweep_outputs(const PackSweep& s, const std::string& out) {
  std::vector<io::OutputSpec> o = {{"rows", out}};
  if (s.trace || !s.trace_path.empty()) o.push_back({"trace", s.trace_path.empty() ? role_path(out, "trace") : s.trace_path});
  if (s.trace || !s.regions_path.empty()) o.push_back({"regions", s.regions_path.empty() ? role_path(out, "regions") : s.regions_path});
  if (!s.svg_path.empty()) o.push_back({"drawing", s.svg_path});
  return o;
}

const std::vector<Key>& sweep_keys(std::type_identity<PackSweep>) {
  using T = KeyType;
  static const std::vector<Key> keys = {
      {"", "output", "--out", T::path, "", "", "CSV output; on the command line - is standard output", "", "-"},
      {"instances", "classes", "--class", T::list, "", "", "Bischoff-Ratcliff classes to generate streams for: BR1-BR7, BR3 or BR1,BR5",
       "--stream --tray"},
      {"instances", "stream", "--stream", T::path, "", "", "A stream CSV of one's own to pack instead (graspack generate --stream)",
       "--class --stream-seed --order"},
      {"instances", "tray", "--tray", T::text, "mm", "587x233", "Tray LxW (decimals allowed) of a stream file; generated classes use "
       "their container floor", "--class"},
      {"instances", "problems", "--problems", T::ranges, "", "1-100", "Problems to pack, a range list like 1-100 or 1-5,7 (a stream "
       "file: all of its problems)"},
      {"instances", "stream_seeds", "--stream-seed,--stream-seeds", T::integers, "", "1", "Arrival-order seeds of generated classes; "
       "each multiplies the streams (at most 100)", "--stream"},
      {"instances", "order", "--order", T::text, "", "shuffled", "Arrival order of generated classes: shuffled or file", "--stream"},
      {"instances", "tray_state", "--tray-state", T::path, "", "", "Start every stream from a partly filled tray: the trace CSV of one "
       "earlier layout (its footprints and jaw axes; zones from this run's margins and policy). The paper's objectives (maximal "
       "split) and MaxRects only; validate then checks the old items too"},
      {"pack", "algorithms", "--algorithm", T::list, "", "bestfitDist", "Algorithms, or all (every registered one), paper (the three "
       "objectives), baselines; their names: graspack list algorithms"},
      {"pack", "splits", "--split", T::list, "", "maximal", "Free-region split rules of the paper's objectives: maximal (every "
       "overlapped region split into maximal rectangles) and/or guillotine (disjoint regions)"},
      {"pack", "margins", "--margins", T::list, "", "none", "Margin settings: none, gripper (jaw 8 mm + clearance 2 mm), or "
       "JAW/CLEARANCE/SAFETY in mm, e.g. 8/2/1", "--jaw-mm --clearance-mm --safety-mm"},
      {"pack", "jaw_mm", "--jaw-mm", T::number, "mm", "0", "One margin setting instead of 'margins': jaw thickness added on each "
       "jaw side", "--margins"},
      {"pack", "clearance_mm", "--clearance-mm", T::number, "mm", "0", "With jaw_mm: clearance added on each jaw side", "--margins"},
      {"pack", "safety_mm", "--safety-mm", T::number, "mm", "0", "With jaw_mm: uniform safety margin on all four sides", "--margins"},
      {"pack", "policies", "--policy", T::list, "", "paper", "Margin policies: paper (enlarged boxes disjoint), shared (items the "
       "safety margin apart, jaw zones free of other items but free to overlap other zones), jaws (zones jaw length + 2 x "
       "clearance long, mid-side), jaws_outer (such zones at the side's end nearer a wall). All but paper need the paper's "
       "objectives with the maximal split"},
      {"pack", "jaw_axes", "--jaw-axis", T::list, "", "fixed", "fixed (the jaws close across the shorter side) and/or free (per "
       "placement, either pair of sides that fits the gripper's opening with clearance; the paper's objectives only)"},
      {"pack", "tie_seeds", "--tie-seeds", T::integers, "", "0", "Exact ties: 0 keeps each algorithm's list order; more seeds pack "
       "every stream once per seed with ties in a seeded order and add the tie-sensitivity table (one seed with a trace)"},
      {"pack", "lookahead", "--lookahead", T::integers, "", "1", "Windows K: each step places one of the next K arrivals, where "
       "the planner's objective scores it best (1: online, the paper's; at most 64). Beyond 1 the rows gain lookahead and "
       "lookahead_rule; the paper's objectives and registered ones only"},
      {"pack", "buffers", "--buffer", T::integers, "", "", "Staging areas B: the robot may set up to B arrivals aside and place "
       "them later, which gives exactly the choices of a window of B + 1 (the rows say lookahead = B + 1); 1..63",
       "--lookahead"},
      {"pack", "lookahead_rules", "--lookahead-rule", T::list, "", "greedy", "How a window chooses: greedy (the best (item, "
       "place) now) and/or rollout (the first step of the greedy completion, the window's rest and the last 32 arrivals replayed, that places the most area)"},
      {"pack", "reference", "--reference", T::boolean, "", "false", "Add the offline reference rows: offline_maxrects, "
       "offline_global (global best fit), area_bound and lp_bound; under the other margin policies and a free jaw axis "
       "offline_global (the paper's planner with the whole stream visible) and lp_bound (the zone bound); on streams of up "
       "to 8 items also exact, the optimum solved (exact_bound when the search stops at its node limit)"},
      {"pack", "knapsack_bound", "--knapsack-bound", T::boolean, "", "false", "Add a knapsack_bound row per stream (no margins or "
       "the paper's policy with a fixed jaw axis): an upper bound on any layout's density (GLPK), with bound_lp, bound_status "
       "and bound_nodes"},
      {"pack", "bound_nodes", "--bound-nodes", T::integer, "", "500", "Most branch-and-bound nodes per knapsack bound (a "
       "deterministic limit; fewer on large programs: 100,000 / columns)"},
      {"pack", "bound_seconds", "--bound-seconds", T::number, "s", "10", "Wall-clock safety limit per knapsack bound (a hit makes "
       "the row depend on the machine)"},
      {"pack", "stop_at_first_reject", "--stop-at-first-reject", T::boolean, "", "false", "End each stream at the first item that "
       "fits nowhere (default: reject it and go on)"},
      {"pack", "timing", "--no-timing", T::boolean, "", "false", "Fill the timing columns (plan_us_mean, plan_us_max); off gives "
       "byte-identical CSVs. On by default on the command line", "", "true"},
      {"pack", "validate", "--validate", T::boolean, "", "false", "Check every layout exactly with CGAL and add the columns valid, "
       "exact_density, violations; exit 1 if any fails"},
      {"pack", "trace", "--trace", T::path, "", "", "Also write one row per placement of every layout to this CSV (in a file, true: "
       "OUT_trace.csv and OUT_regions.csv)"},
      {"pack", "regions", "--regions", T::path, "", "", "Also write the final free regions of every layout to this CSV"},
      {"pack", "svg", "--svg", T::path, "", "", "Draw the first layout (free regions numbered in list order) as SVG"},
      {"pack", "jobs", "--jobs", T::integer, "", "0", "Threads (0: all cores); results do not depend on it"},
  };
  return keys;
}

namespace {

// margins, or one setting from jaw_mm, clearance_mm and safety_mm.
std::vector<packing::Margins> read_margins(const TomlReader& r, const toml::table& pk) {
  const bool single = pk.get("jaw_mm") || pk.get("clearance_mm") || pk.get("safety_mm");
  if (single && pk.get("margins"))
    r.fail(pk.get("margins"), "give 'margins' or 'jaw_mm', 'clearance_mm' and 'safety_mm', not both");
  if (!single) return r.at(pk, "margins", [&] { return parse_margins(r.list(pk, "margins", "none")); });
  std::array<double, 3> v{};
  const char* names[] = {"jaw_mm", "clearance_mm", "safety_mm"};
  for (std::size_t i = 0; i < 3; ++i) v[i] = r.number(pk, names[i], 0, 0, 1000);
  return {parse_margin_values(v[0], v[1], v[2])};
}

// trace (a path; in a file also true: OUT_trace.csv and OUT_regions.csv), regions, svg.
void read_outputs(const TomlReader& r, const toml::table& pk, const SweepReader& in, PackSweep& pack) {
  if (const toml::node* n = pk.get("trace"); n && n->is_boolean()) {
    pack.trace = n->as_boolean()->get();
  } else if (n) {
    pack.trace_path = r.str(pk, "trace");
    if (pack.trace_path.empty()) r.fail(n, "'trace' must be true, false or a CSV path");
  }
  pack.regions_path = r.str(pk, "regions", "");
  pack.svg_path = r.str(pk, "svg", "");
  (void)in;
}

// The partly filled tray every stream starts from (its trace CSV).
void read_state(const TomlReader& r, const toml::table& inst, const SweepReader& in, PackSweep& pack) {
  pack.tray_state_file = in.beside(r.str(inst, "tray_state"));
  packing::Length tw = 0, th = 0;
  pack.tray_state = read_tray_state(pack.tray_state_file, &tw, &th, &pack.tray_state_lines);
  pack.tray_state_size = {tw, th};
}

// The tray state's tray must be every stream's.
void check_state_tray(const PackSweep& pack) {
  const auto [tw, th] = pack.tray_state_size;
  for (const auto& s : pack.streams)
    if (!pack.tray_state.empty() && (s.tray_length_um != tw || s.tray_width_um != th))
      throw io::InputError(pack.tray_state_file, pack.tray_state_lines.front(),
                           fmt::format("the tray state's tray is {} x {} mm, the stream's {} x {} mm", packing::format_mm(tw),
                                       packing::format_mm(th), packing::format_mm(s.tray_length_um),
                                       packing::format_mm(s.tray_width_um)));
}

PackSweep read_pack(const SweepReader& in);

// lookahead: window sizes 1..Lookahead::kMaxWindow, each once; or buffers:
// staging areas of B = 1..kMaxWindow - 1 slots, each the window B + 1 (the
// robot holds B set aside and the arrival, and places one of them).
std::vector<std::size_t> read_lookaheads(const TomlReader& r, const toml::table& pk) {
  const toml::node* window = pk.get("lookahead");
  const toml::node* buffer = pk.get("buffers");
  if (window && buffer) r.fail(buffer, "'buffers' B is the window B + 1: give 'buffers' or 'lookahead', not both");
  if (!window && !buffer) return {1};
  const bool slots = buffer != nullptr;
  const toml::node* n = slots ? buffer : window;
  const std::string key = slots ? "buffers" : "lookahead";
  const std::size_t to_window = slots ? 1 : 0;  // B set aside plus the arrival
  const auto most = static_cast<std::int64_t>(packing::Lookahead::kMaxWindow - to_window);
  const std::string what = slots ? "staging areas" : "window sizes";
  if (!n->is_array() || n->as_array()->empty()) r.fail(n, fmt::format("'{}' must be a non-empty array of {} {}..{}", key, what, 1, most));
  std::vector<std::size_t> out;
  for (const auto& e : *n->as_array()) {
    if (!e.is_integer() || e.as_integer()->get() < 1 || e.as_integer()->get() > most)
      r.fail(&e, fmt::format("'{}' values must be whole numbers of items in 1..{}{}", key, most, slots ? "" : " (1: online)"));
    const auto k = static_cast<std::size_t>(e.as_integer()->get());
    if (std::find(out.begin(), out.end(), k + to_window) != out.end()) r.fail(&e, fmt::format("'{}' lists {} twice", key, k));
    out.push_back(k + to_window);
  }
  return out;
}

// lookahead_rules: greedy and/or rollout, each once.
std::vector<packing::LookaheadRule> read_lookahead_rules(const TomlReader& r, const toml::table& pk) {
  std::vector<packing::LookaheadRule> out;
  for (const std::string& name : parse_name_list(r.list(pk, "lookahead_rules", "greedy"))) {
    const auto rule = name == "greedy" ? packing::LookaheadRule::greedy : packing::LookaheadRule::rollout;
    if (name != "greedy" && name != "rollout")
      r.fail(pk.get("lookahead_rules"), fmt::format("'lookahead_rules': unknown rule '{}' (greedy, rollout)", name));
    if (std::find(out.begin(), out.end(), rule) != out.end())
      r.fail(pk.get("lookahead_rules"), fmt::format("'lookahead_rules' lists {} twice", name));
    out.push_back(rule);
  }
  return out;
}

}  // namespace

PackSweep read_sweep(std::type_identity<PackSweep>, const SweepReader& in) {
  PackSweep pack = read_pack(in);
  check_state_tray(pack);
  return pack;
}

namespace {
PackSweep read_pack(const SweepReader& in) {
  const TomlReader& r = in.r;
  const toml::table& root = in.root;
  PackSweep pack;
  const toml::table& inst = r.table(root, "instances");
  r.only_keys(inst, sweep_keys(std::type_identity<PackSweep>{}), "instances");
  // Either generated Bischoff-Ratcliff streams or the user's own stream file
  // (a path relative to the experiment file's folder, or absolute).
  const bool from_file = inst.get("stream") != nullptr;
  if (from_file) {
    for (const char* k : {"classes", "stream_seeds", "order"})
      if (inst.get(k)) r.fail(inst.get(k), fmt::format("'{}' applies to generated classes, not to a 'stream' file", k));
  } else if (inst.get("tray")) {
    r.fail(inst.get("tray"), "'tray' applies to a 'stream' file; generated classes use their container floor");
  }
  const auto classes = from_file ? std::vector<int>{} : r.at(inst, "classes", [&] { return parse_classes(r.list(inst, "classes")); });
  const std::string problem_list = r.str(inst, "problems", from_file ? "" : "1-100");
  const auto problems = problem_list.empty() ? std::vector<int>{}
                                             : r.at(inst, "problems", [&] { return parse_ranges(problem_list, 1, from_file ? 100000 : 100); });
  const std::string order = r.str(inst, "order", "shuffled");
  if (order != "shuffled" && order != "file") r.fail(inst.get("order"), "'order' must be shuffled or file");
  const std::vector<std::uint64_t> seeds = r.seeds(inst, "stream_seeds");
  for (int c : classes) in.x.classes.push_back(instances::BrClass::name(c));

  const toml::table& pk = r.table(root, "pack");
  r.only_keys(pk, sweep_keys(std::type_identity<PackSweep>{}), "pack");
  pack.algorithms = r.at(pk, "algorithms", [&] { return parse_algorithms(r.list(pk, "algorithms", "bestfitDist")); });
  pack.splits = r.at(pk, "splits", [&] { return parse_splits(r.list(pk, "splits", "maximal")); });
  pack.margins = read_margins(r, pk);
  pack.policies = r.at(pk, "policies", [&] { return parse_policies(r.list(pk, "policies", "paper")); });
  pack.free_jaw_axis = r.at(pk, "jaw_axes", [&] { return parse_jaw_axes(r.list(pk, "jaw_axes", "fixed")); });
  if (pk.get("tie_seeds")) pack.tie_seeds = r.seeds(pk, "tie_seeds");
  pack.lookaheads = read_lookaheads(r, pk);
  pack.lookahead_rules = read_lookahead_rules(r, pk);
  pack.reference = r.boolean(pk, "reference", false);
  pack.knapsack_bound = r.boolean(pk, "knapsack_bound", false);
  pack.bound.node_limit = static_cast<int>(r.integer(pk, "bound_nodes", pack.bound.node_limit, 1, 1'000'000));
  pack.bound.time_limit_s = r.number(pk, "bound_seconds", pack.bound.time_limit_s, 0.001, 86'400);
  pack.stop_at_first_reject = r.boolean(pk, "stop_at_first_reject", false);
  pack.timing = r.boolean(pk, "timing", false);
  pack.validate = r.boolean(pk, "validate", false);
  read_outputs(r, pk, in, pack);
  if (pk.get("tie_seeds")) r.at(pk, "tie_seeds", [&] { check_tie_seeds(pack); });
  pack.jobs = static_cast<int>(r.integer(pk, "jobs", 0, 0, 1024));
  const std::size_t variants = pack.margins.size() * pack.policies.size() * pack.free_jaw_axis.size() *
                               (pack.algorithms.size() * pack.splits.size() * pack.tie_seeds.size() * pack.lookaheads.size() *
                                    pack.lookahead_rules.size() + (pack.reference ? 4 : 0) +
                                (pack.knapsack_bound ? 1 : 0));
  if (!from_file) in.check_cells(&pk, classes.size() * problems.size() * seeds.size() * variants);
  if (!in.make_streams) return pack;
  if (inst.get("tray_state")) read_state(r, inst, in, pack);
  if (from_file) {
    const std::string resolved = in.beside(r.str(inst, "stream"));
    const auto [tl, tw] = r.at(inst, "tray", [&] { return parse_tray(r.str(inst, "tray", "587x233"), "tray"); });
    auto all = instances::read_stream_csv_file(resolved, tl, tw);
    for (auto& s : all)
      if (problems.empty() || std::binary_search(problems.begin(), problems.end(), s.problem)) pack.streams.push_back(std::move(s));
    if (pack.streams.empty()) r.fail(inst.get("problems"), "'problems' selects no stream of " + resolved);
    in.check_cells(&pk, pack.streams.size() * variants);
    for (const auto& s : pack.streams)
      if (std::find(in.x.classes.begin(), in.x.classes.end(), s.label) == in.x.classes.end()) in.x.classes.push_back(s.label);
    return pack;
  }
  for (std::uint64_t seed : seeds) {
    auto s = br_streams(classes, problems, order == "file" ? instances::StreamOrder::file : instances::StreamOrder::shuffled, seed);
    pack.streams.insert(pack.streams.end(), s.begin(), s.end());
  }
  return pack;
}

}  // namespace

std::string_view sweep_help(std::type_identity<PackSweep>) {
  return
      "Pack item streams online into the tray with the paper's delivery planner (firstfit, bestfitVol,\n"
      "bestfitDist) or a classic baseline, with regrasp margins. One CSV row per (instance, algorithm,\n"
      "split, margin setting); lengths in millimetres, planning times in microseconds.\n"
      "Every flag is a key of an experiment file's [instances] or [pack] (graspack list keys).\n"
      "Examples:\n"
      "  graspack pack --class BR1-BR7 --algorithm all --margins none,gripper --out results/pack.csv\n"
      "  graspack pack --class BR3 --problems 1 --algorithm bestfitDist --trace t.csv --svg layout.svg\n"
      "  graspack pack --class BR1-BR7 --problems 1-10 --margins gripper --policy paper,shared,jaws --validate\n"
      "  graspack pack --class BR3 --problems 1 --trace t.csv --out a.csv && graspack pack --class BR4 --problems 1 --tray-state t.csv --out b.csv\n"
      "  graspack pack --stream instances/streams/BR1.csv --jaw-mm 8 --clearance-mm 2";
}

}  // namespace graspack::experiment
