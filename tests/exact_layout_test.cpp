// Exact layouts of small streams (packing/exact_layout.hpp): the optimum
// is a valid layout, no heuristic beats it, and no bound falls below it,
// under every margin policy with a fixed and a free jaw axis.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "graspack/core/prng.hpp"
#include "graspack/packing/exact_layout.hpp"
#include "graspack/packing/knapsack_bound.hpp"
#include "graspack/packing/lookahead.hpp"
#include "graspack/packing/zone_bound.hpp"
#include "graspack/validation/packing_adapter.hpp"
#include "graspack/validation/validator.hpp"

using namespace graspack::packing;

namespace {

PackParameters params(const char* algorithm, const Margins& m) {
  PackParameters p;
  p.algorithm = Algorithm::named(algorithm);
  p.margins = m;
  return p;
}

/// The densest of the heuristics graspack has for margins `m`.
double best_heuristic(Length W, Length H, const std::vector<ItemBox>& items, const Margins& m) {
  double best = pack_global_greedy(W, H, items, m).density();
  for (const char* a : {"firstfit", "bestfitVol", "bestfitDist"}) {
    best = std::max(best, pack_stream(W, H, items, params(a, m), false).density());
    best = std::max(best, pack_lookahead(W, H, items, params(a, m), {3, LookaheadRule::rollout}).density());
  }
  return best;
}

std::string what(int trial, const Margins& m) {
  return "trial " + std::to_string(trial) + " " + std::string(name(m.policy)) + (m.free_jaw_axis ? " free axis" : "");
}

}  // namespace

TEST(ExactLayout, TheOptimumIsValidAndNeitherAHeuristicNorABoundCrossesIt) {
  // Random trays and 4-6 items (micrometres) under every policy, fixed and
  // free jaw axis, with and without a safety margin: the optimum validates
  // exactly, is at least every heuristic's layout and at most every bound.
  // The optimum beats every heuristic in 74 of the 320 cases and the zone
  // bound is above it in 104: the test would see a search or a bound that
  // is wrong either way. Every third trial repeats sizes, which the search
  // orders (interchangeable items).
  graspack::core::SplitMix64 rng(44);
  int solved = 0, beats_heuristics = 0, bound_tight = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const Length W = 12 + static_cast<Length>(rng.below(20)), H = 12 + static_cast<Length>(rng.below(20));
    std::vector<ItemBox> items(4 + rng.below(3));
    for (std::size_t i = 0; i < items.size(); ++i)  // every third trial repeats sizes, as BR streams do
      items[i] = i > 0 && trial % 3 == 1 && rng.below(2) ? items[i - 1]
                 : ItemBox{2 + static_cast<Length>(rng.below(static_cast<std::uint64_t>(W / 2))),
                           2 + static_cast<Length>(rng.below(static_cast<std::uint64_t>(H / 2)))};
    Margins m{0.001 * static_cast<double>(1 + rng.below(2)), 0.001 * static_cast<double>(rng.below(2)),
              0.001 * static_cast<double>(trial % 3 == 2)};
    m.jaw_length_mm = 0.001 * static_cast<double>(1 + rng.below(4));
    m.max_opening_mm = 0.001 * static_cast<double>(6 + rng.below(12));
    for (const MarginPolicy policy : {MarginPolicy::paper, MarginPolicy::shared, MarginPolicy::jaws, MarginPolicy::jaws_outer})
      for (const bool free_axis : {false, true}) {
        m.policy = policy;
        m.free_jaw_axis = free_axis;
        const ExactLayout exact = solve_exact_layout(W, H, items, m);
        ASSERT_TRUE(exact.optimal) << what(trial, m);
        const graspack::validation::Report r = graspack::validation::validate(graspack::validation::from_layout(exact.layout));
        ASSERT_TRUE(r.valid()) << what(trial, m) << ": " << r.violations[0].message;
        const double opt = exact.layout.density();
        EXPECT_NEAR(exact.bound, opt, 1e-9) << what(trial, m);
        const double heuristic = best_heuristic(W, H, items, m);
        ASSERT_GE(opt, heuristic - 1e-12) << what(trial, m);
        beats_heuristics += opt > heuristic + 1e-12;
        const double bound = zone_lp_bound(W, H, items, m);
        ASSERT_LE(opt, bound + 1e-12) << what(trial, m);
        if (policy == MarginPolicy::paper && !free_axis && m.safety_mm == 0) {
          ASSERT_LE(opt, knapsack_bound(W, H, items, m).density + 1e-9) << what(trial, m);
        }
        bound_tight += bound < opt + 1e-9;
        ++solved;
      }
  }
  EXPECT_EQ(solved, 40 * 8);
  EXPECT_GT(beats_heuristics, solved / 10);
  EXPECT_LT(bound_tight, solved - solved / 10);
}

TEST(ExactLayout, ShapesTheRulesAllow) {
  // A 10 x 4 tray, no margins: two 4 x 4 and one 4 x 2 item fill it only
  // with the last turned upright.
  const ExactLayout fill = solve_exact_layout(10, 4, {{4, 4}, {4, 4}, {4, 2}}, Margins::none());
  EXPECT_TRUE(fill.optimal);
  EXPECT_DOUBLE_EQ(fill.layout.density(), 1.0);
  ASSERT_TRUE(fill.layout.placements[2]);
  EXPECT_TRUE(fill.layout.placements[2]->rotated);
  // Zones one deep along y (the jaws close across the 2 mm side): two 4 x 2
  // items take 4 x 4 each, side by side or stacked.
  Margins zones{0.001, 0.0, 0.0};
  zones.policy = MarginPolicy::shared;
  EXPECT_DOUBLE_EQ(solve_exact_layout(8, 4, {{4, 2}, {4, 2}}, zones).layout.density(), 0.5);
  EXPECT_DOUBLE_EQ(solve_exact_layout(4, 8, {{4, 2}, {4, 2}}, zones).layout.density(), 0.5);
  // Shared zones between two stacked items: 4 x 2, zone 1, in a 4 x 7 tray.
  EXPECT_DOUBLE_EQ(solve_exact_layout(4, 7, {{4, 2}, {4, 2}}, zones).layout.density(), 16.0 / 28.0);
  zones.policy = MarginPolicy::paper;
  EXPECT_DOUBLE_EQ(solve_exact_layout(4, 7, {{4, 2}, {4, 2}}, zones).layout.density(), 8.0 / 28.0);
}

TEST(ExactLayout, RefusesWhatItCannotSolve) {
  EXPECT_THROW(solve_exact_layout(10, 10, std::vector<ItemBox>(9, {1, 1}), Margins::none()), std::invalid_argument);
  EXPECT_THROW(solve_exact_layout(10, 10, {{1, 1}}, Margins::none(), {0, 1.0}), std::invalid_argument);
  EXPECT_THROW(solve_exact_layout(10, 10, {{1, 1}}, Margins::none(), {10, 0.0}), std::invalid_argument);
  // Stopped by its node limit, it says so and bounds the optimum by the
  // densest item set not yet ruled out; the same limit stops it alike.
  const std::vector<ItemBox> hard{{10, 8}, {6, 3}, {3, 6}, {4, 5}};
  Margins zones{0.002, 0.0, 0.0};
  zones.policy = MarginPolicy::shared;
  const ExactLayout full = solve_exact_layout(20, 14, hard, zones);
  ASSERT_TRUE(full.optimal);
  const ExactLayout cut = solve_exact_layout(20, 14, hard, zones, {full.nodes / 2, 60.0});
  EXPECT_FALSE(cut.optimal);
  EXPECT_GE(cut.bound, full.bound);
  EXPECT_EQ(cut.nodes, solve_exact_layout(20, 14, hard, zones, {full.nodes / 2, 60.0}).nodes);
  const ExactLayout none = solve_exact_layout(10, 10, {}, Margins::none());
  EXPECT_TRUE(none.optimal);
  EXPECT_EQ(none.layout.density(), 0.0);
}
