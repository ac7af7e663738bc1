// The pack kind's summaries: mean densities with bootstrap intervals, ratios to the offline
// layouts, the bounds, and the spread over tie orders.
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
#include <cmath>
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
using namespace graspack::analysis;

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

/// A lookahead row's window in the tables' algorithm names: " K=5", " K=5
/// rollout"; "" for online rows. K = 1 under rollout repeats K = 1 (greedy).
std::string window_label(const PackRow& r) {
  if (!r.lookahead || *r.lookahead == 1) return "";
  return fmt::format(" K={}{}", *r.lookahead, r.lookahead_rule == "greedy" ? "" : " " + r.lookahead_rule);
}
bool repeats_online(const PackRow& r) { return r.lookahead && *r.lookahead == 1 && r.lookahead_rule != "greedy"; }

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
    if (repeats_online(r)) continue;
    first_seen(d.classes, r.label);
    const std::string alg =
        r.algorithm + (takes_split(r.algorithm) && splits.size() > 1 ? "/" + r.split : "") + window_label(r);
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
    if (!d.best.count({m, a})) continue;  // no rows under these margins (the references under other policies)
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
    if (!d.best.count({m, a})) continue;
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
    if (!r.tie_seed || *r.tie_seed != 0 || repeats_online(r)) continue;
    const auto it = std::find(margins.begin(), margins.end(), r.margins);
    if (it == margins.end()) continue;
    const auto key = std::tuple{static_cast<std::size_t>(it - margins.begin()), r.label, r.problem, r.stream_seed};
    const auto b = best.find(key);
    if (b == best.end() || b->second <= 0) continue;
    const auto alg = packing::parse_algorithm(r.algorithm);
    const std::string name =
        r.algorithm + (alg && alg->info().takes_split_rule && r.split != "maximal" ? "/" + r.split : "") + window_label(r);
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
    if (!r.tie_seed || repeats_online(r)) continue;
    const auto a = packing::parse_algorithm(r.algorithm);
    const std::string alg =
        r.algorithm + (a && a->info().takes_split_rule && splits.size() > 1 ? "/" + r.split : "") + window_label(r);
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

std::string exact_table(const std::vector<PackRow>& rows) {
  std::vector<packing::Margins> margins;
  std::map<StreamKey, double> optimum;
  std::map<std::size_t, int> unsolved;
  for (const PackRow& r : rows) {
    if (r.algorithm == "exact") optimum[{first_seen(margins, r.margins), r.label, r.problem, r.stream_seed}] = r.density;
    if (r.algorithm == "exact_bound") ++unsolved[first_seen(margins, r.margins)];
  }
  if (optimum.empty() && unsolved.empty()) return {};
  // (margins, name) -> density / optimum over the streams with one.
  std::map<std::pair<std::size_t, std::string>, std::vector<double>> ratios;
  std::vector<std::string> names;
  for (const PackRow& r : rows) {
    if (r.algorithm == "exact" || r.algorithm == "exact_bound" || repeats_online(r) || (r.tie_seed && *r.tie_seed != 0)) continue;
    const auto it = std::find(margins.begin(), margins.end(), r.margins);
    if (it == margins.end()) continue;
    const std::size_t m = static_cast<std::size_t>(it - margins.begin());
    const auto o = optimum.find({m, r.label, r.problem, r.stream_seed});
    if (o == optimum.end() || o->second <= 0) continue;
    const std::string name = r.algorithm + window_label(r);
    first_seen(names, name);
    ratios[{m, name}].push_back(r.density / o->second);
  }
  std::string out;
  for (std::size_t m = 0; m < margins.size(); ++m) {
    out += "Against the exact optimum — " + margins_heading(margins[m]) +
           ": density / the optimum on the same stream (bounds above 1 by how loose they are)";
    out += unsolved.count(m) ? fmt::format("; {} streams not solved within the node limit\n", unsolved[m]) : std::string("\n");
    std::size_t width = 9;
    for (const auto& a : names) width = std::max(width, a.size());
    out += fmt::format("{:<{}}{:>8}{:>8}{:>8}{:>8}{:>11}\n", "algorithm", width + 1, "trays", "mean", "min", "max", "optimal");
    for (const auto& a : names) {
      const auto it = ratios.find({m, a});
      if (it == ratios.end()) continue;
      const std::vector<double>& v = it->second;
      const double mean = std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
      const auto reached = std::count_if(v.begin(), v.end(), [](double x) { return std::abs(x - 1) < 1e-9; });
      out += fmt::format("{:<{}}{:>8}{:>8.3f}{:>8.3f}{:>8.3f}{:>10.1f}%\n", a, width + 1, v.size(), mean,
                         *std::min_element(v.begin(), v.end()), *std::max_element(v.begin(), v.end()),
                         100.0 * static_cast<double>(reached) / static_cast<double>(v.size()));
    }
    out += "\n";
  }
  return out;
}

std::string pack_summary(const std::vector<PackRow>& rows) {
  return density_table(rows) + ratio_table(rows) + exact_table(rows) + bound_table(rows) + tie_table(rows);
}

}  // namespace graspack::experiment
