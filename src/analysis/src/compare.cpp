#include "graspack/analysis/compare.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <functional>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <numeric>
#include <set>
#include <unordered_map>

#include "graspack/core/prng.hpp"
#include "graspack/analysis/statistics.hpp"
#include "graspack/io/csv.hpp"
#include "graspack/io/error.hpp"

namespace graspack::analysis {

namespace {

/// The parameter columns graspack's experiments write: what identifies an
/// observation, as opposed to what was measured on it.
const std::vector<std::string>& parameter_columns() {
  static const std::vector<std::string> k = {
      "experiment", "class",  "problem", "stream_seed", "algorithm", "split",     "jaw_mm",    "clearance_mm",
      "safety_mm",  "policy", "free_jaw_axis", "margins", "tie_seed", "lookahead", "lookahead_rule", "tray_w_mm", "tray_h_mm", "jaw_length_mm",
      "max_opening_mm", "planner", "object", "trial", "seed", "noise", "illumination", "shadow", "scene", "errors"};
  return k;
}

/// The parameter columns that name an observation rather than a setting.
bool identifies_observation(const std::string& c) {
  static const std::set<std::string> k = {"experiment", "class", "problem", "stream_seed", "tie_seed",
                                          "object",     "trial", "seed",    "scene"};
  return k.count(c) > 0;
}

/// Metrics beyond this would overflow the sums of squares to infinity.
constexpr double kMaxMetric = 1e150;

/// One observation's values under one level: their sum and count (more than
/// one only with --average), and the line of the first for error messages.
struct Measured {
  double sum = 0;
  int count = 0;
  long first_line = 0;
  [[nodiscard]] double value() const { return sum / count; }
};
/// Per group (the `by` values): observations by their key values, each with its levels.
using Observations = std::map<std::vector<std::string>, std::map<std::string, Measured>>;

}  // namespace

namespace {

// The metric column, and for METRIC=VALUE the value that counts as 1.
struct Metric {
  std::string column, value;
  bool indicator = false;
};

Metric metric_of(const CompareOptions& o) {
  Metric m{o.metric, "", o.metric.find('=') != std::string::npos};
  if (m.indicator) {
    m.value = m.column.substr(m.column.find('=') + 1);
    m.column = m.column.substr(0, m.column.find('='));
  }
  const auto names = [&](const std::vector<std::string>& list, const char* flag) {
    for (const std::string& c : list)
      if (c == o.factor || c == m.column)
        throw std::invalid_argument(fmt::format("{}: '{}' is the {}, not a column to {}", flag, c,
                                                c == o.factor ? "factor" : "metric",
                                                std::string_view(flag) == "--average" ? "average away" : "group or key by"));
  };
  names(o.average, "--average");
  names(o.by, "--by");
  names(o.keys, "--keys");
  return m;
}

// The default keys: the parameter columns of the file, less those that
// describe a level rather than an observation (into res.level_columns).
void default_keys(const io::CsvTable& t, const CompareOptions& o, const std::function<bool(const std::string&)>& excluded,
                  CompareResult& res) {
    // A setting column that takes one value per level, different between
  // levels, describes the level (safety_mm beside safety, jaw_mm beside
  // margins), not the observation: as a key it would pair nothing. The
  // columns that name an observation (problem, seed, scene, ...) are never
  // dropped: a level run on other problems must stay unpaired.
  // Judged within each group of --by (safety_mm of the level "errors"
  // follows the error level), and only when every level has at least two
  // rows there, so that a level measured once cannot look like an attribute.
  std::vector<std::string> candidates;  // default keys, in header order
  for (const auto& c : t.header())
    if (!excluded(c) && std::find(parameter_columns().begin(), parameter_columns().end(), c) != parameter_columns().end())
      candidates.push_back(c);
  // One pass for all setting columns: each (group, level) gets a number,
  // and a column is out as soon as one of them shows two values.
  using GroupLevel = std::pair<std::vector<std::string>, std::string>;
  std::map<GroupLevel, std::size_t> number_of;
  std::vector<int> rows;  // per (group, level)
  struct Setting {
    std::string column;
    std::vector<std::optional<std::string>> value;  // per (group, level)
    bool varies = false;                           // two values under one level
  };
  std::vector<Setting> settings;
  for (const auto& c : candidates)
    if (!identifies_observation(c)) settings.push_back(Setting{c, {}, false});
  for (std::size_t r = 0; r < t.size() && !settings.empty(); ++r) {
    if (io::failed_cell(t, r)) continue;
    GroupLevel at;
    for (const auto& b : o.by) at.first.emplace_back(t.text(r, b));
    at.second = t.text(r, o.factor);
    const std::size_t k = number_of.emplace(std::move(at), number_of.size()).first->second;
    if (k == rows.size()) rows.push_back(0);
    ++rows[k];
    for (Setting& st : settings) {
      if (st.varies) continue;
      if (st.value.size() <= k) st.value.resize(k + 1);
      const std::string_view v = t.text(r, st.column);
      if (!st.value[k]) st.value[k] = std::string(v);
      else st.varies = *st.value[k] != v;
    }
  }
  const auto describes_level = [&](const std::string& c) {
    const auto st = std::find_if(settings.begin(), settings.end(), [&](const Setting& x) { return x.column == c; });
    if (st == settings.end() || st->varies) return false;
    if (std::any_of(rows.begin(), rows.end(), [](int n) { return n < 2; })) return false;
    std::map<std::vector<std::string>, std::set<std::string>> seen;  // per group: the levels' values
    for (const auto& [at, k] : number_of) seen[at.first].insert(*st->value[k]);
    return std::any_of(seen.begin(), seen.end(), [](const auto& g) { return g.second.size() > 1; });
  };
  for (const auto& c : candidates) {
    if (describes_level(c))
      res.level_columns.push_back(c);
    else
      res.keys.push_back(c);
  }
}

// Observations by group and key; each level at most once unless averaged.
using Grouped = std::map<std::vector<std::string>, Observations>;
Grouped observations(const io::CsvTable& t, const CompareOptions& o, const Metric& mc, const CompareResult& res,
                     std::map<std::vector<std::string>, std::set<std::string>>& levels_of_group) {
  Grouped obs;
  for (std::size_t r = 0; r < t.size(); ++r) {
    if (io::failed_cell(t, r)) continue;
    std::vector<std::string> group, id;
    for (const auto& b : o.by) group.emplace_back(t.text(r, b));
    for (const auto& k : res.keys) id.emplace_back(t.text(r, k));
    const std::string level(t.text(r, o.factor));
    const std::string_view cell = t.text(r, mc.column);
    levels_of_group[group].insert(level);
    if (!mc.indicator && cell.empty()) continue;  // not measured in this row: the observation is unpaired
    const double v = mc.indicator ? (cell == mc.value ? 1.0 : 0.0)
                               : t.number(r, mc.column, -kMaxMetric, kMaxMetric);
    Measured& m = obs[group][id][level];
    if (m.count > 0 && o.average.empty())
      throw io::InputError(t.file(), t.line_of(r),
                           fmt::format("a second row for {} = {} with the same key columns as line {} ({}); name the "
                                       "columns that tell them apart with --keys",
                                       o.factor, level, m.first_line, fmt::join(res.keys, ",")));
    if (m.count == 0) m.first_line = t.line_of(r);
    m.sum += v;
    ++m.count;
  }
  return obs;
}

// Level a against baseline b over the observations both have.
Comparison compare_pair(const Observations& obs, const std::vector<std::string>& group, const std::string& a, const std::string& b,
                        int exact_limit) {
  Comparison c;
  c.group = group;
  c.level = a;
  c.baseline = b;
  std::vector<double> diff;
  double sa = 0, sb = 0;
  for (const auto& [id, values] : obs) {
    const auto ia = values.find(a), ib = values.find(b);
    if (ia == values.end() && ib == values.end()) continue;
    if (ia == values.end() || ib == values.end()) {
      ++c.unpaired;
      continue;
    }
    const double va = ia->second.value(), vb = ib->second.value();
    const double d = va - vb;
    diff.push_back(d);
    sa += va;
    sb += vb;
    (d > 0 ? c.wins : d < 0 ? c.losses : c.ties) += 1;
  }
  c.pairs = diff.size();
  c.mean_level = c.pairs ? sa / static_cast<double>(c.pairs) : std::numeric_limits<double>::quiet_NaN();
  c.mean_baseline = c.pairs ? sb / static_cast<double>(c.pairs) : std::numeric_limits<double>::quiet_NaN();
  c.difference = t_interval(diff);
  c.test = wilcoxon_signed_rank(diff, exact_limit);
  return c;
}

// Holm over the group's comparisons (rows from `first`) that have pairs.
void adjust_group(CompareResult& res, std::size_t first) {
  std::vector<double> p;
  std::vector<std::size_t> tested;
  for (std::size_t i = first; i < res.rows.size(); ++i)
    if (res.rows[i].pairs > 0) {
      p.push_back(res.rows[i].test.p);
      tested.push_back(i);
    }
  const std::vector<double> adjusted = holm_adjust(p);
  for (std::size_t j = 0; j < tested.size(); ++j) res.rows[tested[j]].p_holm = adjusted[j];
}

}  // namespace

CompareResult compare_csv(const std::string& path, const CompareOptions& o) {
  const Metric mc = metric_of(o);
  std::vector<std::string> required = {o.factor, mc.column};
  required.insert(required.end(), o.by.begin(), o.by.end());
  required.insert(required.end(), o.keys.begin(), o.keys.end());
  required.insert(required.end(), o.average.begin(), o.average.end());
  const io::CsvTable t = io::CsvTable::read(path, required);
  const auto excluded = [&](const std::string& c) {
    return c == o.factor || c == mc.column || std::find(o.by.begin(), o.by.end(), c) != o.by.end() ||
           std::find(o.average.begin(), o.average.end(), c) != o.average.end();
  };
  CompareResult res;
  if (!o.keys.empty()) {
    for (const auto& k : o.keys)
      if (!excluded(k)) res.keys.push_back(k);
  } else {
    default_keys(t, o, excluded, res);
  }
  std::map<std::vector<std::string>, std::set<std::string>> levels_of_group;
  Grouped obs = observations(t, o, mc, res, levels_of_group);
  if (!o.baseline.empty() && std::none_of(levels_of_group.begin(), levels_of_group.end(),
                                          [&](const auto& g) { return g.second.count(o.baseline) > 0; }))
    throw io::InputError(t.file(), 0, fmt::format("--baseline {}: no row has {} = {}", o.baseline, o.factor, o.baseline));
  for (const auto& [group, levels] : levels_of_group) {
    if (!o.baseline.empty() && !levels.count(o.baseline)) continue;  // a group without the baseline has nothing to compare
    const std::size_t first = res.rows.size();
    for (const auto& a : levels)
      for (const auto& b : levels)
        if (a != b && (!o.baseline.empty() ? b == o.baseline : a > b)) res.rows.push_back(compare_pair(obs[group], group, a, b, o.exact_limit));
    adjust_group(res, first);
  }
  // Nothing paired at all: the key columns tell every observation apart
  // between levels, so no comparison is a test; say which keys were used.
  if (!res.rows.empty() && std::none_of(res.rows.begin(), res.rows.end(), [](const Comparison& c) { return c.pairs > 0; }))
    throw io::InputError(t.file(), 0,
                         fmt::format("no observation has a value under two levels of {} with the same key columns ({}); "
                                     "name the columns that identify an observation with --keys",
                                     o.factor, res.keys.empty() ? std::string("none") : fmt::format("{}", fmt::join(res.keys, ","))));
  return res;
}

namespace {
std::string num(double v, int digits) { return std::isnan(v) ? std::string() : fmt::format("{:.{}f}", v, digits); }
std::string pval(double p) {
  return p < 1e-300 ? std::string("<1e-300") : p < 1e-4 ? fmt::format("{:.2e}", p) : fmt::format("{:.4f}", p);
}
}  // namespace

std::string comparison_csv(const CompareOptions& o, const CompareResult& res) {
  std::vector<std::string> header = o.by;
  for (const char* c : {"factor", "metric", "level", "baseline", "pairs", "unpaired", "mean_level", "mean_baseline",
                        "mean_diff", "ci_low", "ci_high", "wins", "ties", "losses", "w_plus", "w_minus", "p_value",
                        "p_method", "p_holm"})
    header.emplace_back(c);
  std::string out = io::csv_line(header) + "\n";
  for (const Comparison& c : res.rows) {
    std::vector<std::string> cells = c.group;
    for (std::string v : {o.factor, o.metric, c.level, c.baseline, std::to_string(c.pairs), std::to_string(c.unpaired),
                          num(c.mean_level, 6), num(c.mean_baseline, 6), num(c.difference.mean, 6),
                          num(c.difference.low, 6), num(c.difference.high, 6), std::to_string(c.wins),
                          std::to_string(c.ties), std::to_string(c.losses), num(c.test.w_plus, 1),
                          num(c.test.w_minus, 1), c.pairs ? fmt::format("{:.6g}", c.test.p) : std::string(),
                          std::string(!c.pairs ? "" : c.test.exact ? "exact" : "normal"),
                          c.pairs ? fmt::format("{:.6g}", c.p_holm) : std::string()})
      cells.push_back(std::move(v));
    out += io::csv_line(cells) + "\n";
  }
  return out;
}

std::string comparison_table(const CompareOptions& o, const CompareResult& res) {
  std::string out = fmt::format("{} by {}, paired on {}{}{} (difference = level - baseline; 95 % t interval; Wilcoxon "
                                "signed-rank, Holm-adjusted per group)\n",
                                o.metric, o.factor, res.keys.empty() ? std::string("nothing") : fmt::format("{}", fmt::join(res.keys, ",")),
                                res.level_columns.empty() ? std::string()
                                                          : fmt::format(" ({} {} with {})", fmt::join(res.level_columns, ","),
                                                                        res.level_columns.size() == 1 ? "goes" : "go", o.factor),
                                o.average.empty() ? std::string() : fmt::format(", averaged over {}", fmt::join(o.average, ",")));
  std::string by_head;
  for (const auto& b : o.by) by_head += fmt::format("{:<10} ", b);
  out += fmt::format("{}{:<16} {:<16} {:>6} {:>10} {:>24} {:>14} {:>10} {:>10}\n", by_head, "level", "baseline", "pairs",
                     "mean_diff", "95% CI", "win/tie/loss", "p", "p_holm");
  for (const Comparison& c : res.rows) {
    std::string g;
    for (const auto& v : c.group) g += fmt::format("{:<10} ", v);
    out += fmt::format("{}{:<16} {:<16} {:>6} {:>10} {:>24} {:>14} {:>10} {:>10}{}\n", g, c.level, c.baseline, c.pairs,
                       num(c.difference.mean, 5),
                       std::isnan(c.difference.low) ? std::string("-")
                                                    : fmt::format("[{:.5f}, {:.5f}]", c.difference.low, c.difference.high),
                       fmt::format("{}/{}/{}", c.wins, c.ties, c.losses), c.pairs ? pval(c.test.p) : "-",
                       c.pairs ? pval(c.p_holm) : "-",
                       c.unpaired ? fmt::format("  ({} unpaired)", c.unpaired) : std::string());
  }
  return out;
}

}  // namespace graspack::analysis
