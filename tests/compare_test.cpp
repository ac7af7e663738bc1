// graspack compare's statistics against textbook values, and the pairing on
// constructed CSVs whose answers are known.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "graspack/analysis/compare.hpp"
#include "graspack/io/error.hpp"

namespace {
using namespace graspack::analysis;
namespace fs = std::filesystem;

// Darwin's Zea mays data as differences cross - self (Fisher 1935; the
// example of scipy.stats.wilcoxon): W- = 24, exact two-sided p = 1352 / 32768.
TEST(Compare, WilcoxonExactMatchesDarwinsMaize) {
  const std::vector<double> d = {6, 8, 14, 16, 23, 24, 28, 29, 41, -48, 49, 56, 60, -67, 75};
  const SignedRank r = wilcoxon_signed_rank(d);
  EXPECT_TRUE(r.exact);
  EXPECT_EQ(r.n, 15);
  EXPECT_DOUBLE_EQ(r.w_minus, 24);
  EXPECT_DOUBLE_EQ(r.w_plus, 96);
  EXPECT_DOUBLE_EQ(r.p, 0.041259765625);
}

// Hollander & Wolfe's depression scale (R's wilcox.test example, paired):
// V = 40, one-sided p = 0.01953, so two-sided 0.0390625.
TEST(Compare, WilcoxonExactMatchesHollanderWolfe) {
  const std::vector<double> x = {1.83, 0.50, 1.62, 2.48, 1.68, 1.88, 1.55, 3.06, 1.30};
  const std::vector<double> y = {0.878, 0.647, 0.598, 2.05, 1.06, 1.29, 1.06, 3.14, 1.29};
  std::vector<double> d;
  for (std::size_t i = 0; i < x.size(); ++i) d.push_back(x[i] - y[i]);
  const SignedRank r = wilcoxon_signed_rank(d);
  EXPECT_DOUBLE_EQ(r.w_plus, 40);
  EXPECT_DOUBLE_EQ(r.p, 0.0390625);
}

// The normal approximation agrees with the exact distribution where both
// apply (40 distinct magnitudes), and zero differences are dropped.
TEST(Compare, WilcoxonNormalApproximationTracksTheExactTest) {
  std::vector<double> d;
  for (int i = 1; i <= 40; ++i) d.push_back(i % 4 == 0 ? -i : i);  // W- = 220, z = 2.54
  d.push_back(0);
  const SignedRank exact = wilcoxon_signed_rank(d, 50), normal = wilcoxon_signed_rank(d, 10);
  EXPECT_TRUE(exact.exact);
  EXPECT_FALSE(normal.exact);
  EXPECT_EQ(exact.n, 40);
  EXPECT_NEAR(normal.p, exact.p, 0.003);
  EXPECT_LT(exact.p, 0.05);
  // All differences zero: nothing to test.
  EXPECT_DOUBLE_EQ(wilcoxon_signed_rank({0, 0, 0}).p, 1);
}

// Tied magnitudes take their mean rank and the variance its tie correction:
// d = (1, 1, -1, 2, 2, 2, 3): ranks 2, 2, 2, 5, 5, 5, 7; W+ = 26, W- = 2;
// var = 7*8*15/24 - (24 + 24)/48 = 34; z = (26 - 14 - 0.5) / sqrt(34).
TEST(Compare, WilcoxonTiesUseMidranksAndTheTieCorrection) {
  const SignedRank r = wilcoxon_signed_rank({1, 1, -1, 2, 2, 2, 3});
  EXPECT_FALSE(r.exact);
  EXPECT_DOUBLE_EQ(r.w_plus, 26);
  EXPECT_DOUBLE_EQ(r.w_minus, 2);
  EXPECT_NEAR(r.p, std::erfc(11.5 / std::sqrt(34.0) / std::sqrt(2.0)), 1e-12);
}

TEST(Compare, HolmStepDown) {
  const std::vector<double> a = holm_adjust({0.01, 0.04, 0.03, 0.005});
  const std::vector<double> want = {0.03, 0.06, 0.06, 0.02};
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_NEAR(a[i], want[i], 1e-15);
  EXPECT_DOUBLE_EQ(holm_adjust({0.6, 0.9})[1], 1.0);
}

// 1..5: mean 3, s = sqrt(2.5), t(0.975, 4) = 2.776445.
TEST(Compare, StudentTInterval) {
  const MeanInterval m = t_interval({1, 2, 3, 4, 5});
  EXPECT_DOUBLE_EQ(m.mean, 3);
  EXPECT_NEAR(m.high - m.mean, 2.7764451052 * std::sqrt(2.5 / 5), 1e-8);
  EXPECT_NEAR(m.mean - m.low, m.high - m.mean, 1e-12);
  EXPECT_TRUE(std::isnan(t_interval({1}).low));
}

struct Csv {
  fs::path path = fs::temp_directory_path() / ("graspack_compare_test_" + std::to_string(::getpid()) + ".csv");
  explicit Csv(const std::string& text) { std::ofstream(path) << text; }
  ~Csv() { fs::remove(path); }
};

// Two algorithms on four problems under two margin settings: b beats a by
// 0.1 x the problem number without margins and ties it with margins.
TEST(Compare, PairsRowsOnTheirKeysAndReportsPerGroup) {
  std::string text = "class,problem,stream_seed,algorithm,margins,density,plan_us_mean\n";
  for (int p = 1; p <= 4; ++p)
    for (const char* m : {"none", "gripper"}) {
      const double a = 0.5 + 0.01 * p, b = std::string(m) == "none" ? a + 0.1 * p : a;
      text += "BR1," + std::to_string(p) + ",1,a," + m + "," + std::to_string(a) + ",3\n";
      text += "BR1," + std::to_string(p) + ",1,b," + m + "," + std::to_string(b) + ",7\n";
    }
  const Csv csv(text);
  CompareOptions o;
  o.factor = "algorithm";
  o.baseline = "a";
  o.by = {"margins"};
  const CompareResult r = compare_csv(csv.path.string(), o);
  EXPECT_EQ(r.keys, (std::vector<std::string>{"class", "problem", "stream_seed"}));  // plan_us_mean is measured, not a key
  ASSERT_EQ(r.rows.size(), 2u);
  for (const Comparison& c : r.rows) {
    EXPECT_EQ(c.level, "b");
    EXPECT_EQ(c.pairs, 4u);
    EXPECT_EQ(c.unpaired, 0u);
    if (c.group.front() == "none") {
      EXPECT_NEAR(c.difference.mean, 0.25, 1e-9);
      EXPECT_EQ(c.wins, 4);
      EXPECT_DOUBLE_EQ(c.test.p, 0.125);  // 4 wins of 4: 2 / 16
    } else {
      EXPECT_DOUBLE_EQ(c.difference.mean, 0);
      EXPECT_EQ(c.ties, 4);
      EXPECT_DOUBLE_EQ(c.test.p, 1);
    }
  }
  EXPECT_NE(comparison_csv(o, r).find("margins,factor,metric,level,baseline,pairs"), std::string::npos);
}

TEST(Compare, IndicatorMetricsAndUnpairedRows) {
  const Csv csv(
      "planner,object,trial,outcome\n"
      "hough,star,0,success\nantipodal,star,0,success\n"
      "hough,star,1,collision_on_descent\nantipodal,star,1,success\n"
      "hough,star,2,contact_too_short\n");
  CompareOptions o;
  o.factor = "planner";
  o.metric = "outcome=success";
  const CompareResult r = compare_csv(csv.path.string(), o);
  ASSERT_EQ(r.rows.size(), 1u);  // every pair once: hough - antipodal (levels in order)
  const Comparison& c = r.rows.front();
  EXPECT_EQ(c.level, "hough");
  EXPECT_EQ(c.pairs, 2u);
  EXPECT_EQ(c.unpaired, 1u);
  EXPECT_DOUBLE_EQ(c.mean_level, 0.5);
  EXPECT_DOUBLE_EQ(c.mean_baseline, 1.0);
  EXPECT_EQ(c.losses, 1);
  EXPECT_EQ(c.ties, 1);
}

// Ten arrival orders of three problems: averaged over stream_seed, the
// pairs are the three problems and each difference is the mean of its orders.
TEST(Compare, AveragingAwayAKeyPairsTheRemainingObservations) {
  std::string text = "problem,stream_seed,algorithm,density\n";
  for (int p = 1; p <= 3; ++p)
    for (int seed = 1; seed <= 10; ++seed) {
      text += std::to_string(p) + "," + std::to_string(seed) + ",a,0.5\n";
      text += std::to_string(p) + "," + std::to_string(seed) + ",b," + (seed <= 5 ? "0.6" : "0.5") + "\n";
    }
  const Csv csv(text);
  CompareOptions o;
  o.factor = "algorithm";
  o.baseline = "a";
  EXPECT_EQ(compare_csv(csv.path.string(), o).rows.front().pairs, 30u);
  o.average = {"stream_seed"};
  const CompareResult r = compare_csv(csv.path.string(), o);
  EXPECT_EQ(r.keys, (std::vector<std::string>{"problem"}));
  ASSERT_EQ(r.rows.size(), 1u);
  EXPECT_EQ(r.rows.front().pairs, 3u);
  EXPECT_NEAR(r.rows.front().difference.mean, 0.05, 1e-12);
  EXPECT_EQ(r.rows.front().wins, 3);
}

// The tidy-up's safety sweep: the level "errors" sets safety_mm from the
// error level, the level "4" to 4 mm. safety_mm describes the level, so it
// pairs nothing as a key and is left out of the default keys; the tables
// (seed) pair.
TEST(Compare, ASettingThatGoesWithTheLevelIsNoKey) {
  std::string text = "scene,seed,errors,safety,safety_mm,collisions\n";
  for (const char* errors : {"none", "high"})
    for (int k = 0; k < 3; ++k) {
      const std::string keys = std::to_string(k) + "," + std::to_string(k + 1) + "," + errors + ",";
      text += keys + "4,4," + std::to_string(k) + "\n";
      text += keys + "errors," + (std::string(errors) == "none" ? "0" : "6") + "," + std::to_string(k + 1) + "\n";
    }
  const Csv csv(text);
  CompareOptions o;
  o.factor = "safety";
  o.baseline = "4";
  o.metric = "collisions";
  o.by = {"errors"};
  const CompareResult r = compare_csv(csv.path.string(), o);
  EXPECT_EQ(r.keys, (std::vector<std::string>{"scene", "seed"}));
  EXPECT_EQ(r.level_columns, (std::vector<std::string>{"safety_mm"}));
  ASSERT_EQ(r.rows.size(), 2u);
  for (const Comparison& c : r.rows) {
    EXPECT_EQ(c.pairs, 3u);
    EXPECT_DOUBLE_EQ(c.difference.mean, 1);
  }
  EXPECT_NE(comparison_table(o, r).find("paired on scene,seed (safety_mm goes with safety)"), std::string::npos);
}

// Levels run on different problems: the problem names the observation, so it
// stays a key even though each level has one, and nothing pairs, which is an
// error naming the keys rather than a table of empty comparisons.
TEST(Compare, LevelsMeasuredOnDifferentObservationsAreAnError) {
  const Csv csv("problem,stream_seed,algorithm,density\n1,1,a,0.5\n1,2,a,0.6\n2,1,b,0.7\n2,2,b,0.8\n");
  CompareOptions o;
  o.factor = "algorithm";
  try {
    (void)compare_csv(csv.path.string(), o);
    FAIL() << "a comparison without pairs accepted";
  } catch (const graspack::io::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("same key columns (problem,stream_seed)"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("--keys"), std::string::npos) << e.what();
  }
  o.keys = {"stream_seed"};  // the user says the arrival order is the observation
  EXPECT_EQ(compare_csv(csv.path.string(), o).rows.front().pairs, 2u);
}

TEST(Compare, DuplicateObservationsNameTheirLines) {
  const Csv csv("problem,algorithm,density\n1,a,0.5\n1,a,0.6\n1,b,0.7\n");
  CompareOptions o;
  o.factor = "algorithm";
  try {
    (void)compare_csv(csv.path.string(), o);
    FAIL() << "duplicate keys accepted";
  } catch (const graspack::io::InputError& e) {
    EXPECT_EQ(e.line(), 3);
    EXPECT_NE(std::string(e.what()).find("line 2"), std::string::npos) << e.what();
  }
  o.baseline = "c";
  const Csv ok("problem,algorithm,density\n1,a,0.5\n1,b,0.7\n");
  EXPECT_THROW((void)compare_csv(ok.path.string(), o), graspack::io::InputError);
  o.baseline.clear();
  o.metric = "missing";
  EXPECT_THROW((void)compare_csv(ok.path.string(), o), graspack::io::InputError);
}

}  // namespace
