#include <gtest/gtest.h>

#include <map>

#include <cmath>

#include "graspack/core/prng.hpp"
#include "graspack/packing/knapsack_bound.hpp"
#include "graspack/packing/online_packer.hpp"
#include "graspack/validation/packing_adapter.hpp"
#include "graspack/validation/validator.hpp"

using namespace graspack::validation;
using graspack::packing::Axis;
using graspack::packing::Rect;

namespace {
ItemInput item(double x0, double y0, double x1, double y1, std::string name) {
  return {rectangle(x0, y0, x1, y1), std::nullopt, {}, std::move(name)};
}
// Two 4 x 2 boxes side by side in a 10 x 4 tray, touching along x = 4, with
// the free region to their right: valid.
LayoutInput touching() {
  LayoutInput in;
  in.tray_w = 10;
  in.tray_h = 4;
  in.items = {item(0, 0, 4, 2, "A"), item(4, 0, 8, 2, "B"), item(0, 2, 8, 4, "C")};
  in.check_free_regions = true;
  in.free_regions = {rectangle(8, 0, 10, 4)};
  return in;
}
std::vector<std::string> messages(const Report& r) {
  std::vector<std::string> m;
  for (const auto& v : r.violations) m.push_back(v.message);
  return m;
}
}  // namespace

TEST(Validator, TouchingLayoutIsValidAndDensityIsExact) {
  const Report r = validate(touching());
  EXPECT_TRUE(r.valid()) << ::testing::PrintToString(messages(r));
  EXPECT_EQ(r.density_exact, "4/5");
  EXPECT_DOUBLE_EQ(r.density, 0.8);
}

TEST(Validator, OverlapByOneUnitIsCaught) {
  LayoutInput in = touching();
  in.items[1] = item(3, 0, 7, 2, "B");
  in.free_regions = {rectangle(8, 0, 10, 4), rectangle(7, 0, 10, 2)};
  const Report r = validate(in);
  ASSERT_FALSE(r.valid());
  EXPECT_EQ(r.violations[0].check, Check::items_overlap);
  EXPECT_EQ(r.violations[0].message, "items_overlap: A and B overlap by 2 mm²");
  EXPECT_DOUBLE_EQ(r.violations[0].area_mm2, 2.0);
  // The union, not the sum: (8 + 8 + 16 - 2) / 40.
  EXPECT_EQ(r.density_exact, "3/4");
}

TEST(Validator, ItemPokingOutOfTheTrayIsCaught) {
  LayoutInput in = touching();
  in.check_free_regions = false;
  in.items.push_back(item(9, 3, 11, 5, "D"));
  const Report r = validate(in);
  ASSERT_EQ(r.violations.size(), 1u);
  EXPECT_EQ(r.violations[0].message, "item_outside_tray: D lies 3 mm² outside the tray");
}

TEST(Validator, BlockedJawZoneIsCaught) {
  LayoutInput in;
  in.tray_w = 20;
  in.tray_h = 10;
  // A's jaws close along y: zones of depth 2 below and above it. B sits in the upper one.
  ItemInput a = item(2, 2, 8, 5, "A");
  a.jaw_zones = {rectangle(2, 0, 8, 2), rectangle(2, 5, 8, 7)};
  in.items = {a, item(6, 6, 10, 9, "B")};
  const Report r = validate(in);
  ASSERT_EQ(r.violations.size(), 1u);
  EXPECT_EQ(r.violations[0].check, Check::jaw_zone_blocked);
  EXPECT_EQ(r.violations[0].message, "jaw_zone_blocked: jaw zone 2 of A is blocked by B (2 mm²)");
  // A jaw zone against the wall counts too.
  in.items = {a};
  in.items[0].jaw_zones = {rectangle(2, -1, 8, 1), rectangle(2, 4, 8, 6)};
  in.items[0].footprint = rectangle(2, 1, 8, 4);
  const Report w = validate(in);
  ASSERT_EQ(w.violations.size(), 1u);
  EXPECT_EQ(w.violations[0].message, "jaw_zone_outside_tray: jaw zone 1 of A reaches 6 mm² beyond the tray wall");
}

TEST(Validator, SafetyGapIsCheckedAgainstItemsAndWalls) {
  LayoutInput in;
  in.tray_w = 20;
  in.tray_h = 10;
  // A asks for 2 of clear space all round; B is 1 away from it, and A is 1 from the bottom wall.
  ItemInput a = item(2, 1, 8, 5, "A");
  a.keep_clear = rectangle(0, -1, 10, 7);
  in.items = {a, item(9, 2, 12, 4, "B")};
  const auto m = messages(validate(in));
  ASSERT_EQ(m.size(), 2u);
  EXPECT_EQ(m[0], "too_close: the safety gap of A reaches 10 mm² beyond the tray wall");
  EXPECT_EQ(m[1], "too_close: B reaches 2 mm² into the safety gap of A");
  in.items[1] = item(10, 2, 12, 4, "B");  // exactly at the gap: touching is fine
  in.items[0].keep_clear = rectangle(0, 0, 10, 7);
  EXPECT_TRUE(validate(in).valid());
}

TEST(Validator, FreeRegionCoveringAnItemIsCaught) {
  LayoutInput in = touching();
  in.free_regions = {rectangle(7, 0, 10, 4)};
  const Report r = validate(in);
  const auto m = messages(r);
  ASSERT_EQ(m.size(), 3u) << ::testing::PrintToString(m);
  EXPECT_EQ(m[0], "free_region_covers_item: free region 0 covers 2 mm² of B (with its margins)");
  EXPECT_EQ(m[1], "free_region_covers_item: free region 0 covers 2 mm² of C (with its margins)");
  EXPECT_EQ(m[2], "free_space_invented: free regions cover 4 mm² that is not free, e.g. [7, 8] x [0, 2] mm");
}

TEST(Validator, MissingFreeRegionIsCaught) {
  LayoutInput in = touching();
  in.free_regions = {rectangle(8, 0, 10, 3)};
  const Report r = validate(in);
  ASSERT_EQ(r.violations.size(), 1u);
  EXPECT_EQ(r.violations[0].message,
            "free_space_lost: 2 mm² of free space lies in no free region, e.g. [8, 10] x [3, 4] mm");
}

TEST(Validator, BadPolygonsAreViolationsNotCrashes) {
  LayoutInput in = touching();
  in.items.push_back({{{0, 0}, {2, 2}, {2, 0}, {0, 2}}, std::nullopt, {}, "bowtie"});
  in.items.push_back({{{0, 0}, {NAN, 1}, {1, 1}}, std::nullopt, {}, "nan"});
  const auto m = messages(validate(in));
  ASSERT_EQ(m.size(), 2u);
  EXPECT_EQ(m[0], "bad_polygon: bowtie is not a simple polygon (edges cross or vertices repeat)");
  EXPECT_EQ(m[1], "bad_polygon: nan has a coordinate that is not a finite number");
}

// Square B of side 10 rotated by theta about its corner (10, 0), next to the
// axis-aligned square A = [0,10]^2. Turned towards A by 1e-9 rad (or 1e-15) it
// cuts a sliver of area 5e-8 (5e-14) out of A: too thin for any epsilon test,
// not for exact arithmetic. Turned away, they touch in one point: valid.
TEST(Validator, RotatedSliversAreJudgedExactly) {
  for (double theta : {1e-9, 1e-15}) {
    for (int sign : {+1, -1}) {
      const double t = sign * theta, c = std::cos(t), s = std::sin(t);
      const Polygon b = {{10, 0}, {10 + 10 * c, 10 * s}, {10 + 10 * c - 10 * s, 10 * s + 10 * c}, {10 - 10 * s, 10 * c}};
      LayoutInput in;
      in.tray_w = 30;
      in.tray_h = 30;
      in.items = {item(0, 0, 10, 10, "A"), {b, std::nullopt, {}, "B"}};
      const Report r = validate(in);
      if (sign > 0) {
        ASSERT_EQ(r.violations.size(), 1u) << theta;
        EXPECT_EQ(r.violations[0].check, Check::items_overlap);
        EXPECT_GT(r.violations[0].area_mm2, 0.0);
        EXPECT_LT(r.violations[0].area_mm2, 1e-7);
      } else {
        // Turned away, B dips below y = 0 by 10 sin(theta): it leaves the tray, but never overlaps A.
        for (const auto& v : r.violations) EXPECT_NE(v.check, Check::items_overlap) << v.message;
      }
    }
  }
}


namespace {
/// A random stream for a W x H tray: n items, each side drawn up to half the tray's (length, then width).
std::vector<graspack::packing::ItemBox> random_items(graspack::core::SplitMix64& rng, graspack::packing::Length W,
                                                      graspack::packing::Length H, std::uint64_t n) {
  using graspack::packing::Length;
  std::vector<graspack::packing::ItemBox> items(n);
  for (auto& it : items) {
    it.length = 1 + static_cast<Length>(rng.below(static_cast<std::uint64_t>(W / 2)));
    it.width = 1 + static_cast<Length>(rng.below(static_cast<std::uint64_t>(H / 2)));
  }
  return items;
}
}  // namespace

TEST(Validator, EveryPackerLayoutOnTenThousandRandomStreamsIsValid) {
  using namespace graspack::packing;
  graspack::core::SplitMix64 rng(4);
  int layouts = 0, placements = 0;
  for (int trial = 0; trial < 10000; ++trial) {
    const Length W = 10 + static_cast<Length>(rng.below(40)), H = 10 + static_cast<Length>(rng.below(40));
    const std::vector<ItemBox> items = random_items(rng, W, H, 3 + rng.below(30));
    const Margins m = trial % 2 ? Margins{0.001, 0.001, 0.0} : Margins{0.0, 0.0, trial % 4 == 2 ? 0.001 : 0.0};
    for (Algorithm a : all_algorithms()) {
      for (SplitRule s : {SplitRule::maximal, SplitRule::guillotine}) {
        if (s == SplitRule::guillotine && !a.info().takes_split_rule) continue;
        PackParameters prm;
        prm.algorithm = a;
        prm.split = s;
        prm.margins = m;
        const Layout l = pack_stream(W, H, items, prm, false);
        const Report r = validate(from_layout(l));
        ASSERT_TRUE(r.valid()) << name(a) << "/" << name(s) << " trial " << trial << ": " << r.violations[0].message;
        ASSERT_NEAR(r.density, l.density(), 1e-12);
        ++layouts;
        placements += static_cast<int>(l.placed());
      }
    }
  }
  int variants = 0;  // (algorithm, split) pairs, from the registry
  for (Algorithm a : all_algorithms()) variants += a.info().takes_split_rule ? 2 : 1;
  EXPECT_EQ(layouts, 10000 * variants);
  EXPECT_GT(placements, 500000);
}

TEST(Validator, OfflineGlobalBestFitLayoutsAreValidAndPlaceTheStreamsItems) {
  // Random trays and streams, with and without margins: the global best fit
  // reference is a layout like any other (valid, the paper's margin rule), it
  // places only the stream's items (each size as often as offered, turned or
  // not), and it reaches at least the density of the online rule it runs.
  using namespace graspack::packing;
  graspack::core::SplitMix64 rng(31);
  int layouts = 0, at_least_online = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const Length W = 20 + static_cast<Length>(rng.below(80)), H = 20 + static_cast<Length>(rng.below(80));
    const std::vector<ItemBox> items = random_items(rng, W, H, 3 + rng.below(40));
    const Margins m = trial % 2 ? Margins{0.001 * static_cast<double>(1 + rng.below(3)), 0.001, 0.0} : Margins::none();
    const Layout g = pack_global_best_fit(W, H, items, m);
    const Report r = validate(from_layout(g));
    ASSERT_TRUE(r.valid()) << "trial " << trial << ": " << r.violations[0].message;
    ASSERT_EQ(g.placements.size(), items.size());
    std::map<std::pair<Length, Length>, int> offered, placed;
    for (const auto& it : items) ++offered[{std::min(it.length, it.width), std::max(it.length, it.width)}];
    for (const auto& p : g.placements)
      if (p) ++placed[{std::min(p->item.w, p->item.h), std::max(p->item.w, p->item.h)}];
    for (const auto& [size, n] : placed) EXPECT_LE(n, offered[size]) << "trial " << trial;
    PackParameters online;
    online.algorithm = g.params.algorithm;
    online.margins = m;
    at_least_online += g.density() >= pack_stream(W, H, items, online, false).density();
    ++layouts;
  }
  EXPECT_EQ(layouts, 300);
  EXPECT_GE(at_least_online, 270);  // offline is not always denser, but nearly always
}

TEST(Validator, SeededTieOrdersLeaveEveryLayoutValid) {
  // Few distinct item sizes on small integer trays make exact ties common:
  // every algorithm under three tie seeds (and the policies under the paper's
  // objectives) must still give valid layouts, and the seeds must change
  // layouts where the rule has ties to break (never for shelf first fit).
  using namespace graspack::packing;
  graspack::core::SplitMix64 rng(23);
  std::map<std::string, int> changed;
  for (int trial = 0; trial < 300; ++trial) {
    const Length W = 30 + static_cast<Length>(rng.below(50)), H = 30 + static_cast<Length>(rng.below(50));
    const Length sizes[3] = {1 + static_cast<Length>(rng.below(10)), 1 + static_cast<Length>(rng.below(10)),
                             1 + static_cast<Length>(rng.below(10))};
    std::vector<ItemBox> items(5 + rng.below(40));
    for (auto& it : items) it = {sizes[rng.below(3)], sizes[rng.below(3)]};
    for (const Algorithm& a : all_algorithms())
      for (const bool margins : {false, true}) {
        PackParameters prm;
        prm.algorithm = a;
        if (margins) {
          if (!a.info().takes_policies) continue;
          prm.margins = Margins{0.001, 0.001, 0.0};
          prm.margins.policy = static_cast<MarginPolicy>(trial % 3);
          prm.margins.jaw_length_mm = 0.003;
          prm.margins.max_opening_mm = 0.02;
          prm.margins.free_jaw_axis = trial % 2 == 1;
        }
        const Layout base = pack_stream(W, H, items, prm, false);
        for (std::uint64_t seed : {1, 2, 3}) {
          prm.tie_seed = seed;
          const Layout l = pack_stream(W, H, items, prm, false);
          const Report r = validate(from_layout(l));
          ASSERT_TRUE(r.valid()) << a.name() << " tie seed " << seed << " trial " << trial << ": " << r.violations[0].message;
          for (std::size_t i = 0; i < l.placements.size(); ++i)
            if (l.placements[i].has_value() != base.placements[i].has_value() ||
                (l.placements[i] && l.placements[i]->item != base.placements[i]->item)) {
              ++changed[std::string(a.name())];
              break;
            }
        }
      }
  }
  for (const Algorithm& a : all_algorithms()) {  // what each algorithm declares
    if (!a.info().breaks_ties) EXPECT_EQ(changed[std::string(a.name())], 0) << a.name();
    else EXPECT_GT(changed[std::string(a.name())], 20) << a.name();
  }
}

TEST(Validator, EveryMarginPolicyLayoutOnRandomStreamsIsValid) {
  // Random trays, items, margins, jaw lengths and openings (micrometres),
  // every policy x jaw-axis rule x paper objective: the validator checks the
  // zones each policy promises, and sharing must actually happen.
  using namespace graspack::packing;
  graspack::core::SplitMix64 rng(16);
  int layouts = 0, shared_strips = 0;
  for (int trial = 0; trial < 1500; ++trial) {
    const Length W = 20 + static_cast<Length>(rng.below(60)), H = 20 + static_cast<Length>(rng.below(60));
    const std::vector<ItemBox> items = random_items(rng, W, H, 3 + rng.below(25));
    Margins m{0.001 * static_cast<double>(1 + rng.below(4)), 0.001 * static_cast<double>(rng.below(3)),
              0.001 * static_cast<double>(rng.below(3))};
    m.jaw_length_mm = 0.001 * static_cast<double>(1 + rng.below(12));
    m.max_opening_mm = 0.001 * static_cast<double>(5 + rng.below(40));
    for (MarginPolicy policy : {MarginPolicy::paper, MarginPolicy::shared, MarginPolicy::jaws, MarginPolicy::jaws_outer})
      for (bool free_axis : {false, true})
        for (const Algorithm alg : all_algorithms()) {
          if (!alg.info().takes_policies) continue;
          const std::string a(alg.name());
          PackParameters prm;
          prm.algorithm = alg;
          prm.margins = m;
          prm.margins.policy = policy;
          prm.margins.free_jaw_axis = free_axis;
          const Layout l = pack_stream(W, H, items, prm, false);
          const Report r = validate(from_layout(l));
          ASSERT_TRUE(r.valid()) << a << " " << name(policy) << (free_axis ? " free" : "") << " trial " << trial << ": "
                                 << r.violations[0].message;
          ASSERT_NEAR(r.density, l.density(), 1e-12);
          ++layouts;
          if (policy == MarginPolicy::paper) continue;
          std::vector<Rect> zones;
          for (const auto& p : l.placements)
            if (p)
              for (const Rect& z : jaw_zones(p->item, p->jaw_axis, prm.margins, W, H)) {
                shared_strips += std::any_of(zones.begin(), zones.end(), [&](const Rect& o) { return o.overlaps(z); });
                zones.push_back(z);
              }
        }
  }
  EXPECT_EQ(layouts, 1500 * 4 * 2 * 3);
  EXPECT_GT(shared_strips, 1000);
}

TEST(Validator, TheMarginLpBoundHoldsForEveryLayoutAndIsExactOnUniformItems) {
  using namespace graspack::packing;
  // 30 squares of 2 x 2 in a 10 x 10 tray, jaw zones 1 deep: each needs 2 x 4
  // of tray, so at most 12.5 of them by area, 50 % of the tray.
  Margins m{0.001, 0.0, 0.0};
  EXPECT_DOUBLE_EQ(margin_lp_bound(10, 10, std::vector<ItemBox>(30, ItemBox{2, 2}), m), 0.5);
  EXPECT_DOUBLE_EQ(margin_lp_bound(10, 10, std::vector<ItemBox>(30, ItemBox{2, 2}), Margins::none()), 1.0);
  // An item whose enlarged box fits the tray in neither orientation counts for nothing.
  EXPECT_DOUBLE_EQ(margin_lp_bound(10, 10, {ItemBox{9, 9}}, m), 0.0);
  // No layout, online or offline, beats it.
  graspack::core::SplitMix64 rng(41);
  for (int trial = 0; trial < 200; ++trial) {
    const Length W = 20 + static_cast<Length>(rng.below(80)), H = 20 + static_cast<Length>(rng.below(80));
    const std::vector<ItemBox> items = random_items(rng, W, H, 3 + rng.below(40));
    const Margins mm{0.001 * static_cast<double>(rng.below(4)), 0.001 * static_cast<double>(rng.below(2)),
                     0.001 * static_cast<double>(rng.below(2))};
    const double bound = margin_lp_bound(W, H, items, mm);
    EXPECT_LE(pack_global_best_fit(W, H, items, mm).density(), bound + 1e-12) << "trial " << trial;
    for (const Algorithm& a : all_algorithms()) {
      PackParameters p;
      p.algorithm = a;
      p.margins = mm;
      EXPECT_LE(pack_stream(W, H, items, p, false).density(), bound + 1e-12) << a.name() << " trial " << trial;
    }
  }
}

TEST(Validator, TheKnapsackBoundIsTighterThanAreaAndOptimalWhenALayoutReachesIt) {
  using namespace graspack::packing;
  // Four 6 x 6 squares in a 10 x 10 tray: area allows all of them (100 %),
  // but each strip holds one square's 6 of its 10, so the LP allows 10/6 of a
  // square (60 %) and the integer program one (36 %), which a layout reaches.
  const KnapsackBound b = knapsack_bound(10, 10, std::vector<ItemBox>(4, ItemBox{6, 6}), Margins::none());
  EXPECT_DOUBLE_EQ(b.lp_density, 0.6);
  EXPECT_NEAR(b.density, 0.36, 1e-12);
  EXPECT_NEAR(b.layout_density, 0.36, 1e-12);
  EXPECT_EQ(b.status, BoundStatus::optimal);
  // Rotation: a 10 x 2 item fills a 2 x 10 tray turned.
  EXPECT_NEAR(knapsack_bound(2, 10, {ItemBox{10, 2}}, Margins::none()).density, 1.0, 1e-12);
  // An item that fits in neither orientation counts for nothing.
  EXPECT_EQ(knapsack_bound(10, 10, {ItemBox{11, 3}}, Margins::none()).density, 0.0);
  // Lengths without a common unit are rounded down to at most max_units
  // nodes: looser, still a bound (one 600,001 x 600,001 fits a 1,000,003 tray).
  const KnapsackBound coarse = knapsack_bound(1'000'003, 1'000'003, std::vector<ItemBox>(4, ItemBox{600'001, 600'001}),
                                              Margins::none());
  EXPECT_GE(coarse.density, coarse.layout_density - 1e-12);
  EXPECT_LT(coarse.density, 0.7);
  // The zones of the shared and jaws policies may overlap: not its model.
  Margins shared{0.001, 0.0, 0.0};
  shared.policy = MarginPolicy::shared;
  EXPECT_THROW(knapsack_bound(10, 10, {ItemBox{2, 2}}, shared), std::invalid_argument);
}

TEST(Validator, NoLayoutBeatsTheKnapsackBoundAndItIsNeverLooserThanTheAreaLp) {
  using namespace graspack::packing;
  graspack::core::SplitMix64 rng(43);
  int tighter = 0, stopped = 0;
  BoundParameters few;  // stopped searches must bound too
  few.node_limit = 20;
  for (int trial = 0; trial < 120; ++trial) {
    const Length W = 20 + static_cast<Length>(rng.below(80)), H = 20 + static_cast<Length>(rng.below(80));
    const std::vector<ItemBox> items = random_items(rng, W, H, 3 + rng.below(20));
    const Margins mm{0.001 * static_cast<double>(rng.below(4)), 0.001 * static_cast<double>(rng.below(2)),
                     0.001 * static_cast<double>(rng.below(2))};
    const KnapsackBound b = knapsack_bound(W, H, items, mm, few);
    stopped += b.status == BoundStatus::time_out;
    EXPECT_LE(b.density, b.lp_density + 1e-9) << "trial " << trial;
    // The strips hold at most the tray's area of enlarged boxes: the area LP's constraint and more.
    EXPECT_LE(b.lp_density, margin_lp_bound(W, H, items, mm) + 1e-9) << "trial " << trial;
    tighter += b.density < margin_lp_bound(W, H, items, mm) - 0.01;
    EXPECT_LE(b.layout_density, b.density + 1e-9) << "trial " << trial;
    EXPECT_EQ(b.status == BoundStatus::optimal, b.layout_density >= b.density - 1e-9) << "trial " << trial;
    for (const Algorithm& a : all_algorithms()) {
      PackParameters p;
      p.algorithm = a;
      p.margins = mm;
      EXPECT_LE(pack_stream(W, H, items, p, false).density(), b.density + 1e-9) << a.name() << " trial " << trial;
    }
  }
  EXPECT_GT(tighter, 40);  // it says something the area LP does not
  EXPECT_GT(stopped, 10);
}
