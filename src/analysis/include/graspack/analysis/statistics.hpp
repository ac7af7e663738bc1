#pragma once
// The statistics graspack's comparisons and summaries use: Wilcoxon's
// signed-rank test, Holm's step-down correction, Student t intervals and a
// seeded percentile bootstrap. The t and normal distributions are
// Boost.Math's; the bootstrap draws from graspack's portable SplitMix64, so
// an interval is the same on every machine.
#include <cstdint>
#include <vector>

namespace graspack::analysis {

struct SignedRank {
  int n = 0;                       ///< nonzero differences (the ones ranked)
  double w_plus = 0, w_minus = 0;  ///< rank sums of the positive and the negative differences
  double p = 1;                    ///< two-sided p-value
  bool exact = true;               ///< exact null distribution (else the normal approximation)
};
SignedRank wilcoxon_signed_rank(const std::vector<double>& differences, int exact_limit = 50);

/// Holm's step-down adjusted p-values, in the order given.
std::vector<double> holm_adjust(const std::vector<double>& p);

struct MeanInterval {
  double mean = 0, low = 0, high = 0;  ///< NaN bounds for fewer than two values
};
/// The mean with its Student t confidence interval at `level`.
MeanInterval t_interval(const std::vector<double>& x, double level = 0.95);

/// The mean with a percentile bootstrap interval at `level`: `resamples`
/// resamples of x with replacement drawn from SplitMix64(seed), so the same
/// values and seed give the same interval on every machine.
MeanInterval bootstrap_interval(const std::vector<double>& x, std::uint64_t seed, int resamples = 2000,
                                double level = 0.95);

}  // namespace graspack::analysis
