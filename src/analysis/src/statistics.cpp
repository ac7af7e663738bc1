#include "graspack/analysis/statistics.hpp"

#include <algorithm>
#include <boost/math/distributions/normal.hpp>
#include <boost/math/distributions/students_t.hpp>
#include <cmath>
#include <limits>
#include <numeric>

#include "graspack/core/prng.hpp"

namespace graspack::analysis {

SignedRank wilcoxon_signed_rank(const std::vector<double>& differences, int exact_limit) {
  SignedRank r;
  std::vector<double> d;
  for (double x : differences)
    if (x != 0) d.push_back(x);
  r.n = static_cast<int>(d.size());
  if (r.n == 0) return r;
  // Average ranks of |d|; tied magnitudes share their mean rank.
  std::vector<std::size_t> order(d.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return std::fabs(d[a]) < std::fabs(d[b]); });
  double tie_term = 0;  // sum of t^3 - t over groups of tied magnitudes
  bool tied = false;
  for (std::size_t i = 0; i < order.size();) {
    std::size_t j = i;
    while (j + 1 < order.size() && std::fabs(d[order[j + 1]]) == std::fabs(d[order[i]])) ++j;
    const double rank = (static_cast<double>(i) + static_cast<double>(j)) / 2 + 1;
    const auto t = static_cast<double>(j - i + 1);
    if (t > 1) {
      tied = true;
      tie_term += t * t * t - t;
    }
    for (std::size_t k = i; k <= j; ++k) (d[order[k]] > 0 ? r.w_plus : r.w_minus) += rank;
    i = j + 1;
  }
  const double n = r.n;
  if (!tied && r.n <= exact_limit) {
    // The null distribution of W+: every subset of the ranks 1..n equally
    // likely; counts[s] = subsets with rank sum s (exact in a double up to n = 50).
    const int total = r.n * (r.n + 1) / 2;
    std::vector<double> counts(static_cast<std::size_t>(total) + 1, 0);
    counts[0] = 1;
    for (int k = 1; k <= r.n; ++k)
      for (int s = total; s >= k; --s) counts[static_cast<std::size_t>(s)] += counts[static_cast<std::size_t>(s - k)];
    const auto w = static_cast<int>(std::lround(r.w_plus));
    double below = 0, above = 0;
    for (int s = 0; s <= total; ++s) {
      if (s <= w) below += counts[static_cast<std::size_t>(s)];
      if (s >= w) above += counts[static_cast<std::size_t>(s)];
    }
    const double all = std::ldexp(1.0, r.n);
    r.p = std::min(1.0, 2 * std::min(below, above) / all);
    r.exact = true;
    return r;
  }
  r.exact = false;
  const double mean = n * (n + 1) / 4;
  const double var = n * (n + 1) * (2 * n + 1) / 24 - tie_term / 48;
  if (var <= 0) return r;  // p = 1
  const double dev = r.w_plus - mean;
  const double corrected = std::max(0.0, std::fabs(dev) - 0.5);
  const boost::math::normal_distribution<double> normal;
  r.p = std::min(1.0, 2 * boost::math::cdf(boost::math::complement(normal, corrected / std::sqrt(var))));
  return r;
}

std::vector<double> holm_adjust(const std::vector<double>& p) {
  const std::size_t m = p.size();
  std::vector<std::size_t> order(m);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return p[a] < p[b]; });
  std::vector<double> out(m);
  double running = 0;
  for (std::size_t i = 0; i < m; ++i) {
    running = std::max(running, std::min(1.0, static_cast<double>(m - i) * p[order[i]]));
    out[order[i]] = running;
  }
  return out;
}

MeanInterval t_interval(const std::vector<double>& x, double level) {
  MeanInterval r;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  r.low = r.high = nan;
  if (x.empty()) {
    r.mean = nan;
    return r;
  }
  const auto n = static_cast<double>(x.size());
  r.mean = std::accumulate(x.begin(), x.end(), 0.0) / n;
  if (x.size() < 2) return r;
  double ss = 0;
  for (double v : x) ss += (v - r.mean) * (v - r.mean);
  const double se = std::sqrt(ss / (n - 1) / n);
  const boost::math::students_t_distribution<double> t(n - 1);
  const double half = boost::math::quantile(boost::math::complement(t, (1 - level) / 2)) * se;
  r.low = r.mean - half;
  r.high = r.mean + half;
  return r;
}

MeanInterval bootstrap_interval(const std::vector<double>& x, std::uint64_t seed, int resamples, double level) {
  MeanInterval r = t_interval(x, level);  // the mean; NaN bounds below two values
  if (x.size() < 2 || resamples < 1) return r;
  core::SplitMix64 rng(seed);
  std::vector<double> means(static_cast<std::size_t>(resamples));
  for (double& m : means) {
    double sum = 0;
    for (std::size_t i = 0; i < x.size(); ++i) sum += x[rng.below(x.size())];
    m = sum / static_cast<double>(x.size());
  }
  std::sort(means.begin(), means.end());
  const auto at = [&](double q) {  // the q-quantile, linear between order statistics
    const double pos = q * static_cast<double>(means.size() - 1);
    const auto i = static_cast<std::size_t>(pos);
    const double f = pos - static_cast<double>(i);
    return i + 1 < means.size() ? means[i] * (1 - f) + means[i + 1] * f : means[i];
  };
  r.low = at((1 - level) / 2);
  r.high = at(1 - (1 - level) / 2);
  return r;
}

}  // namespace graspack::analysis
