// The registries are the one list of algorithms: every registered one must be
// usable by name, pack a simple stream validly, and appear in the committed
// density results and the regression set, so that adding an algorithm without
// running those (docs/extending.md) fails here.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "graspack/grasp/grasp_planner.hpp"
#include "graspack/io/csv.hpp"
#include "graspack/packing/algorithm.hpp"
#include "graspack/packing/online_packer.hpp"

namespace {
using namespace graspack;

std::set<std::string> column_values(const std::string& file, const std::string& column,
                                    std::string (*transform)(std::string_view)) {
  const io::CsvTable t = io::CsvTable::read(std::string(GRASPACK_SOURCE_DIR) + "/" + file, {column});
  std::set<std::string> out;
  for (std::size_t r = 0; r < t.size(); ++r) out.insert(transform(t.text(r, column)));
  return out;
}

TEST(PackingRegistry, NamesAreUniqueAndFindTheirAlgorithm) {
  std::set<std::string> seen;
  for (packing::Algorithm a : packing::all_algorithms()) {
    EXPECT_TRUE(seen.insert(std::string(a.name())).second) << a.name();
    EXPECT_EQ(packing::Algorithm::named(a.name()), a);
    EXPECT_FALSE(a.info().summary.empty()) << a.name() << " needs a summary for --help";
    EXPECT_EQ(a.info().takes_split_rule, a.info().split_label.empty()) << a.name();
  }
  EXPECT_THROW(packing::Algorithm::named("no_such_rule"), std::invalid_argument);
  EXPECT_EQ(packing::Algorithm().name(), "bestfitDist");
}

TEST(PackingRegistry, EveryAlgorithmPacksTwoItemsSideBySideAndReportsWhatItKeeps) {
  for (packing::Algorithm a : packing::all_algorithms()) {
    packing::PackParameters p;
    p.algorithm = a;
    packing::OnlinePacker packer(packing::from_mm(100), packing::from_mm(50), p);
    const auto first = packer.place(packing::from_mm(50), packing::from_mm(50));
    const auto second = packer.place(packing::from_mm(50), packing::from_mm(50));
    ASSERT_TRUE(first && second) << a.name();
    EXPECT_FALSE(first->item.overlaps(second->item)) << a.name();
    EXPECT_FALSE(packer.place(packing::from_mm(1), packing::from_mm(1))) << a.name() << " overfilled the tray";
    EXPECT_EQ(packer.has_free_regions(), a.info().keeps_free_regions) << a.name();
    packing::OnlinePacker copy = packer;  // the executor tries placements on a copy
    EXPECT_EQ(copy.free_region_count(), packer.free_region_count()) << a.name();
  }
}

std::string as_is(std::string_view s) { return std::string(s); }
std::string before_slash(std::string_view s) { return std::string(s.substr(0, s.find('/'))); }

TEST(PackingRegistry, EveryBuiltInAlgorithmIsInTheCommittedDensityResultsAndTheRegressionSet) {
  const auto density = column_values("results/density.csv", "algorithm", as_is);
  const auto regress = column_values("results/regression/expected.csv", "variant", before_slash);
  for (packing::Algorithm a : packing::builtin_algorithms()) {
    EXPECT_TRUE(density.count(std::string(a.name())))
        << a.name() << " is missing from results/density.csv: graspack run experiments/density.toml --force";
    EXPECT_TRUE(regress.count(std::string(a.name())))
        << a.name() << " is missing from the regression set: graspack regress --update --force";
  }
}

// What the registry says an algorithm can do, it does: start from a partly
// filled tray, pack under the margin policies beyond the paper's.
TEST(PackingRegistry, CapabilitiesAreWhatTheAlgorithmsDo) {
  for (packing::Algorithm a : packing::all_algorithms()) {
    packing::PackParameters p;
    p.algorithm = a;
    packing::OnlinePacker packer(packing::from_mm(100), packing::from_mm(50), p);
    const packing::TrayItem t{{0, 0, packing::from_mm(10), packing::from_mm(10)}, packing::Axis::y};
    if (a.info().can_occupy) EXPECT_NO_THROW(packer.occupy(t)) << a.name();
    else EXPECT_THROW(packer.occupy(t), std::invalid_argument) << a.name();
    p.margins = packing::Margins::of(packing::Gripper{});
    p.margins.policy = packing::MarginPolicy::jaws;
    if (a.info().takes_policies) EXPECT_NO_THROW(packing::OnlinePacker(packing::from_mm(100), packing::from_mm(50), p)) << a.name();
    else EXPECT_THROW(packing::OnlinePacker(packing::from_mm(100), packing::from_mm(50), p), std::invalid_argument) << a.name();
    EXPECT_TRUE(a.info().builtin) << a.name() << ": graspack's own tests see the built-ins only";
  }
}

TEST(GraspPlannerRegistry, EveryPlannerIsMadeByNameAndIsInTheRegressionSet) {
  const io::CsvTable t = io::CsvTable::read(std::string(GRASPACK_SOURCE_DIR) + "/results/regression/expected.csv",
                                            {"kind", "variant"});
  std::set<std::string> in_regression;
  for (std::size_t r = 0; r < t.size(); ++r)
    if (t.text(r, "kind") == "grasp") in_regression.insert(std::string(t.text(r, "variant")));
  std::set<std::string> seen;
  for (const grasp::PlannerInfo& p : grasp::builtin_grasp_planners()) {
    EXPECT_TRUE(seen.insert(std::string(p.name)).second) << p.name;
    EXPECT_NE(grasp::make_grasp_planner(p.name), nullptr);
    EXPECT_FALSE(p.summary.empty()) << p.name;
    EXPECT_TRUE(in_regression.count(std::string(p.name)))
        << p.name << " is missing from the regression set: graspack regress --update --force";
  }
  EXPECT_THROW(grasp::make_grasp_planner("no_such_planner"), std::invalid_argument);
}

}  // namespace
