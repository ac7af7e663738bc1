#include "graspack/experiment/options.hpp"
#include "graspack/instances/br_generator.hpp"
#include "sweep_reader.hpp"
#include "graspack/experiment/pack_sweep.hpp"
#include "graspack/experiment/compare.hpp"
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

using packing::Algorithm;
using packing::from_mm;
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
  enum Kind { online, offline, global, bound, lp_bound, knapsack } kind;
  Algorithm algorithm;
  packing::SplitRule split;
  std::uint64_t tie_seed = 0;
};

PackRow from_layout(const Cell& c, std::string algorithm, std::string split, packing::Layout&& l, bool keep,
                    bool validate) {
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
      return from_layout(c, std::string(packing::name(c.algorithm)), std::string(packing::split_label(c.algorithm, c.split)),
                         packing::pack_stream(tw, th, boxes, p, sweep.timing, sweep.tray_state),
                         sweep.layouts_wanted(),
                         sweep.validate);
    }
    case Cell::offline:
      return from_layout(c, algorithm_of(c), "maximal", packing::pack_offline_reference(tw, th, boxes, c.margins),
                         sweep.layouts_wanted(), sweep.validate);
    case Cell::global:
      return from_layout(c, algorithm_of(c), "maximal", packing::pack_global_best_fit(tw, th, boxes, c.margins),
                         sweep.layouts_wanted(), sweep.validate);
    case Cell::bound:
    case Cell::lp_bound:
    case Cell::knapsack: {  // a number, not a layout
      PackRow r;
      r.stream = c.stream;
      r.algorithm = algorithm_of(c);
      r.split = "none";
      r.margins = c.margins;
      r.items = boxes.size();
      if (c.kind == Cell::knapsack) {
        const packing::KnapsackBound b = packing::knapsack_bound(tw, th, boxes, c.margins, sweep.bound);
        r.density = b.density;
        r.bound_lp = b.lp_density;
        r.bound_status = packing::name(b.status);
        r.bound_nodes = b.nodes;
      } else if (c.kind == Cell::lp_bound) {
        r.density = packing::margin_lp_bound(tw, th, boxes, c.margins);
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
            for (const std::uint64_t tie : sweep.tie_seeds) {
              if (a.info().takes_split_rule) {
                for (auto split : sweep.splits)
                  if (plain || split == packing::SplitRule::maximal) cells.push_back({s, m, Cell::online, a, split, tie});
              } else {
                cells.push_back({s, m, Cell::online, a, packing::SplitRule::maximal, tie});
              }
            }
          }
          if (sweep.reference && plain) {
            cells.push_back({s, m, Cell::offline, Algorithm(), packing::SplitRule::maximal});
            cells.push_back({s, m, Cell::global, Algorithm(), packing::SplitRule::maximal});
            cells.push_back({s, m, Cell::bound, Algorithm(), packing::SplitRule::maximal});
            cells.push_back({s, m, Cell::lp_bound, Algorithm(), packing::SplitRule::maximal});
          }
          if (sweep.knapsack_bound && plain) cells.push_back({s, m, Cell::knapsack, Algorithm(), packing::SplitRule::maximal});
        }
  return cells;
}
}  // namespace

/// Trace rows are keyed by stream, algorithm and margins: layouts of two tie
/// seeds would share keys.
void check_tie_seeds(const PackSweep& sweep) {
  if (sweep.layouts_wanted() && sweep.tie_seeds.size() > 1)
    throw std::invalid_argument("a trace, regions or drawing holds the layouts of one tie seed; run one tie seed per trace");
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
                          c.kind == Cell::online ? C::cell(c.tie_seed) : std::string(), C::cell(s.items.size())})
      keys.push_back(std::move(v));
    io::CellLines lines{{failed_row(header, std::move(keys))}};
    lines.resize(outputs);
    return lines;
  };
  auto schema = std::make_shared<const Schema<PackRow>>(pack_schema(sweep.validate, sweep.knapsack_bound));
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

namespace {
template <typename T>
std::string opt(const std::optional<T>& v) {
  return v ? fmt::format("{}", *v) : std::string();
}
template <typename T>
std::optional<T> read_opt(std::string_view v) {
  if (v.empty()) return std::nullopt;
  if constexpr (std::is_floating_point_v<T>) return read_number(v);
  else return static_cast<T>(read_integer(v));
}
}  // namespace

Schema<PackRow> pack_schema(bool validate, bool bounds) {
  using C = io::CsvWriter;
  using R = PackRow;
  std::vector<Column<R>> cols = {
      {"class", [](const R& r) { return r.label; }, [](R& r, std::string_view v) { r.label = v; }},
      {"problem", [](const R& r) { return C::cell(r.problem); },
       [](R& r, std::string_view v) { r.problem = static_cast<int>(read_integer(v)); }},
      {"stream_seed", [](const R& r) { return C::cell(r.stream_seed); },
       [](R& r, std::string_view v) { r.stream_seed = static_cast<std::uint64_t>(read_integer(v)); }},
      {"algorithm", [](const R& r) { return r.algorithm; }, [](R& r, std::string_view v) { r.algorithm = v; }},
      {"split", [](const R& r) { return r.split; }, [](R& r, std::string_view v) { r.split = v; }},
      {"jaw_mm", [](const R& r) { return C::cell(r.margins.jaw_mm); },
       [](R& r, std::string_view v) { r.margins.jaw_mm = read_number(v); }},
      {"clearance_mm", [](const R& r) { return C::cell(r.margins.clearance_mm); },
       [](R& r, std::string_view v) { r.margins.clearance_mm = read_number(v); }},
      {"safety_mm", [](const R& r) { return C::cell(r.margins.safety_mm); },
       [](R& r, std::string_view v) { r.margins.safety_mm = read_number(v); }},
      {"policy", [](const R& r) { return std::string(packing::name(r.margins.policy)); },
       [](R& r, std::string_view v) {
         const auto p = packing::parse_policy(v);
         if (!p) throw std::invalid_argument(fmt::format("unknown margin policy '{}'", v));
         r.margins.policy = *p;
       }},
      {"free_jaw_axis", [](const R& r) { return C::cell(int{r.margins.free_jaw_axis}); },
       [](R& r, std::string_view v) { r.margins.free_jaw_axis = read_integer(v) == 1; }},
      {"tie_seed", [](const R& r) { return opt(r.tie_seed); },
       [](R& r, std::string_view v) { r.tie_seed = read_opt<std::uint64_t>(v); }},
      {"items", [](const R& r) { return C::cell(r.items); },
       [](R& r, std::string_view v) { r.items = static_cast<std::size_t>(read_integer(v)); }},
      {"placed", [](const R& r) { return opt(r.placed); }, [](R& r, std::string_view v) { r.placed = read_opt<std::size_t>(v); }},
      {"rejected", [](const R& r) { return opt(r.rejected); }},
      {"density", [](const R& r) { return C::cell(r.density); }, [](R& r, std::string_view v) { r.density = read_number(v); }},
      {"enlarged_density", [](const R& r) { return opt(r.enlarged_density); }},
      {"free_regions_max", [](const R& r) { return opt(r.free_regions_max); }},
      {"plan_us_mean", [](const R& r) { return opt(r.plan_us_mean); },
       [](R& r, std::string_view v) { r.plan_us_mean = read_opt<double>(v); }},
      {"plan_us_max", [](const R& r) { return opt(r.plan_us_max); },
       [](R& r, std::string_view v) { r.plan_us_max = read_opt<double>(v); }},
  };
  if (bounds) {
    cols.push_back({"bound_lp", [](const R& r) { return opt(r.bound_lp); },
                    [](R& r, std::string_view v) { r.bound_lp = read_opt<double>(v); }});
    cols.push_back({"bound_status", [](const R& r) { return r.bound_status; },
                    [](R& r, std::string_view v) { r.bound_status = v; }});
    cols.push_back({"bound_nodes", [](const R& r) { return opt(r.bound_nodes); },
                    [](R& r, std::string_view v) { r.bound_nodes = read_opt<std::int64_t>(v); }});
  }
  if (validate) {
    cols.push_back({"valid", [](const R& r) { return r.valid ? C::cell(*r.valid) : std::string(); },
                    [](R& r, std::string_view v) {
                      if (!v.empty()) r.valid = v == "1";
                    }});
    cols.push_back({"exact_density", [](const R& r) { return r.exact_density; },
                    [](R& r, std::string_view v) { r.exact_density = v; }});
    cols.push_back({"violations", [](const R& r) { return r.valid ? C::cell(r.violations) : std::string(); },
                    [](R& r, std::string_view v) {
                      if (!v.empty()) r.violations = static_cast<std::size_t>(read_integer(v));
                    }});
  }
  return Schema<PackRow>(std::move(cols));
}

std::vector<PackRow> read_pack_rows(const std::string& csv_text, const std::string& what) {
  const std::string header = csv_text.substr(0, csv_text.find('\n'));
  const bool validated = ("," + header + ",").find(",valid,") != std::string::npos;
  const bool bounds = ("," + header + ",").find(",bound_status,") != std::string::npos;
  return pack_schema(validated, bounds).read(csv_text, what);
}

std::string pack_csv_header(const PackSweep& sweep, const std::string& experiment) {
  return pack_schema(sweep.validate, sweep.knapsack_bound).header(experiment);
}

std::string pack_csv(const PackSweep& sweep, const std::vector<PackRow>& rows, const std::string& experiment) {
  const Schema<PackRow> schema = pack_schema(sweep.validate, sweep.knapsack_bound);
  std::string out = schema.header(experiment) + "\n";
  for (const PackRow& r : rows) (out += schema.line(r, experiment)) += '\n';
  return out;
}

namespace {
/// "margins: jaw 8 mm, clearance 2 mm, safety 0 mm, policy paper[, free jaw axis]": the heading of each summary table.
std::string margins_heading(const packing::Margins& m) {
  std::string h = fmt::format("margins: jaw {} mm, clearance {} mm, safety {} mm", m.jaw_mm, m.clearance_mm, m.safety_mm);
  if (!m.empty()) h += fmt::format(", policy {}{}", packing::name(m.policy), m.free_jaw_axis ? ", free jaw axis" : "");
  return h;
}
}  // namespace

namespace {
/// The position of `x` in `v`, appended when new: the tables keep first-seen orders.
template <typename T>
std::size_t first_seen(std::vector<T>& v, const T& x) {
  const auto it = std::find(v.begin(), v.end(), x);
  if (it != v.end()) return static_cast<std::size_t>(it - v.begin());
  v.push_back(x);
  return v.size() - 1;
}

/// (margin setting, class, problem, stream seed): one stream under one margin setting.
using StreamKey = std::tuple<std::size_t, std::string, int, std::uint64_t>;

/// Per stream, the denser of its offline_maxrects and offline_global layouts;
/// margin settings are indexed into `margins` in first-seen order.
std::map<StreamKey, double> best_offline(const std::vector<PackRow>& rows, std::vector<packing::Margins>& margins) {
  std::map<StreamKey, double> best;
  for (const PackRow& r : rows)
    if (r.algorithm == "offline_maxrects" || r.algorithm == "offline_global") {
      double& b = best[{first_seen(margins, r.margins), r.label, r.problem, r.stream_seed}];
      b = std::max(b, r.density);
    }
  return best;
}
}  // namespace

namespace {

/// The pack rows gathered by (margins, class, algorithm), in first-seen orders.
struct DensityCells {
  using CellKey = std::tuple<std::size_t, std::string, std::string>;
  std::vector<std::string> classes, algorithms;
  std::vector<packing::Margins> margins;
  std::map<CellKey, std::pair<double, int>> sum;              // density sum, rows
  std::map<std::pair<std::size_t, std::string>, double> best;  // (margins, algorithm) -> best row
  std::map<CellKey, std::map<int, std::pair<double, int>>> problems;  // per problem: over its arrival orders
  std::size_t name_width = 6;
};

DensityCells gather_densities(const std::vector<PackRow>& rows) {
  DensityCells d;
  const auto takes_split = [](std::string_view a) {  // the algorithms a split rule applies to
    const auto alg = packing::parse_algorithm(a);
    return alg && alg->info().takes_split_rule;
  };
  std::vector<std::string> splits;
  for (const PackRow& r : rows)
    if (takes_split(r.algorithm)) first_seen(splits, r.split);
  for (const PackRow& r : rows) {
    first_seen(d.classes, r.label);
    const std::string alg = r.algorithm + (takes_split(r.algorithm) && splits.size() > 1 ? "/" + r.split : "");
    first_seen(d.algorithms, alg);
    const std::size_t m = first_seen(d.margins, r.margins);
    auto& cell = d.sum[{m, r.label, alg}];
    cell.first += r.density, cell.second += 1;
    auto& per_problem = d.problems[{m, r.label, alg}][r.problem];
    per_problem.first += r.density, per_problem.second += 1;
    auto& b = d.best[{m, alg}];
    b = std::max(b, r.density);
  }
  for (const auto& a : d.algorithms) d.name_width = std::max(d.name_width, a.size());
  return d;
}

std::string mean_table(const DensityCells& d, std::size_t m) {
  std::string out = fmt::format("{:<{}}", "algorithm", d.name_width + 1);
  for (const auto& c : d.classes) out += fmt::format("{:>7}", c);
  out += fmt::format("{:>7}{:>7}\n", "all", "best");
  for (const auto& a : d.algorithms) {
    out += fmt::format("{:<{}}", a, d.name_width + 1);
    double sum = 0;
    int n = 0;
    for (const auto& c : d.classes) {
      const auto it = d.sum.find({m, c, a});
      if (it == d.sum.end()) {
        out += fmt::format("{:>7}", "-");
        continue;
      }
      out += fmt::format("{:>7.1f}", 100.0 * it->second.first / it->second.second);
      sum += it->second.first;
      n += it->second.second;
    }
    const auto b = d.best.find({m, a});
    out += fmt::format("{:>7.1f}{:>7.1f}\n", n ? 100.0 * sum / n : 0.0, b == d.best.end() ? 0.0 : 100.0 * b->second);
  }
  return out;
}

/// The uncertainty of the means over the problems drawn: each problem's mean
/// over its arrival orders is one value, resampled (seeded, so the summary is
/// reproducible).
std::string interval_table(const DensityCells& d, std::size_t m) {
  std::string out = "95 % CI of the mean (%), bootstrap over problems (2,000 resamples, seeded)\n";
  out += fmt::format("{:<{}}", "algorithm", d.name_width + 1);
  for (const auto& c : d.classes) out += fmt::format("{:>12}", c);
  out += fmt::format("{:>12}\n", "all");
  for (const auto& a : d.algorithms) {
    out += fmt::format("{:<{}}", a, d.name_width + 1);
    std::vector<double> all;
    const auto cell = [&](const std::vector<double>& v, std::uint64_t salt) {
      const MeanInterval ci = bootstrap_interval(v, core::mix_seed(core::fnv1a64(a), salt));
      return std::isnan(ci.low) ? fmt::format("{:>12}", "-") : fmt::format("{:>12}", fmt::format("{:.1f}-{:.1f}", 100 * ci.low, 100 * ci.high));
    };
    for (std::size_t c = 0; c < d.classes.size(); ++c) {
      const auto it = d.problems.find({m, d.classes[c], a});
      if (it == d.problems.end()) {
        out += fmt::format("{:>12}", "-");
        continue;
      }
      std::vector<double> v;
      for (const auto& [problem, sc] : it->second) v.push_back(sc.first / sc.second);
      all.insert(all.end(), v.begin(), v.end());
      out += cell(v, c + 1);
    }
    out += cell(all, 0) + "\n";
  }
  return out;
}

}  // namespace

std::string density_table(const std::vector<PackRow>& rows) {
  const DensityCells d = gather_densities(rows);
  std::string out;
  for (std::size_t m = 0; m < d.margins.size(); ++m)
    out += "Mean density (%) — " + margins_heading(d.margins[m]) + "\n" + mean_table(d, m) + interval_table(d, m) + "\n";
  return out;
}

std::string ratio_table(const std::vector<PackRow>& rows) {
  std::vector<packing::Margins> margins;
  const std::map<StreamKey, double> best = best_offline(rows, margins);
  std::map<StreamKey, double> bound;
  for (const PackRow& r : rows)
    if (r.algorithm == "lp_bound" || r.algorithm == "knapsack_bound") {  // the tighter of the two
      const auto [it, fresh] = bound.try_emplace({first_seen(margins, r.margins), r.label, r.problem, r.stream_seed}, r.density);
      if (!fresh) it->second = std::min(it->second, r.density);
    }
  if (best.empty()) return {};
  std::map<std::pair<std::size_t, std::string>, std::vector<double>> of_bound;
  std::vector<std::string> algorithms;
  std::map<std::pair<std::size_t, std::string>, std::vector<double>> ratios;
  for (const PackRow& r : rows) {
    // Online rows under list order, with the rules the references keep (the
    // paper's margin policy, jaws across the shorter side).
    if (!r.tie_seed || *r.tie_seed != 0) continue;
    const auto it = std::find(margins.begin(), margins.end(), r.margins);
    if (it == margins.end()) continue;
    const auto key = std::tuple{static_cast<std::size_t>(it - margins.begin()), r.label, r.problem, r.stream_seed};
    const auto b = best.find(key);
    if (b == best.end() || b->second <= 0) continue;
    const auto alg = packing::parse_algorithm(r.algorithm);
    const std::string name = r.algorithm + (alg && alg->info().takes_split_rule && r.split != "maximal" ? "/" + r.split : "");
    if (const auto u = bound.find(key); u != bound.end() && u->second > 0)
      of_bound[{std::get<0>(key), name}].push_back(r.density / u->second);
    if (std::find(algorithms.begin(), algorithms.end(), name) == algorithms.end()) algorithms.push_back(name);
    ratios[{static_cast<std::size_t>(it - margins.begin()), name}].push_back(r.density / b->second);
  }
  std::string out;
  for (std::size_t m = 0; m < margins.size(); ++m) {
    out += "Competitive ratio per tray — " + margins_heading(margins[m]) +
           ": online density / the denser of offline_maxrects and offline_global on the same stream\n";
    std::size_t width = 9;
    for (const auto& a : algorithms) width = std::max(width, a.size());
    out += fmt::format("{:<{}}{:>8}{:>8}{:>8}{:>8}{:>8}{:>10}{:>11}\n", "algorithm", width + 1, "trays", "mean", "p5",
                       "median", "min", "share>=1", "of bound");
    for (const auto& a : algorithms) {
      const auto it = ratios.find({m, a});
      if (it == ratios.end()) continue;
      std::vector<double> v = it->second;
      std::sort(v.begin(), v.end());
      const double mean = std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
      const auto q = [&](double p) { return v[std::min(v.size() - 1, static_cast<std::size_t>(p * static_cast<double>(v.size())))]; };
      const auto at_least = std::count_if(v.begin(), v.end(), [](double x) { return x >= 1; });
      const auto ob = of_bound.find({m, a});
      const std::string of = ob == of_bound.end() ? "-" : fmt::format("{:.3f}", std::accumulate(ob->second.begin(), ob->second.end(), 0.0) /
                                                                                    static_cast<double>(ob->second.size()));
      out += fmt::format("{:<{}}{:>8}{:>8.3f}{:>8.3f}{:>8.3f}{:>8.3f}{:>9.1f}%{:>11}\n", a, width + 1, v.size(), mean, q(0.05),
                         q(0.5), v.front(), 100.0 * static_cast<double>(at_least) / static_cast<double>(v.size()), of);
    }
    out += "\n";
  }
  return out;
}

std::string bound_table(const std::vector<PackRow>& rows) {
  // (margins, class) -> the knapsack bounds, their LPs, statuses, and the
  // denser offline layout of each stream for the gap.
  struct Acc {
    double bound = 0, lp = 0, gap = 0;
    int n = 0, gaps = 0;
    std::map<std::string, int> status;
  };
  std::vector<packing::Margins> margins;
  std::vector<std::string> classes;
  const std::map<StreamKey, double> layout = best_offline(rows, margins);
  std::map<std::pair<std::size_t, std::size_t>, Acc> acc;
  for (const PackRow& r : rows) {
    if (r.algorithm != "knapsack_bound") continue;
    const std::size_t m = first_seen(margins, r.margins);
    Acc& a = acc[{m, first_seen(classes, r.label)}];
    a.bound += r.density;
    a.lp += r.bound_lp.value_or(r.density);
    ++a.n;
    ++a.status[r.bound_status];
    if (const auto l = layout.find({m, r.label, r.problem, r.stream_seed}); l != layout.end()) {
      a.gap += r.density - l->second;
      ++a.gaps;
    }
  }
  if (acc.empty()) return {};
  std::string out;
  for (std::size_t m = 0; m < margins.size(); ++m) {
    bool any = false;
    for (std::size_t c = 0; c < classes.size(); ++c) any = any || acc.count({m, c});
    if (!any) continue;
    out += "Knapsack bound (bar relaxation, GLPK) — " + margins_heading(margins[m]) + "\n";
    out += fmt::format("{:<8}{:>8}{:>9}{:>9}{:>12}{:>9}{:>7}{:>10}\n", "class", "trays", "bound", "LP", "gap to best",
                       "optimal", "bound", "time-out");
    for (std::size_t c = 0; c < classes.size(); ++c) {
      const auto it = acc.find({m, c});
      if (it == acc.end()) continue;
      const Acc& a = it->second;
      const auto count = [&](const char* k) {
        const auto s = a.status.find(k);
        return s == a.status.end() ? 0 : s->second;
      };
      out += fmt::format("{:<8}{:>8}{:>9.1f}{:>9.1f}{:>12}{:>9}{:>7}{:>10}\n", classes[c], a.n, 100 * a.bound / a.n,
                         100 * a.lp / a.n, a.gaps ? fmt::format("{:.1f}", 100 * a.gap / a.gaps) : std::string("-"),
                         count("optimal"), count("bound"), count("time-out"));
    }
    out += "(bound, LP: mean %; gap: mean bound - the denser offline layout, points)\n\n";
  }
  return out;
}

std::string tie_table(const std::vector<PackRow>& rows) {
  std::vector<std::uint64_t> seeds;
  for (const PackRow& r : rows)
    if (r.tie_seed && std::find(seeds.begin(), seeds.end(), *r.tie_seed) == seeds.end()) seeds.push_back(*r.tie_seed);
  if (seeds.size() < 2) return {};
  std::sort(seeds.begin(), seeds.end());
  const bool list_order = seeds.front() == 0;
  std::vector<std::string> classes, algorithms;
  std::vector<packing::Margins> margins;
  // (margins, class or "" for all, algorithm, tie seed) -> sum, count
  std::map<std::tuple<std::size_t, std::string, std::string, std::uint64_t>, std::pair<double, int>> acc;
  std::vector<std::string> splits;
  for (const PackRow& r : rows)
    if (r.tie_seed && packing::parse_algorithm(r.algorithm) && packing::parse_algorithm(r.algorithm)->info().takes_split_rule)
      first_seen(splits, r.split);
  for (const PackRow& r : rows) {
    if (!r.tie_seed) continue;
    const auto a = packing::parse_algorithm(r.algorithm);
    const std::string alg = r.algorithm + (a && a->info().takes_split_rule && splits.size() > 1 ? "/" + r.split : "");
    first_seen(classes, r.label);
    first_seen(algorithms, alg);
    const std::size_t m = first_seen(margins, r.margins);
    for (const std::string& c : {r.label, std::string()}) {
      auto& cell = acc[{m, c, alg, *r.tie_seed}];
      cell.first += r.density;
      cell.second += 1;
    }
  }
  std::string out;
  for (std::size_t m = 0; m < margins.size(); ++m) {
    out += "Tie sensitivity — " + margins_heading(margins[m]);
    out += fmt::format("\nmean density (%) {} and [lowest, highest] shift of the mean under {} seeded tie orders (points)\n",
                       list_order ? "under list order (tie seed 0)" : "over the tie seeds",
                       seeds.size() - (list_order ? 1 : 0));
    std::size_t width = 6;
    for (const auto& a : algorithms) width = std::max(width, a.size());
    std::vector<std::string> columns = classes;
    columns.emplace_back();
    out += fmt::format("{:<{}}", "algorithm", width + 1);
    for (const auto& c : columns) out += fmt::format("{:>20}", c.empty() ? "all" : c);
    out += "\n";
    for (const auto& a : algorithms) {
      out += fmt::format("{:<{}}", a, width + 1);
      for (const auto& c : columns) {
        std::vector<std::pair<std::uint64_t, double>> means;
        for (const std::uint64_t s : seeds) {
          const auto it = acc.find({m, c, a, s});
          if (it != acc.end()) means.emplace_back(s, 100.0 * it->second.first / it->second.second);
        }
        if (means.size() < 2) {
          out += fmt::format("{:>20}", "-");
          continue;
        }
        double ref = 0;
        if (list_order && means.front().first == 0) {
          ref = means.front().second;
          means.erase(means.begin());
        } else {
          for (const auto& [s, v] : means) ref += v / static_cast<double>(means.size());
        }
        double lo = means.front().second - ref, hi = lo;
        for (const auto& [s, v] : means) lo = std::min(lo, v - ref), hi = std::max(hi, v - ref);
        out += fmt::format("{:>20}", fmt::format("{:.1f} [{:+.2f}, {:+.2f}]", ref, lo, hi));
      }
      out += "\n";
    }
    out += "\n";
  }
  return out;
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
  const std::vector<PackRow> rows = pack_schema(sweep.validate, sweep.knapsack_bound).read(run.csv.front(), out);
  result.summary = fmt::format("{}: cells {}-{} of {} ({} resumed) in {:.1f} s on {} threads -> {}\n\n{}", experiment,
                               run.first, run.end, run.total, run.resumed, run.seconds, run.threads, out, density_table(rows) + ratio_table(rows) + bound_table(rows) + tie_table(rows));
  if (sweep.validate) {
    std::ostringstream report;
    result.ok = report_validation(rows, report);
    result.summary += report.str();
  }
  result.summary += failure_note(run, out, result.ok);
  return result;
}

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
      {"pack", "reference", "--reference", T::boolean, "", "false", "Add the offline reference rows: offline_maxrects, "
       "offline_global (global best fit), area_bound and lp_bound"},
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
                               (pack.algorithms.size() * pack.splits.size() * pack.tie_seeds.size() + (pack.reference ? 4 : 0) +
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

}  // namespace graspack::experiment
