// SUMMARY.md of graspack paper: graspack's figures beside the paper's, from whatever
// results the folder holds.
#include "graspack/experiment/paper.hpp"

#include <fmt/format.h>
#include <tbb/task_arena.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <filesystem>
#include <map>
#include <numeric>
#include <ostream>
#include <set>
#include <sstream>
#include <toml++/toml.h>
#include <variant>

#include "graspack/core/prng.hpp"
#include "graspack/analysis/compare.hpp"
#include "graspack/experiment/definition.hpp"
#include "graspack/runner/metadata.hpp"
#include "graspack/runner/options.hpp"
#include "graspack/experiment/pack_sweep.hpp"
#include "graspack/io/csv.hpp"
#include "graspack/io/error.hpp"
#include "graspack/io/text.hpp"
#include "graspack/packing/algorithm.hpp"

namespace graspack::experiment {
using namespace graspack::runner;  // the kinds run on the runner
using namespace graspack::analysis;
namespace fs = std::filesystem;

namespace {

double mean(const std::vector<double>& v) { return v.empty() ? 0 : std::accumulate(v.begin(), v.end(), 0.0) / v.size(); }
double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(q * v.size()))];
}

/// The paper's numbers, by quantity (experiments/paper/reference.csv).
struct Reference {
  std::map<std::string, std::string> value;
  std::string operator[](const std::string& q) const {
    const auto it = value.find(q);
    return it == value.end() ? "–" : it->second;
  }
};

std::optional<io::CsvTable> table(const fs::path& file, std::vector<std::string> columns) {
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) return std::nullopt;
  return io::CsvTable::read(file.string(), std::move(columns));
}

std::string delivery_section(const std::vector<PackRow>& d, const Reference& ref) {
  std::map<std::pair<std::string, bool>, std::vector<double>> dens;
  std::map<std::tuple<std::string, bool, std::string>, std::vector<double>> per_class;
  double best_dist = 0;
  for (const PackRow& r : d) {
    const bool margins = r.margins.jaw_mm > 0;
    dens[{r.algorithm, margins}].push_back(r.density);
    per_class[{r.algorithm, margins, r.label}].push_back(r.density);
    if (r.algorithm == ref["best_objective"] && !margins) best_dist = std::max(best_dist, r.density);
  }
  std::string md = "## Delivery planning (Bischoff–Ratcliff BR1–BR7, tray 587 × 233 mm)\n\n";
  md += "| algorithm | mean density, no margins | mean density, gripper margins (8 + 2 mm) |\n|---|---|---|\n";
  std::vector<std::string> names;
  for (packing::Algorithm a : packing::all_algorithms()) names.emplace_back(a.name());
  names.emplace_back("offline_maxrects");
  names.emplace_back("offline_global");
  names.emplace_back("lp_bound");
  std::vector<std::pair<double, std::string>> rank;
  for (const std::string& a : names) {
    md += fmt::format("| {} | {:.1f} % | {:.1f} % |\n", a, 100 * mean(dens[{a, false}]), 100 * mean(dens[{a, true}]));
    const auto alg = packing::parse_algorithm(a);
    if (alg && packing::is_paper_objective(*alg)) rank.emplace_back(mean(dens[{a, false}]), a);
  }
  std::sort(rank.rbegin(), rank.rend());
  std::vector<std::string> classes;
  for (const PackRow& r : d)
    if (std::find(classes.begin(), classes.end(), r.label) == classes.end()) classes.push_back(r.label);
  md += "\nMean density per class (%):\n\n| objective | margins |";
  for (const auto& c : classes) md += " " + c + " |";
  md += "\n|---|---|";
  for (std::size_t c = 0; c < classes.size(); ++c) md += "---|";
  md += "\n";
  for (bool m : {false, true})
    for (packing::Algorithm a : packing::all_algorithms()) {
      if (!packing::is_paper_objective(a)) continue;
      const std::string n(a.name());
      md += fmt::format("| {} | {} |", n, m ? "gripper" : "none");
      for (const auto& c : classes) md += fmt::format(" {:.1f} |", 100 * mean(per_class[{n, m, c}]));
      md += "\n";
    }
  const ValidationCount vc = count_validation(d);
  md += fmt::format("\nRanking of the paper's objectives: ");
  for (std::size_t i = 0; i < rank.size(); ++i) md += (i ? " > " : "") + rank[i].second;
  md += fmt::format(" (paper: {} best). Best single tray with {}: {:.1f} % (paper: up to {} %). Exact validation: {} "
                    "layouts, {} placements, {} invalid.\n\n",
                    ref["best_objective"], ref["best_objective"], 100 * best_dist, ref["best_tray_density"], vc.checked,
                    vc.placements, vc.failed);
  return md;
}

/// "bestfitDist packs best, up to 90 %", read with paired statistics: which
/// of the paper's rankings hold beyond order and tie noise, per class and
/// overall, with and without margins; and what "up to 90 %" is in
/// single-tray terms.
std::string significance_section(const std::string& density_csv, const std::vector<PackRow>& d, const Reference& ref) {
  const std::string best = ref["best_objective"];
  std::string md = fmt::format("### Is {} really best? (paired, `graspack compare`)\n\n", best);
  md += fmt::format("Each problem's tray under an objective minus its tray under {} (the same items in the same order): "
                    "mean difference in points with its 95 % t interval, wins/ties/losses of the objective, Wilcoxon "
                    "signed-rank p, Holm-adjusted over all algorithms compared with {} in the same class and margins.\n\n",
                    best, best);
  md += "| margins | class | objective | mean diff (points) | 95 % CI | win/tie/loss | p (Holm) | significant at 5 % |\n";
  md += "|---|---|---|---|---|---|---|---|\n";
  for (const bool per_class : {false, true}) {
    CompareOptions o;
    o.factor = "algorithm";
    o.baseline = best;
    o.by = per_class ? std::vector<std::string>{"jaw_mm", "class"} : std::vector<std::string>{"jaw_mm"};
    const CompareResult res = compare_csv(density_csv, o);
    for (const Comparison& c : res.rows) {
      const auto alg = packing::parse_algorithm(c.level);
      if (!alg || !packing::is_paper_objective(*alg) || c.pairs == 0) continue;
      md += fmt::format("| {} | {} | {} | {:+.2f} | [{:+.2f}, {:+.2f}] | {}/{}/{} | {:.3g} | {} |\n",
                        c.group[0] == "0" ? "none" : "gripper", per_class ? c.group[1] : "all", c.level,
                        100 * c.difference.mean, 100 * c.difference.low, 100 * c.difference.high, c.wins, c.ties,
                        c.losses, c.p_holm, c.p_holm < 0.05 ? (c.difference.mean < 0 ? "yes, worse" : "yes, better") : "no");
    }
  }
  // "Up to 90 %": the best objective's single trays without margins.
  std::vector<double> trays;
  std::map<std::string, std::vector<double>> by_class;
  for (const PackRow& r : d)
    if (r.algorithm == best && r.margins.jaw_mm == 0) {
      trays.push_back(r.density);
      by_class[r.label].push_back(r.density);
    }
  if (!trays.empty()) {
    std::sort(trays.begin(), trays.end());
    const auto pct = [&](double q) { return trays[static_cast<std::size_t>(q * static_cast<double>(trays.size() - 1))]; };
    double lo = 1, hi = 0;
    for (const auto& [c, v] : by_class) {
      lo = std::min(lo, mean(v));
      hi = std::max(hi, mean(v));
    }
    const auto at_least = static_cast<double>(std::count_if(trays.begin(), trays.end(), [](double x) { return x >= 0.9; }));
    md += fmt::format("\n\"Up to {} %\", read for {} without margins: class means {:.1f}–{:.1f} %; single trays median "
                      "{:.1f} %, 90th percentile {:.1f} %, best {:.1f} %; {:.0f} % of the {} trays reach 90 %.\n\n",
                      ref["best_tray_density"], best, 100 * lo, 100 * hi, 100 * pct(0.5), 100 * pct(0.9), 100 * trays.back(),
                      100 * at_least / static_cast<double>(trays.size()), trays.size());
  }
  return md;
}

std::string grasp_section(const io::CsvTable& success, const Reference& ref) {
  std::map<std::string, std::pair<int, int>> per;
  std::map<std::string, std::map<std::string, int>> causes;
  for (std::size_t r = 0; r < success.size(); ++r) {
    auto& c = per[std::string(success.text(r, "object"))];
    ++c.second;
    const std::string out(success.text(r, "outcome")), status(success.text(r, "status"));
    if (out == "success") ++c.first;
    else ++causes[std::string(success.text(r, "object"))][out.empty() ? "plan:" + status : out];
  }
  std::string md = fmt::format("## Grasp planning (paper Figure 4: {} trials per object on the real robot)\n\n"
                               "| object | trials | success | failure causes |\n|---|---|---|---|\n",
                               ref["grasp_trials_per_object"]);
  for (const auto& [obj, c] : per) {
    std::string why;
    for (const auto& [k, v] : causes[obj]) why += fmt::format("{}{} {}", why.empty() ? "" : ", ", k, v);
    md += fmt::format("| {} | {} | {:.0f} % | {} |\n", obj, c.second, 100.0 * c.first / std::max(c.second, 1),
                      why.empty() ? "-" : why);
  }
  return md;
}

std::string timing_section(const io::CsvTable& timing, const std::optional<io::CsvTable>& delivery_t, const Reference& ref) {
  std::vector<double> ms;
  for (std::size_t r = 0; r < timing.size(); ++r)
    if (!timing.text(r, "plan_ms").empty()) ms.push_back(timing.number(r, "plan_ms", 0, 1e9));
  double plan_us_max = 0, delivery_us_sum = 0;
  std::size_t delivery_runs = 0;
  for (std::size_t r = 0; delivery_t && r < delivery_t->size(); ++r) {
    if (delivery_t->text(r, "plan_us_max").empty()) continue;
    plan_us_max = std::max(plan_us_max, delivery_t->number(r, "plan_us_max", 0, 1e12));
    const auto items = static_cast<std::size_t>(delivery_t->integer(r, "items", 0, INT64_MAX));
    delivery_us_sum += delivery_t->number(r, "plan_us_mean", 0, 1e12) * static_cast<double>(items);
    delivery_runs += items;
  }
  const double total = mean(ms) + plan_us_max / 1000;
  return fmt::format("\n## Computation time (one thread, {} runs, object model included)\n\n"
                     "| quantity | paper | graspack |\n|---|---|---|\n"
                     "| grasp planner, mean | {} ms | {:.2f} ms |\n| grasp planner, median | – | {:.2f} ms |\n"
                     "| grasp planner, p99 | – | {:.2f} ms |\n| grasp planner, max | {} ms | {:.2f} ms |\n"
                     "| delivery planner, mean per object ({} runs) | – | {:.4f} ms |\n"
                     "| delivery planner, max per object | {} ms | {:.3f} ms |\n"
                     "| total (mean grasp + max delivery) | < {} ms | {:.2f} ms |\n\n",
                     ms.size(), ref["grasp_plan_mean_ms"], mean(ms), quantile(ms, 0.5), quantile(ms, 0.99),
                     ref["grasp_plan_max_ms"], quantile(ms, 1.0), delivery_runs,
                     delivery_us_sum / static_cast<double>(std::max<std::size_t>(delivery_runs, 1)) / 1000,
                     ref["delivery_plan_max_ms"], plan_us_max / 1000, ref["total_plan_ms"], total);
}

std::string tidy_section(const io::CsvTable& tidy) {
  std::map<std::string, std::array<int, 3>> ts;
  for (std::size_t r = 0; r < tidy.size(); ++r) {
    auto& a = ts[std::string(tidy.text(r, "errors"))];
    a[0] += static_cast<int>(tidy.integer(r, "objects", 0, 1000));
    a[1] += static_cast<int>(tidy.integer(r, "moved", 0, 1000));
    a[2] += static_cast<int>(tidy.integer(r, "regraspable", 0, 1000));
  }
  std::string md = "## Tidy-up (paper: the system tidies a table and every stored object is regraspable)\n\n"
                   "| robot errors | objects | delivered | regraspable of delivered |\n|---|---|---|---|\n";
  for (const auto& [level, a] : ts)
    md += fmt::format("| {} | {} | {} ({:.0f} %) | {} ({:.0f} %) |\n", level, a[0], a[1], 100.0 * a[1] / std::max(a[0], 1),
                      a[2], 100.0 * a[2] / std::max(a[1], 1));
  return md;
}

}  // namespace

std::string paper_summary(const std::string& results_dir, const std::string& reference_csv) {
  Reference ref;
  {
    const io::CsvTable t = io::CsvTable::read(reference_csv, {"quantity", "paper"});
    for (std::size_t r = 0; r < t.size(); ++r) ref.value[std::string(t.text(r, "quantity"))] = std::string(t.text(r, "paper"));
  }
  const fs::path dir(results_dir);
  std::string md = "# graspack vs. the paper\n\nGenerated by `graspack paper` from the experiments in "
                   "`experiments/paper/`; the paper's numbers from `experiments/paper/reference.csv`.\n\n";
  std::error_code ec;
  if (fs::is_regular_file(dir / "density.csv", ec)) {
    const std::string file = (dir / "density.csv").string();
    const std::vector<PackRow> rows = read_pack_rows(io::TextFile::read(file).text(), file);
    md += delivery_section(rows, ref);
    md += significance_section(file, rows, ref);
  } else {
    md += "## Delivery planning\n\nnot run (no density.csv)\n\n";
  }
  if (const auto success = table(dir / "grasp_success.csv", {"object", "outcome", "status"})) md += grasp_section(*success, ref);
  if (const auto timing = table(dir / "grasp_timing.csv", {"plan_ms"}))
    md += timing_section(*timing, table(dir / "delivery_timing.csv", {"items", "plan_us_mean", "plan_us_max"}), ref);
  if (const auto tidy = table(dir / "tidy_summary.csv", {"errors", "objects", "moved", "regraspable"})) md += tidy_section(*tidy);
  return md;
}

std::string write_paper_report(const PaperOptions& o, std::size_t parts, int ran, double seconds, io::Overwrite overwrite) {
  const fs::path dir(o.results_dir);
  std::string md = paper_summary(o.results_dir, (fs::path(o.experiments_dir) / "reference.csv").string());
  const int threads = tbb::this_task_arena::max_concurrency();
  md += fmt::format("\nWall time of this run: {:.0f} s on {} hardware threads{}.\n", seconds, threads,
                    ran < static_cast<int>(parts)
                        ? fmt::format(" (resumed: {} of {} parts run, each part's own time is in its .meta.json)", ran, parts)
                        : std::string());
  io::OutputSet report(overwrite);
  report.add((dir / "SUMMARY.md").string(), md);
  report.add((dir / "paper.meta.json").string(), metadata_json("paper", o.experiments_dir, threads, seconds));
  report.commit();
  return md;
}

}  // namespace graspack::experiment
