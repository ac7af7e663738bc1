// The objective as an extension point (graspack/packing/objective.hpp): an
// objective of one's own goes through the same planner, split rules and
// margin policies as the built-ins, so the built-ins written as objectives
// must choose exactly what their specialised scans choose; compositions and
// bad scores behave as documented; registered objectives pack valid layouts.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "graspack/core/prng.hpp"
#include "graspack/packing/objective.hpp"
#include "graspack/packing/online_packer.hpp"
#include "graspack/validation/packing_adapter.hpp"
#include "graspack/validation/validator.hpp"

using namespace graspack::packing;

namespace {

Algorithm generic(Objective o, const char* name) {
  static const Algorithm fd = register_objective("generic_bestfitDist", builtin_objective(Objective::bestfitDist), "test");
  static const Algorithm fv = register_objective("generic_bestfitVol", builtin_objective(Objective::bestfitVol), "test");
  static const Algorithm ff = register_objective("generic_firstfit", builtin_objective(Objective::firstfit), "test");
  (void)name;
  return o == Objective::bestfitDist ? fd : o == Objective::bestfitVol ? fv : ff;
}

struct Setting {
  Margins margins;
  SplitRule split;
  std::uint64_t tie_seed;
};

std::vector<Setting> settings() {
  std::vector<Setting> out;
  for (const std::uint64_t tie : {std::uint64_t{0}, std::uint64_t{7}}) {
    for (const SplitRule s : {SplitRule::maximal, SplitRule::guillotine}) out.push_back({Margins{}, s, tie});
    out.push_back({Margins{0.002, 0.001, 0.0}, SplitRule::guillotine, tie});
    for (const MarginPolicy p : {MarginPolicy::paper, MarginPolicy::shared, MarginPolicy::jaws, MarginPolicy::jaws_outer})
      for (const bool free_axis : {false, true}) {
        Margins m{0.002, 0.001, 0.001};
        m.policy = p;
        m.free_jaw_axis = free_axis;
        m.jaw_length_mm = 0.004;
        m.max_opening_mm = 0.012;
        out.push_back({m, SplitRule::maximal, tie});
      }
  }
  return out;
}

}  // namespace

TEST(Objective, TheBuiltinsAsObjectivesChooseWhatTheirSpecialisedPathsChoose) {
  graspack::core::SplitMix64 rng(20261224);
  int compared = 0;
  for (int trial = 0; trial < 250; ++trial) {
    const Length W = 12 + static_cast<Length>(rng.below(30)), H = 12 + static_cast<Length>(rng.below(30));
    std::vector<ItemBox> items(5 + rng.below(30));
    for (auto& it : items) {
      it.length = 1 + static_cast<Length>(rng.below(static_cast<std::uint64_t>(W / 2)));
      it.width = 1 + static_cast<Length>(rng.below(static_cast<std::uint64_t>(H / 2)));
    }
    for (const Objective o : {Objective::firstfit, Objective::bestfitVol, Objective::bestfitDist})
      for (const Setting& s : settings()) {
        PackParameters fast;
        fast.algorithm = Algorithm::named(o == Objective::firstfit ? "firstfit" : o == Objective::bestfitVol ? "bestfitVol" : "bestfitDist");
        fast.split = s.split;
        fast.margins = s.margins;
        fast.tie_seed = s.tie_seed;
        PackParameters slow = fast;
        slow.algorithm = generic(o, "");
        const Layout a = pack_stream(W, H, items, fast, false), b = pack_stream(W, H, items, slow, false);
        ASSERT_EQ(a.placements.size(), b.placements.size());
        for (std::size_t k = 0; k < a.placements.size(); ++k) {
          ASSERT_EQ(a.placements[k].has_value(), b.placements[k].has_value()) << fast.algorithm.name() << " trial " << trial << " item " << k;
          if (!a.placements[k]) continue;
          ASSERT_EQ(a.placements[k]->item, b.placements[k]->item) << fast.algorithm.name() << " policy "
                                                                  << name(s.margins.policy) << " trial " << trial << " item " << k;
          ASSERT_EQ(a.placements[k]->jaw_axis, b.placements[k]->jaw_axis);
          ASSERT_EQ(a.placements[k]->region_index, b.placements[k]->region_index);
        }
        ASSERT_EQ(a.free_regions, b.free_regions);
        ++compared;
      }
  }
  EXPECT_EQ(compared, 250 * 3 * static_cast<int>(settings().size()));
}

// A 10 x 4 tray with one 4 x 4 box at the bottom-left leaves one region
// (6 x 4, to its right). A second 2 x 1 box: bestfitDist scores it (1, 4)
// whatever the rotation... so the tie-breaker of one's own decides.
TEST(Objective, LexicographicBreaksTiesAndWeightedSumsAdd) {
  const ObjectivePtr prefer_turned = make_objective([](const PlacementCandidate& c) { return c.rotated ? 0.0 : 1.0; });
  const ObjectivePtr dist = builtin_objective(Objective::bestfitDist);
  const ObjectivePtr both = lexicographic({dist, prefer_turned});
  EXPECT_EQ(both->keys(), 3u);
  FreeRegionPacker p(10, 4, Objective::firstfit);
  p.set_objective(both, "both");
  ASSERT_TRUE(p.insert(4, 4));
  // 2 x 2 box: either rotation leaves (2, 4) in the 6 x 4 region: tied; turned wins.
  const auto f = p.insert(2, 2);
  ASSERT_TRUE(f);
  EXPECT_TRUE(f->rotated);
  const ObjectivePtr area = make_objective([](const PlacementCandidate& c) { return static_cast<double>(c.box.area()); });
  const ObjectivePtr x = make_objective([](const PlacementCandidate& c) { return static_cast<double>(c.box.x); });
  PlacementCandidate c;
  c.box = Rect{3, 0, 2, 5};
  EXPECT_DOUBLE_EQ(weighted_sum({{10.0, area}, {1.0, x}})->score(c).keys[0], 103.0);
  EXPECT_THROW(weighted_sum({{1.0, dist}}), std::invalid_argument);  // two numbers: no sum of them
  EXPECT_THROW(lexicographic({dist, dist, dist}), std::invalid_argument);  // six numbers
}

TEST(Objective, ABadScoreNamesTheObjectiveAndTheCandidate) {
  const Algorithm nan = register_objective("nan_objective",
                                           make_objective([](const PlacementCandidate&) { return std::numeric_limits<double>::quiet_NaN(); }),
                                           "returns NaN");
  const Algorithm two = register_objective("wrong_size", make_objective([](const PlacementCandidate&) { return Score{1, 2}; }),
                                           "declares one number, returns two");
  for (const Algorithm a : {nan, two})
    for (const MarginPolicy policy : {MarginPolicy::paper, MarginPolicy::jaws}) {
      PackParameters p;
      p.algorithm = a;
      p.margins = Margins::of(Gripper{});
      p.margins.policy = policy;
      OnlinePacker packer(from_mm(300), from_mm(200), p);
      try {
        (void)packer.place(from_mm(50), from_mm(30));
        FAIL() << a.name();
      } catch (const std::invalid_argument& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("objective '" + std::string(a.name()) + "'"), std::string::npos) << what;
        EXPECT_NE(what.find("in the region ("), std::string::npos) << what;
      }
    }
  EXPECT_THROW(register_objective("nan_objective", builtin_objective(Objective::firstfit), ""), std::invalid_argument);
  EXPECT_THROW(register_objective("bestfitDist", builtin_objective(Objective::firstfit), ""), std::invalid_argument);
  EXPECT_THROW(register_objective("no spaces", builtin_objective(Objective::firstfit), ""), std::invalid_argument);
  EXPECT_FALSE(Algorithm::named("nan_objective").info().builtin);
  EXPECT_TRUE(Algorithm::named("nan_objective").info().takes_policies);
}

// An objective none of the built-ins is: put the box where it touches most of
// what is already there (the tray's walls and placed items): contact perimeter.
TEST(Objective, AContactObjectivePacksValidLayoutsUnderEveryPolicy) {
  const ObjectivePtr contact = make_objective([](const PlacementCandidate& c) {
    const Rect& b = c.box;
    const auto touch = [&](Length a0, Length a1, Length b0, Length b1) { return std::max<Length>(0, std::min(a1, b1) - std::max(a0, b0)); };
    double t = 0;
    if (b.x == 0 || b.x1() == c.tray->width) t += static_cast<double>(b.h);
    if (b.y == 0 || b.y1() == c.tray->height) t += static_cast<double>(b.w);
    for (const TrayItem& it : c.tray->items) {
      const Rect& r = it.item;
      if (r.x1() == b.x || r.x == b.x1()) t += static_cast<double>(touch(r.y, r.y1(), b.y, b.y1()));
      if (r.y1() == b.y || r.y == b.y1()) t += static_cast<double>(touch(r.x, r.x1(), b.x, b.x1()));
    }
    return -t;  // more contact is better
  });
  const Algorithm a = register_objective("contact_test", contact, "contact perimeter");
  graspack::core::SplitMix64 rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<ItemBox> items(30);
    for (auto& it : items) it = {from_mm(20 + static_cast<double>(rng.below(80))), from_mm(10 + static_cast<double>(rng.below(60)))};
    for (const MarginPolicy policy : {MarginPolicy::paper, MarginPolicy::shared, MarginPolicy::jaws, MarginPolicy::jaws_outer}) {
      PackParameters p;
      p.algorithm = a;
      p.margins = Margins::of(Gripper{});
      p.margins.policy = policy;
      const Layout l = pack_stream(from_mm(587), from_mm(233), items, p, false);
      EXPECT_GT(l.placed(), 3u);
      const auto report = graspack::validation::validate(graspack::validation::from_layout(l));
      EXPECT_TRUE(report.valid()) << name(policy) << " trial " << trial;
    }
  }
}
