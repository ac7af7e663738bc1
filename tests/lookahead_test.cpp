// Delivery with lookahead (packing/lookahead.hpp): K = 1 is the online
// planner, every layout is exactly valid under every margin policy, and a
// window of the next arrivals packs denser than none.
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <set>
#include <string>
#include <vector>

#include "graspack/core/prng.hpp"
#include "graspack/instances/br_generator.hpp"
#include "graspack/instances/stream.hpp"
#include "graspack/packing/lookahead.hpp"
#include "graspack/packing/objective.hpp"
#include "graspack/packing/zone_bound.hpp"
#include "graspack/validation/packing_adapter.hpp"
#include "graspack/validation/validator.hpp"

using namespace graspack::packing;

namespace {

std::vector<ItemBox> br_stream(int cls, int problem, std::uint64_t seed = 1) {
  namespace in = graspack::instances;
  const in::ItemStream s =
      in::make_stream(in::generate_br_problem(cls, problem), in::BrClass::name(cls), in::StreamOrder::shuffled, seed);
  std::vector<ItemBox> out;
  for (const auto& it : s.items) out.push_back({it.length_um, it.width_um});
  return out;
}

constexpr Length kTrayW = 587'000, kTrayH = 233'000;

/// The settings each test runs: no margins, the gripper's under the paper's
/// policy, and under jaws_outer with a free jaw axis (the best policy).
std::vector<Margins> margin_settings() {
  Margins gripper{8, 2, 0};
  Margins outer = gripper;
  outer.policy = MarginPolicy::jaws_outer;
  outer.free_jaw_axis = true;
  return {Margins::none(), gripper, outer};
}

PackParameters params(const char* algorithm, const Margins& m) {
  PackParameters p;
  p.algorithm = Algorithm::named(algorithm);
  p.margins = m;
  return p;
}

void expect_same_layout(const Layout& a, const Layout& b, const std::string& what) {
  ASSERT_EQ(a.placements.size(), b.placements.size()) << what;
  for (std::size_t i = 0; i < a.placements.size(); ++i) {
    ASSERT_EQ(a.placements[i].has_value(), b.placements[i].has_value()) << what << " item " << i;
    if (!a.placements[i]) continue;
    EXPECT_EQ(a.placements[i]->item, b.placements[i]->item) << what << " item " << i;
    EXPECT_EQ(a.placements[i]->jaw_axis, b.placements[i]->jaw_axis) << what << " item " << i;
    EXPECT_EQ(a.placements[i]->region_index, b.placements[i]->region_index) << what << " item " << i;
  }
  EXPECT_EQ(a.free_regions, b.free_regions) << what;
  EXPECT_EQ(a.free_regions_max, b.free_regions_max) << what;
  EXPECT_EQ(a.offered, b.offered) << what;
  EXPECT_TRUE(b.order.empty()) << what;
}

}  // namespace

TEST(Lookahead, OneItemIsTheOnlinePlanner) {
  for (int cls = 1; cls <= 7; ++cls)
    for (const char* alg : {"firstfit", "bestfitVol", "bestfitDist"})
      for (const Margins& m : margin_settings())
        for (const LookaheadRule rule : {LookaheadRule::greedy, LookaheadRule::rollout}) {
          const auto items = br_stream(cls, 3);
          PackParameters p = params(alg, m);
          const std::string what = std::string(alg) + " BR" + std::to_string(cls) + " " + std::string(name(m.policy)) +
                                   " " + std::string(name(rule));
          expect_same_layout(pack_stream(kTrayW, kTrayH, items, p, false), pack_lookahead(kTrayW, kTrayH, items, p, {1, rule}),
                             what);
          p.stop_at_first_reject = true;
          expect_same_layout(pack_stream(kTrayW, kTrayH, items, p, false), pack_lookahead(kTrayW, kTrayH, items, p, {1, rule}),
                             what + " stop at first reject");
        }
}

TEST(Lookahead, EveryLayoutIsExactlyValidAndPlacesEachItemOnce) {
  graspack::core::SplitMix64 rng(44);
  int layouts = 0, reordered = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const auto items = br_stream(1 + trial % 7, 1 + trial / 7, 1 + rng.below(5));
    for (const Margins& m : margin_settings())
      for (const std::size_t k : {2, 5, 10})
        for (const LookaheadRule rule : {LookaheadRule::greedy, LookaheadRule::rollout}) {
          if (rule == LookaheadRule::rollout && k == 10 && trial % 4) continue;  // the slowest, on a quarter
          const PackParameters p = params(trial % 2 ? "bestfitDist" : "bestfitVol", m);
          const Layout l = pack_lookahead(kTrayW, kTrayH, items, p, {k, rule});
          const graspack::validation::Report r = graspack::validation::validate(graspack::validation::from_layout(l));
          ASSERT_TRUE(r.valid()) << "trial " << trial << " K " << k << ": " << r.violations[0].message;
          ASSERT_EQ(l.placements.size(), items.size());
          std::set<std::size_t> order(l.order.begin(), l.order.end());
          if (!l.order.empty()) {
            EXPECT_EQ(order.size(), l.order.size());  // each placed once
            EXPECT_EQ(l.order.size(), l.placed());
            for (const std::size_t i : l.order) EXPECT_TRUE(l.placements[i].has_value());
            ++reordered;
          }
          ++layouts;
        }
  }
  EXPECT_GT(reordered, layouts / 2);  // the window is used
}

TEST(Lookahead, AWindowPacksDenserThanNone) {
  // BR1-BR7, ten problems each: the mean density grows with the window,
  // and a rollout packs denser than greedy.
  for (const Margins& m : {margin_settings()[0], margin_settings()[2]}) {
    double online = 0, k2 = 0, k5 = 0, rollout5 = 0;
    for (int cls = 1; cls <= 7; ++cls)
      for (int problem = 1; problem <= 10; ++problem) {
        const auto items = br_stream(cls, problem);
        const PackParameters p = params("bestfitDist", m);
        online += pack_stream(kTrayW, kTrayH, items, p, false).density();
        k2 += pack_lookahead(kTrayW, kTrayH, items, p, {2, LookaheadRule::greedy}).density();
        k5 += pack_lookahead(kTrayW, kTrayH, items, p, {5, LookaheadRule::greedy}).density();
        rollout5 += pack_lookahead(kTrayW, kTrayH, items, p, {5, LookaheadRule::rollout}).density();
      }
    EXPECT_GT(k2, online) << name(m.policy);
    EXPECT_GT(k5, k2) << name(m.policy);
    // The rollout values the space a step leaves for arrivals like the
    // ones seen, which greedy cannot see (BR1-BR7: +1.2 to +1.5 points).
    EXPECT_GT(rollout5, k5 + 70 * 0.005) << name(m.policy);
  }
}

TEST(Lookahead, AnObjectiveOfOnesOwnComparesTheWindowsItems) {
  // Leftmost first: with the whole stream visible, the first item placed is
  // one the objective puts at x = 0, and a constant objective leaves the
  // choice to the larger footprint.
  const auto items = br_stream(3, 2);
  PackParameters p = params("bestfitDist", Margins::none());
  p.objective = make_objective([](const PlacementCandidate&) { return Score(0.0); });
  p.objective_name = "constant";
  const Layout l = pack_lookahead(kTrayW, kTrayH, items, p, {items.size() < 64 ? items.size() : 64});
  ASSERT_FALSE(l.order.empty());
  const std::size_t first = l.order.front();
  const Area first_area = l.placements[first]->item.area();
  for (std::size_t i = 0; i < std::min<std::size_t>(items.size(), 64); ++i)
    EXPECT_GE(first_area, items[i].length * items[i].width) << "item " << i;
}

TEST(Lookahead, RefusesAlgorithmsWithoutAnObjectiveAndBadWindows) {
  const auto items = br_stream(1, 1);
  EXPECT_THROW(pack_lookahead(kTrayW, kTrayH, items, params("maxrects_bssf", Margins::none()), {3}), std::invalid_argument);
  EXPECT_THROW(pack_lookahead(kTrayW, kTrayH, items, params("bestfitDist", Margins::none()), {0}), std::invalid_argument);
  EXPECT_THROW(pack_lookahead(kTrayW, kTrayH, items, params("bestfitDist", Margins::none()), {Lookahead::kMaxWindow + 1}),
               std::invalid_argument);
}

TEST(Lookahead, TheWholeStreamVisibleIsTheOfflineReferenceUnderEveryPolicy) {
  // pack_global_greedy (offline_global beyond the paper's policy): exactly
  // valid, and on average denser than any window the tests try.
  double offline = 0, k10 = 0;
  for (int cls = 1; cls <= 7; ++cls)
    for (const Margins& m : margin_settings()) {
      const auto items = br_stream(cls, 4);
      const Layout g = pack_global_greedy(kTrayW, kTrayH, items, m);
      const graspack::validation::Report r = graspack::validation::validate(graspack::validation::from_layout(g));
      ASSERT_TRUE(r.valid()) << "BR" << cls << " " << name(m.policy) << ": " << r.violations[0].message;
      offline += g.density();
      k10 += pack_lookahead(kTrayW, kTrayH, items, params("bestfitDist", m), {10}).density();
    }
  EXPECT_GT(offline, k10);
}

TEST(ZoneBound, NoLayoutUnderAPolicyWithSharedZonesBeatsIt) {
  // Random trays, items and margins (micrometres) under shared, jaws and
  // jaws_outer, fixed and free jaw axis: online, a window of 5 and the whole
  // stream visible all stay at or under zone_lp_bound; it is below the area
  // bound where zones take room, and exact for one item that fits.
  graspack::core::SplitMix64 rng(45);
  int layouts = 0, below_area = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const Length W = 20 + static_cast<Length>(rng.below(60)), H = 20 + static_cast<Length>(rng.below(60));
    std::vector<ItemBox> items(3 + rng.below(25));
    for (auto& it : items)
      it = {1 + static_cast<Length>(rng.below(static_cast<std::uint64_t>(W / 2))),
            1 + static_cast<Length>(rng.below(static_cast<std::uint64_t>(H / 2)))};
    Margins m{0.001 * static_cast<double>(1 + rng.below(4)), 0.001 * static_cast<double>(rng.below(3)), 0.0};
    m.jaw_length_mm = 0.001 * static_cast<double>(1 + rng.below(12));
    m.max_opening_mm = 0.001 * static_cast<double>(5 + rng.below(40));
    for (const MarginPolicy policy : {MarginPolicy::shared, MarginPolicy::jaws, MarginPolicy::jaws_outer})
      for (const bool free_axis : {false, true}) {
        m.policy = policy;
        m.free_jaw_axis = free_axis;
        const double bound = zone_lp_bound(W, H, items, m);
        const PackParameters p = params(trial % 2 ? "bestfitDist" : "firstfit", m);
        for (const Layout& l : {pack_stream(W, H, items, p, false), pack_lookahead(W, H, items, p, {5}),
                                pack_global_greedy(W, H, items, m)}) {
          ASSERT_LE(l.density(), bound + 1e-12) << "trial " << trial << " " << name(policy) << (free_axis ? " free" : "");
          ++layouts;
        }
        double area = 0;
        for (const auto& it : items) area += static_cast<double>(it.length * it.width);
        below_area += bound < std::min(1.0, area / static_cast<double>(W * H)) - 1e-9;
      }
  }
  EXPECT_EQ(layouts, 300 * 3 * 2 * 3);
  EXPECT_GT(below_area, 300);
  Margins one{8, 2, 0};
  one.policy = MarginPolicy::shared;
  EXPECT_DOUBLE_EQ(zone_lp_bound(kTrayW, kTrayH, {ItemBox{100'000, 50'000}}, one),
                   100'000.0 * 50'000.0 / (static_cast<double>(kTrayW) * kTrayH));
}
