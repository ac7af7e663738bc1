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
#include "graspack/packing/exact_layout.hpp"
#include "graspack/packing/zone_bound.hpp"
#include "graspack/validation/packing_adapter.hpp"

namespace graspack::experiment {
using namespace graspack::runner;  // the kinds run on the runner
using namespace graspack::analysis;

using packing::Algorithm;
using packing::Length;

std::vector<packing::ItemBox> item_boxes(const instances::ItemStream& s) {
  std::vector<packing::ItemBox> boxes;
  boxes.reserve(s.items.size());
  for (const auto& it : s.items) boxes.push_back({it.length_um, it.width_um});
  return boxes;
}

std::vector<packing::TrayItem> read_tray_state(const std::string& path, packing::Length* tray_w, packing::Length* tray_h,
                                               std::vector<long>* lines) {
  const auto layouts = packing::read_layouts(path, "");
  if (layouts.size() != 1)
    throw io::InputError(path, layouts[1].first_line,
                         fmt::format("holds {} layouts; a tray state is the trace of one", layouts.size()));
  *tray_w = layouts[0].tray_w;
  *tray_h = layouts[0].tray_h;
  std::vector<packing::TrayItem> out;
  for (const auto& row : layouts[0].rows) {
    out.push_back({row.placement.item, row.placement.jaw_axis});
    lines->push_back(layouts[0].first_line + static_cast<long>(lines->size()));  // rows of a layout are contiguous
  }
  return out;
}

void check_items_fit_tray(const std::vector<instances::ItemStream>& streams) {
  for (const auto& s : streams) {
    const auto big = std::max(s.tray_length_um, s.tray_width_um), small = std::min(s.tray_length_um, s.tray_width_um);
    for (const auto& it : s.items)
      if (it.length_um > big || it.width_um > small)
        throw io::InputError(s.source, it.line,
                             fmt::format("stream {} problem {} item {}: {} x {} mm does not fit the {} x {} mm tray "
                                         "in either orientation",
                                         s.label, s.problem, it.seq, io::format_um_as_mm(it.length_um),
                                         io::format_um_as_mm(it.width_um), io::format_um_as_mm(s.tray_length_um),
                                         io::format_um_as_mm(s.tray_width_um)));
  }
}

namespace {

struct Cell {
  std::size_t stream;
  packing::Margins margins;
  enum Kind { online, offline, global, bound, lp_bound, knapsack, exact } kind;
  Algorithm algorithm;
  packing::SplitRule split;
  std::uint64_t tie_seed = 0;
  std::size_t lookahead = 1;
  packing::LookaheadRule rule = packing::LookaheadRule::greedy;
};

PackRow from_layout(const Cell& c, std::string algorithm, std::string split, packing::Layout&& l, bool keep,
                    bool validate, bool lookahead_columns = false) {
  PackRow r;
  if (validate) {
    const validation::Report rep = validation::validate(validation::from_layout(l));
    r.valid = rep.valid();
    r.exact_density = rep.density_exact;
    r.violations = rep.violations.size();
    if (!rep.valid()) r.first_violation = rep.violations.front().message;
  }
  r.stream = c.stream;
  r.algorithm = std::move(algorithm);
  r.split = std::move(split);
  r.margins = c.margins;
  if (c.kind == Cell::online) r.tie_seed = c.tie_seed;
  if (c.kind == Cell::online && lookahead_columns) r.lookahead = c.lookahead, r.lookahead_rule = packing::name(c.rule);
  r.items = l.offered;
  r.placed = l.placed();
  r.rejected = l.offered - *r.placed;
  r.free_regions_max = l.free_regions_max;
  r.density = l.density();
  r.enlarged_density = l.enlarged_density();
  if (!l.plan_us.empty()) {
    r.plan_us_mean = std::accumulate(l.plan_us.begin(), l.plan_us.end(), 0.0) / static_cast<double>(l.plan_us.size());
    r.plan_us_max = *std::max_element(l.plan_us.begin(), l.plan_us.end());
  }
  if (keep) r.layout = std::move(l);
  return r;
}

PackRow compute_cell(const PackSweep& sweep, const Cell& c);

/// The algorithm column of a cell's row.
std::string algorithm_of(const Cell& c) {
  switch (c.kind) {
    case Cell::online: return std::string(packing::name(c.algorithm));
    case Cell::offline: return "offline_maxrects";
    case Cell::global: return "offline_global";
    case Cell::bound: return "area_bound";
    case Cell::lp_bound: return "lp_bound";
    case Cell::knapsack: return "knapsack_bound";
    case Cell::exact: return "exact";
  }
  throw std::logic_error("unknown cell kind");
}

PackRow run_cell(const PackSweep& sweep, const Cell& c) {
  PackRow r = compute_cell(sweep, c);
  const auto& s = sweep.streams[c.stream];
  r.label = s.label;
  r.problem = s.problem;
  r.stream_seed = s.stream_seed;
  return r;
}

/// A reference row that is a number, not a layout.
PackRow number_row(const Cell& c, std::size_t items) {
  PackRow r;
  r.stream = c.stream;
  r.algorithm = algorithm_of(c);
  r.split = "none";
  r.margins = c.margins;
  r.items = items;
  return r;
}

PackRow compute_cell(const PackSweep& sweep, const Cell& c) {
  const auto& s = sweep.streams[c.stream];
  const Length tw = s.tray_length_um, th = s.tray_width_um;
  const std::vector<packing::ItemBox> boxes = item_boxes(s);
  switch (c.kind) {
    case Cell::online: {
      packing::PackParameters p;
      p.algorithm = c.algorithm;
      p.split = c.split;
      p.margins = c.margins;
      p.stop_at_first_reject = sweep.stop_at_first_reject;
      p.tie_seed = c.tie_seed;
      packing::Layout l = c.lookahead == 1 ? packing::pack_stream(tw, th, boxes, p, sweep.timing, sweep.tray_state)
                                           : packing::pack_lookahead(tw, th, boxes, p, {c.lookahead, c.rule}, sweep.timing,
                                                                     sweep.tray_state);
      return from_layout(c, std::string(packing::name(c.algorithm)), std::string(packing::split_label(c.algorithm, c.split)),
                         std::move(l), sweep.layouts_wanted(), sweep.validate, sweep.lookahead_columns());
    }
    case Cell::offline:
      return from_layout(c, algorithm_of(c), "maximal", packing::pack_offline_reference(tw, th, boxes, c.margins),
                         sweep.layouts_wanted(), sweep.validate);
    case Cell::global: {
      const bool plain = c.margins.policy == packing::MarginPolicy::paper && !c.margins.free_jaw_axis;
      return from_layout(c, algorithm_of(c), "maximal",
                         plain ? packing::pack_global_best_fit(tw, th, boxes, c.margins)
                               : packing::pack_global_greedy(tw, th, boxes, c.margins),
                         sweep.layouts_wanted(), sweep.validate);
    }
    case Cell::exact: {
      packing::ExactLayout e = packing::solve_exact_layout(tw, th, boxes, c.margins);
      if (e.optimal) return from_layout(c, algorithm_of(c), "none", std::move(e.layout), sweep.layouts_wanted(), sweep.validate);
      PackRow r = number_row(c, boxes.size());  // stopped: what it ruled out still bounds the optimum
      r.algorithm = "exact_bound";
      r.density = e.bound;
      return r;
    }
    case Cell::bound:
    case Cell::lp_bound:
    case Cell::knapsack: {  // a number, not a layout
      PackRow r = number_row(c, boxes.size());
      if (c.kind == Cell::knapsack) {
        const packing::KnapsackBound b = packing::knapsack_bound(tw, th, boxes, c.margins, sweep.bound);
        r.density = b.density;
        r.bound_lp = b.lp_density;
        r.bound_status = packing::name(b.status);
        r.bound_nodes = b.nodes;
      } else if (c.kind == Cell::lp_bound) {
        r.density = packing::zone_lp_bound(tw, th, boxes, c.margins);  // margin_lp_bound under the paper's policy
      } else {
        double area = 0;
        for (const auto& b : boxes) area += static_cast<double>(b.length) * static_cast<double>(b.width);
        r.density = std::min(1.0, area / (static_cast<double>(tw) * static_cast<double>(th)));
      }
      return r;
    }
  }
  throw std::logic_error("unknown cell kind");
}

}  // namespace

namespace {
std::vector<Cell> enumerate_cells(const PackSweep& sweep) {
  std::vector<Cell> cells;
  for (std::size_t s = 0; s < sweep.streams.size(); ++s)
    for (const auto& margins : sweep.margins)
      for (const auto policy : sweep.policies)
        for (const bool free_axis : sweep.free_jaw_axis) {
          packing::Margins m = margins;
          m.policy = policy;
          m.free_jaw_axis = free_axis;
          const bool plain = policy == packing::MarginPolicy::paper && !free_axis;
          if (!plain && margins.empty()) continue;  // without margins every policy packs the same
          for (Algorithm a : sweep.algorithms) {
            if (!plain && !a.info().takes_policies) continue;  // the policies need the paper's objectives
            for (const std::uint64_t tie : sweep.tie_seeds)
              for (const std::size_t k : sweep.lookaheads)
                for (const packing::LookaheadRule rule : sweep.lookahead_rules) {
                  if (a.info().takes_split_rule) {
                    for (auto split : sweep.splits)
                      if (plain || split == packing::SplitRule::maximal)
                        cells.push_back({s, m, Cell::online, a, split, tie, k, rule});
                  } else {
                    cells.push_back({s, m, Cell::online, a, packing::SplitRule::maximal, tie, k, rule});
                  }
                }
          }
          // Streams small enough to solve exactly also get their optimum.
          if (sweep.reference && sweep.streams[s].items.size() <= packing::kExactMaxItems)
            cells.push_back({s, m, Cell::exact, Algorithm(), packing::SplitRule::maximal});
          if (sweep.reference && plain) {
            cells.push_back({s, m, Cell::offline, Algorithm(), packing::SplitRule::maximal});
            cells.push_back({s, m, Cell::global, Algorithm(), packing::SplitRule::maximal});
            cells.push_back({s, m, Cell::bound, Algorithm(), packing::SplitRule::maximal});
            cells.push_back({s, m, Cell::lp_bound, Algorithm(), packing::SplitRule::maximal});
          } else if (sweep.reference) {  // the other policies: global best fit in the paper's planner, the zone bound
            cells.push_back({s, m, Cell::global, Algorithm(), packing::SplitRule::maximal});
            cells.push_back({s, m, Cell::lp_bound, Algorithm(), packing::SplitRule::maximal});
          }
          if (sweep.knapsack_bound && plain) cells.push_back({s, m, Cell::knapsack, Algorithm(), packing::SplitRule::maximal});
        }
  return cells;
}
}  // namespace

/// Trace rows are keyed by stream, algorithm and margins: layouts of two tie
/// seeds, or of two lookahead windows or rules, would share keys.
void check_tie_seeds(const PackSweep& sweep) {
  if (sweep.layouts_wanted() && sweep.tie_seeds.size() > 1)
    throw std::invalid_argument("a trace, regions or drawing holds the layouts of one tie seed; run one tie seed per trace");
  if (sweep.layouts_wanted() && sweep.lookaheads.size() * sweep.lookahead_rules.size() > 1)
    throw std::invalid_argument("lookahead: a trace, regions or drawing holds the layouts of one window and rule; run one per trace");
  std::vector<std::uint64_t> sorted = sweep.tie_seeds;
  std::sort(sorted.begin(), sorted.end());
  if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end())
    throw std::invalid_argument("a tie seed is listed twice");
}

// Whether (margins, policy, jaw axis, algorithm, split) is a cell: the
// policies beyond the paper's need margins, the paper's objectives and the
// maximal split (enumerate_cells' rule).
bool runs(const packing::Margins& m, packing::MarginPolicy policy, bool free_axis, Algorithm a, packing::SplitRule split) {
  const bool plain = policy == packing::MarginPolicy::paper && !free_axis;
  if (plain) return true;
  return !m.empty() && a.info().takes_policies && (!a.info().takes_split_rule || split == packing::SplitRule::maximal);
}

// Every level a sweep asks for must run in some cell: a level that runs in
// none is a contradiction (`--policy shared --split guillotine`), refused
// instead of giving fewer rows than asked for.
void check_policies(const PackSweep& sweep) {
  const auto any = [&](auto pred) {
    for (const auto& m : sweep.margins)
      for (const auto p : sweep.policies)
        for (const bool axis : sweep.free_jaw_axis)
          for (const Algorithm a : sweep.algorithms)
            for (const auto split : sweep.splits)
              if (pred(m, p, axis, a, split) && runs(m, p, axis, a, split)) return true;
    return false;
  };
  constexpr const char* why =
      "the margin policies other than paper and a free jaw axis need margins, one of the paper's objectives (firstfit, "
      "bestfitVol, bestfitDist) and the maximal split rule";
  // Levels beyond the defaults first: they are what the user asked for.
  for (const bool defaults : {false, true}) {
    for (const auto p : sweep.policies)
      if ((p == packing::MarginPolicy::paper) == defaults && !any([&](const auto&, auto q, bool, Algorithm, auto) { return q == p; }))
        throw std::invalid_argument(fmt::format("policy '{}' runs in no cell: {}", packing::name(p), why));
    for (const bool axis : sweep.free_jaw_axis)
      if (axis != defaults && !any([&](const auto&, auto, bool b, Algorithm, auto) { return b == axis; }))
        throw std::invalid_argument(fmt::format("jaw axis '{}' runs in no cell: {}", axis ? "free" : "fixed", why));
  }
  for (const Algorithm a : sweep.algorithms)
    if (!any([&](const auto&, auto, bool, Algorithm b, auto) { return b == a; }))
      throw std::invalid_argument(fmt::format("algorithm '{}' runs in no cell: {}; add policy paper with a fixed jaw axis",
                                              a.name(), why));
  for (const Algorithm a : sweep.algorithms)
    if (!a.info().takes_policies &&
        std::any_of(sweep.lookaheads.begin(), sweep.lookaheads.end(), [](std::size_t k) { return k > 1; }))
      throw std::invalid_argument(fmt::format("lookahead: a window beyond 1 compares its items by the planner's objective, "
                                              "which '{}' has not; take the paper's objectives or registered ones",
                                              a.name()));
  const bool splits_matter = std::any_of(sweep.algorithms.begin(), sweep.algorithms.end(),
                                         [](Algorithm a) { return a.info().takes_split_rule; });
  for (const auto split : sweep.splits)
    if (splits_matter && !any([&](const auto&, auto, bool, Algorithm a, auto t) { return t == split && a.info().takes_split_rule; }))
      throw std::invalid_argument(fmt::format("split '{}' runs in no cell: {}", packing::name(split), why));
}

/// Every online cell starts from the same tray state: try it once per
/// parameter set before any work, so a bad state is one error, not a row each.
void check_tray_state(const PackSweep& sweep) {
  if (sweep.tray_state.empty()) return;
  for (const auto& s : sweep.streams)
    if (s.tray_length_um != sweep.streams.front().tray_length_um || s.tray_width_um != sweep.streams.front().tray_width_um)
      throw std::invalid_argument("--tray-state: the streams have different trays");
  for (const Cell& c : enumerate_cells(sweep)) {
    if (c.kind != Cell::online || c.stream != 0) continue;
    packing::PackParameters p;
    p.algorithm = c.algorithm;
    p.split = c.split;
    p.margins = c.margins;
    packing::OnlinePacker packer(sweep.streams.front().tray_length_um, sweep.streams.front().tray_width_um, p);
    for (std::size_t k = 0; k < sweep.tray_state.size(); ++k) try {
        packer.occupy(sweep.tray_state[k]);
      } catch (const std::invalid_argument& e) {
        throw io::InputError(sweep.tray_state_file, k < sweep.tray_state_lines.size() ? sweep.tray_state_lines[k] : 0,
                             e.what());
      }
  }
}

std::vector<PackRow> run_pack_sweep(const PackSweep& sweep) {
  check_items_fit_tray(sweep.streams);
  check_policies(sweep);
  check_tie_seeds(sweep);
  check_tray_state(sweep);
  const std::vector<Cell> cells = enumerate_cells(sweep);
  std::vector<PackRow> rows(cells.size());
  const int jobs = sweep.jobs > 0 ? sweep.jobs : tbb::this_task_arena::max_concurrency();
  tbb::task_arena arena(jobs);
  arena.execute([&] {
    tbb::parallel_for(std::size_t{0}, cells.size(), [&](std::size_t i) { rows[i] = run_cell(sweep, cells[i]); });
  });
  return rows;
}

void add_layout_outputs(io::OutputSet& outputs, const PackSweep& sweep, const std::vector<PackRow>& rows) {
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
}

std::string svg_of(const PackSweep& sweep, const PackRow& row) {
  const auto& s = sweep.streams[row.stream];
  return packing::layout_svg(*row.layout, fmt::format("{} problem {} · {} ({}) · density {:.1f}%", s.label, s.problem, row.algorithm,
                                                      row.split, 100 * row.density));
}

CellPlan pack_plan(const PackSweep& sweep, const std::string& experiment, const std::string& out,
                   const std::string& identity) {
  check_items_fit_tray(sweep.streams);
  check_policies(sweep);
  check_tie_seeds(sweep);
  check_tray_state(sweep);
  auto cells = std::make_shared<const std::vector<Cell>>(enumerate_cells(sweep));
  CellPlan plan;
  plan.experiment = experiment;
  plan.identity = identity;
  plan.outputs = {{"rows", out, pack_csv_header(sweep, experiment), true}};
  const auto without_newline = [](std::string h) { return h.substr(0, h.find('\n')); };
  const bool trace = sweep.trace || !sweep.trace_path.empty(), regions = sweep.trace || !sweep.regions_path.empty();
  if (trace)
    plan.outputs.push_back({"trace", sweep.trace_path.empty() ? role_path(out, "trace") : sweep.trace_path,
                            without_newline(packing::trace_header())});
  if (regions)
    plan.outputs.push_back({"regions", sweep.regions_path.empty() ? role_path(out, "regions") : sweep.regions_path,
                            without_newline(packing::regions_header())});
  plan.cells = cells->size();
  const std::string header = plan.outputs.front().header;
  const std::size_t outputs = plan.outputs.size();
  plan.failed = [&sweep, cells, experiment, header, outputs](std::size_t i) {
    using C = io::CsvWriter;
    const Cell& c = (*cells)[i];
    const auto& s = sweep.streams[c.stream];
    const std::string algorithm = algorithm_of(c);
    std::vector<std::string> keys;
    if (!experiment.empty()) keys.push_back(experiment);
    for (std::string v : {C::cell(s.label), C::cell(s.problem), C::cell(s.stream_seed), algorithm,
                          c.kind == Cell::online ? std::string(packing::split_label(c.algorithm, c.split)) : "",
                          C::cell(c.margins.jaw_mm), C::cell(c.margins.clearance_mm), C::cell(c.margins.safety_mm),
                          std::string(packing::name(c.margins.policy)), C::cell(int{c.margins.free_jaw_axis}),
                          c.kind == Cell::online ? C::cell(c.tie_seed) : std::string()})
      keys.push_back(std::move(v));
    if (sweep.lookahead_columns()) {
      keys.push_back(c.kind == Cell::online ? C::cell(c.lookahead) : std::string());
      keys.push_back(c.kind == Cell::online ? std::string(packing::name(c.rule)) : std::string());
    }
    keys.push_back(C::cell(s.items.size()));
    io::CellLines lines{{failed_row(header, std::move(keys))}};
    lines.resize(outputs);
    return lines;
  };
  auto schema = std::make_shared<const Schema<PackRow>>(pack_schema(sweep));
  // The SVG shows the first layout: the first online cell's.
  const std::size_t drawn = static_cast<std::size_t>(
      std::find_if(cells->begin(), cells->end(), [](const Cell& c) { return c.kind == Cell::online; }) - cells->begin());
  plan.run = [&sweep, cells, experiment, schema, trace, regions, drawn, files = plan.files](std::size_t i) {
    const PackRow row = run_cell(sweep, (*cells)[i]);
    io::CellLines lines{{schema->line(row, experiment)}};
    if (i == drawn && !sweep.svg_path.empty() && row.layout) files->add(sweep.svg_path, svg_of(sweep, row));
    if (!trace && !regions) return lines;
    const auto split = [](const std::string& text) {
      std::vector<std::string> v;
      std::size_t a = 0;
      while (a < text.size()) {
        const std::size_t b = std::min(text.find('\n', a), text.size());
        v.push_back(text.substr(a, b - a));
        a = b + 1;
      }
      return v;
    };
    std::string trace_text, regions_text;
    if (row.layout) {
      const auto& s = sweep.streams[row.stream];
      const packing::LayoutKey key{s.label, s.problem, s.stream_seed, row.algorithm, row.split, row.margins};
      packing::append_trace(trace_text, key, *row.layout);
      if (row.layout->has_free_regions) packing::append_regions(regions_text, key, *row.layout);
    }
    if (trace) lines.push_back(split(trace_text));
    if (regions) lines.push_back(split(regions_text));
    return lines;
  };
  return plan;
}

ValidationCount count_validation(const std::vector<PackRow>& rows) {
  ValidationCount c;
  for (const PackRow& r : rows) {
    if (!r.valid) continue;
    ++c.checked;
    c.failed += !*r.valid;
    c.placements += r.placed.value_or(0);
  }
  return c;
}

bool report_validation(const std::vector<PackRow>& rows, std::ostream& out) {
  const ValidationCount c = count_validation(rows);
  out << fmt::format("validated {} layouts ({} placements) exactly: {} failed\n", c.checked, c.placements, c.failed);
  int shown = 0;
  for (const PackRow& r : rows)
    if (r.valid == false && shown++ < 5)
      out << fmt::format("  {} problem {} {} {} ({} violations; `graspack pack --trace` and `graspack validate` name them)\n",
                         r.label, r.problem, r.algorithm, r.split, r.violations);
  return c.failed == 0;
}

ExperimentRun run_sweep(const PackSweep& sweep, const RunTarget& target) {
  const std::string& experiment = target.experiment;
  const std::string& out = target.out;
  const RunControl& control = target.control;
  const std::string& identity = target.identity;
  ExperimentRun result;
  RunControl ctl = control;
  if (ctl.jobs == 0) ctl.jobs = sweep.jobs;  // the definition's thread count unless --jobs says otherwise
  result.cells = run_cells(pack_plan(sweep, experiment, out, identity), ctl);
  const CellRun& run = result.cells;
  const std::vector<PackRow> rows = pack_schema(sweep).read(run.csv.front(), out);
  result.summary = fmt::format("{}: cells {}-{} of {} ({} resumed) in {:.1f} s on {} threads -> {}\n\n{}", experiment,
                               run.first, run.end, run.total, run.resumed, run.seconds, run.threads, out, pack_summary(rows));
  if (sweep.validate) {
    std::ostringstream report;
    result.ok = report_validation(rows, report);
    result.summary += report.str();
  }
  result.summary += failure_note(run, out, result.ok);
  return result;
}

}  // namespace graspack::experiment
