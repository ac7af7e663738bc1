#pragma once
// Paired comparison of one factor's levels in a results CSV: does a
// difference between two objectives (split rules, margin policies, planners,
// noise levels) hold up, or is it order and tie noise?
//
// Rows that agree on every key column except the factor are one observation
// measured under each level (the same problem, stream seed and margins
// packed by two algorithms; the same scene grasped by two planners). For each
// pair of levels, per group of the `by` columns: the mean paired difference
// (level - baseline) with a 95 % Student t interval, Wilcoxon's signed-rank
// test (zero differences dropped; exact below `exact_limit` nonzero
// differences when no magnitudes tie, otherwise the normal approximation
// with tie and continuity correction), Holm's step-down correction over the
// pairs of the group, and wins / ties / losses.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "graspack/analysis/statistics.hpp"

namespace graspack::analysis {

struct CompareOptions {
  std::string factor;               ///< the column whose levels are compared
  std::string metric = "density";   ///< a numeric column, or COLUMN=VALUE: 1 where it holds, else 0
  std::string baseline;             ///< compare every level with this one; empty: every pair of levels
  std::vector<std::string> by;      ///< one table per combination of these columns
  std::vector<std::string> keys;    ///< what pairs rows; empty: the parameter columns graspack writes that the file has
  /// Key columns averaged away before pairing: rows that agree on every other
  /// key are one observation, their mean (e.g. stream_seed: one value per
  /// problem over its arrival orders, so the pairs are independent problems).
  std::vector<std::string> average;
  int exact_limit = 50;
};

struct Comparison {
  std::vector<std::string> group;   ///< the `by` columns' values
  std::string level, baseline;
  std::size_t pairs = 0;            ///< observations under both levels
  std::size_t unpaired = 0;         ///< observations under only one of the two
  double mean_level = 0, mean_baseline = 0;
  MeanInterval difference;          ///< level - baseline
  int wins = 0, ties = 0, losses = 0;  ///< level better (higher), equal, worse
  SignedRank test;
  double p_holm = 1;                ///< Holm over the group's comparisons that have pairs
};

struct CompareResult {
  std::vector<std::string> keys;    ///< the key columns used (the factor and `by` excluded)
  /// Default key columns left out because they take one value per level
  /// (e.g. safety_mm beside the factor safety): they describe the level.
  std::vector<std::string> level_columns;
  std::vector<Comparison> rows;
};

/// Reads `path` (a CSV with a header) and compares. Throws io::InputError for
/// a missing column, a non-numeric metric cell or two rows with the same keys
/// and level (naming file and line), and when no comparison has a single
/// pair (the keys tell every observation apart between levels); rows of
/// failed cells (cell_status failed) are left out.
CompareResult compare_csv(const std::string& path, const CompareOptions& options);

/// Tidy CSV of the comparisons: one row per pair of levels and group.
std::string comparison_csv(const CompareOptions& options, const CompareResult& result);
/// The same as an aligned text table.
std::string comparison_table(const CompareOptions& options, const CompareResult& result);

}  // namespace graspack::analysis
