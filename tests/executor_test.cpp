#include <gtest/gtest.h>

#include "graspack/executor/observe.hpp"
#include "graspack/executor/tidy.hpp"

#include <cmath>
#include <cstdio>
#include <opencv2/core.hpp>

using namespace graspack;

namespace {
vision::Scene six_apart() {
  return vision::parse_scene(R"({"seed": 3, "objects": [
      {"shape": "box", "x_mm": -150, "y_mm": 100, "theta": 0.3},
      {"shape": "remote_control", "x_mm": 60, "y_mm": 120, "theta": -0.2},
      {"shape": "salt_shaker", "x_mm": -170, "y_mm": -110},
      {"shape": "pepper_shaker", "x_mm": -60, "y_mm": -100, "theta": 0.7},
      {"shape": "music_player", "x_mm": 120, "y_mm": -90, "theta": 1.1},
      {"shape": "rectangle", "x_mm": 0, "y_mm": 10, "theta": 2.0}]})");
}
}  // namespace

TEST(Tidy, WithoutErrorsEveryObjectMovesAndTheTrayIsValid) {
  const executor::TidyResult r = executor::tidy(six_apart(), executor::TidyParams{}, 1);
  EXPECT_EQ(r.summary.objects, 6);
  EXPECT_EQ(r.summary.moved, 6);
  EXPECT_EQ(r.summary.collisions, 0);
  EXPECT_TRUE(r.summary.tray_valid) << r.summary.first_violation;
  EXPECT_EQ(r.summary.regraspable, 6);
  EXPECT_GT(r.summary.density, 0.2);
  for (const auto& s : r.steps) {
    EXPECT_EQ(to_string(s.outcome), "success");
    EXPECT_LT(s.pos_err_mm, 1.0) << s.name;
  }
}

TEST(Tidy, UnderShortJawZonesTheTrayIsCheckedAndRegraspedWhereTheZonesAre) {
  // Boxes and boxy objects hold a grasp anywhere on their long sides, so
  // under jaws and jaws_outer every one moves, the tray passes the exact
  // check with the short zones and every regrasp, closing there, holds.
  for (const auto policy : {packing::MarginPolicy::jaws, packing::MarginPolicy::jaws_outer}) {
    executor::TidyParams p;
    p.packing.margins.policy = policy;
    const executor::TidyResult r = executor::tidy(vision::parse_scene(R"({"seed": 3, "objects": [
        {"shape": "box", "x_mm": -150, "y_mm": 100, "theta": 0.3},
        {"shape": "remote_control", "x_mm": 60, "y_mm": 120, "theta": -0.2},
        {"shape": "music_player", "x_mm": 120, "y_mm": -90, "theta": 1.1},
        {"shape": "rectangle", "x_mm": 0, "y_mm": 10, "theta": 2.0}]})"), p, 1);
    EXPECT_EQ(r.summary.moved, 4) << packing::name(policy);
    EXPECT_TRUE(r.summary.tray_valid) << r.summary.first_violation;
    EXPECT_EQ(r.summary.regraspable, 4) << packing::name(policy);
  }
  // A rattle's box middle is its thin handle: a regrasp closing there slips
  // (the tidy-up keeps `shared` for objects like it; docs/results.md,
  // "Tidy-up").
  executor::TidyParams jaws;
  jaws.packing.margins.policy = packing::MarginPolicy::jaws;
  const auto rattle = vision::parse_scene(R"({"seed": 3, "objects": [{"shape": "rattle", "x_mm": 0, "y_mm": 0, "theta": 0.4}]})");
  EXPECT_EQ(executor::tidy(rattle, jaws, 1).summary.regraspable, 0);
  EXPECT_EQ(executor::tidy(rattle, executor::TidyParams{}, 1).summary.regraspable, 1);
}

TEST(Tidy, EachStepsPictureComesWithItsTableAsAScene) {
  // A step can be looked at again: its scene file renders the image the
  // step modelled (before the box and grasp were drawn on it).
  const executor::TidyResult r = executor::tidy(executor::random_table(6, 4), executor::TidyParams{}, 4, true);
  ASSERT_FALSE(r.step_images.empty());
  int previous = -1;
  for (const auto& shot : r.step_images) {
    EXPECT_GT(shot.step, previous);
    previous = shot.step;
    const vision::Scene table = vision::parse_scene_json(shot.scene_json, "step");
    EXPECT_EQ(table.objects.size(), 6u - static_cast<std::size_t>(r.steps[static_cast<std::size_t>(shot.step)].stored) +
                                        (r.steps[static_cast<std::size_t>(shot.step)].placed ? 1u : 0u));
    const cv::Mat again = vision::render(table);
    ASSERT_EQ(again.size(), shot.image.size());
    cv::Mat differ;
    cv::compare(again, shot.image, differ, cv::CMP_NE);
    const double drawn = cv::countNonZero(differ.reshape(1)) / static_cast<double>(differ.total() * 3);
    EXPECT_LT(drawn, 0.05) << "step " << shot.step;  // only the drawn box and grasp differ
    EXPECT_GT(drawn, 0.0);
  }
}

TEST(Tidy, LargeErrorsShowAsOutcomesNotCrashes) {
  executor::TidyParams p;
  p.errors = {6.0, 6.0, 3.0, 5.0, 5.0};
  const executor::TidyResult r = executor::tidy(executor::random_table(12, 9), p, 9);
  int failures = 0;
  for (const auto& s : r.steps) failures += s.outcome != executor::StepOutcome(grasp::Outcome::success) || s.collision;
  EXPECT_GT(failures, 0);
  EXPECT_EQ(r.summary.moved + r.summary.left_behind, r.summary.objects);
  EXPECT_EQ(static_cast<std::size_t>(r.summary.moved), r.tray_scene.objects.size());
}

TEST(Tidy, SameSeedSameSteps) {
  executor::TidyParams p;
  p.errors = executor::ExecutionErrors::level("medium");
  p.regrasp_check = false;
  const auto a = executor::tidy(executor::random_table(8, 5), p, 5), b = executor::tidy(executor::random_table(8, 5), p, 5);
  ASSERT_EQ(a.steps.size(), b.steps.size());
  for (std::size_t i = 0; i < a.steps.size(); ++i) {
    EXPECT_EQ(a.steps[i].object, b.steps[i].object);
    EXPECT_EQ(a.steps[i].outcome, b.steps[i].outcome);
    EXPECT_EQ(a.steps[i].x_mm, b.steps[i].x_mm);
    EXPECT_EQ(a.steps[i].yaw_deg, b.steps[i].yaw_deg);
  }
  EXPECT_THROW(executor::ExecutionErrors::level("extreme"), std::invalid_argument);
}

TEST(Tidy, ErrorSizedSafetyMarginFollowsTheErrorModel) {
  using graspack::executor::ExecutionErrors;
  using graspack::executor::error_safety_mm;
  // No errors: the floor (the modeller's allowance).
  EXPECT_DOUBLE_EQ(error_safety_mm(ExecutionErrors::level("none")), 4.0);
  EXPECT_DOUBLE_EQ(error_safety_mm(ExecutionErrors::level("none"), 2.0, 50.0, 0.0), 0.0);
  // Position only, 1 mm at pick and place: sigma = sqrt(2), the gap covers
  // k sqrt(2) sigma of relative motion = 2 k.
  ExecutionErrors pos;
  pos.position_mm = 1;
  EXPECT_NEAR(error_safety_mm(pos, 3.0, 50.0, 0.0), 6.0, 1e-12);
  // A yaw error moves the ends by half-length x angle: 1 degree at 50 mm, at pick and place.
  ExecutionErrors yaw;
  yaw.yaw_deg = 1;
  EXPECT_NEAR(error_safety_mm(yaw, 1.0, 50.0, 0.0), std::sqrt(2.0) * 50 * std::sqrt(2.0) * M_PI / 180, 1e-12);
  // The documented levels, and more margin for more error.
  EXPECT_NEAR(error_safety_mm(ExecutionErrors::level("medium")), 6.5, 0.05);
  EXPECT_NEAR(error_safety_mm(ExecutionErrors::level("high")), 19.5, 0.05);
  EXPECT_LT(error_safety_mm(ExecutionErrors::level("high"), 1.0), error_safety_mm(ExecutionErrors::level("high"), 2.0));
}

TEST(Tidy, ErrorSizedPickClearanceOpensWiderOnlyWhereTheJawsWouldHitTheObject) {
  using graspack::executor::ExecutionErrors;
  using graspack::executor::error_clearance_mm;
  // Position only: k sigma; the opening error counts half per jaw.
  ExecutionErrors e;
  e.position_mm = 3;
  EXPECT_NEAR(error_clearance_mm(e, 1.5, 20, 0), 4.5, 1e-12);
  e.opening_mm = 8;
  EXPECT_NEAR(error_clearance_mm(e, 1.0, 20, 0), 5.0, 1e-12);
  // The floor is the gripper's own clearance: low and medium keep it at k = 1.5.
  for (const char* level : {"none", "low", "medium"})
    EXPECT_DOUBLE_EQ(error_clearance_mm(ExecutionErrors::level(level), 1.5, 20, 2), 2.0) << level;
  EXPECT_NEAR(error_clearance_mm(ExecutionErrors::level("high"), 1.5, 20, 2), 4.7, 0.05);

  // At high errors the jaws of a 2 mm clearance often come down on the
  // object itself; opening wider where the planner finds room avoids that.
  executor::TidyParams narrow;
  narrow.errors = ExecutionErrors::level("high");
  narrow.packing.margins.safety_mm = 14.6;
  narrow.regrasp_check = false;
  executor::TidyParams wide = narrow;
  wide.pick_clearance_mm = error_clearance_mm(wide.errors, 1.5, wide.gripper.jaw_length_mm, wide.gripper.jaw_clearance_mm);
  int hit[2] = {0, 0}, moved[2] = {0, 0};
  for (std::uint64_t seed = 1; seed <= 4; ++seed)
    for (int w = 0; w < 2; ++w) {
      const auto r = executor::tidy(executor::random_table(12, seed), w ? wide : narrow, seed);
      for (const auto& st : r.steps) hit[w] += st.outcome == executor::StepOutcome(grasp::Outcome::collision_on_descent);
      moved[w] += r.summary.moved;
    }
  std::printf("collisions on descent %d narrow, %d wide; moved %d, %d\n", hit[0], hit[1], moved[0], moved[1]);
  EXPECT_LT(hit[1], hit[0] / 2) << "collisions on descent: " << hit[0] << " narrow, " << hit[1] << " wide";
  EXPECT_GT(moved[1], moved[0]);
}

namespace {
vision::ObjectModel seen_box(double cx, double cy, double w, double h, double angle = 0) {
  vision::ObjectModel m;
  m.box_mm = {cx, cy, w, h, angle};
  return m;
}
using Kind = executor::TrayIssue::Kind;
bool has(const executor::TrayObservation& o, Kind k, int slot, int other = -2) {
  for (const auto& i : o.issues)
    if (i.kind == k && i.slot == slot && (other == -2 || i.other == other)) return true;
  return false;
}
}  // namespace

TEST(ObserveTray, MatchesModelsToStoredObjectsWhateverTheirOrder) {
  const std::vector<vision::Box> expected = {{60, 50, 80, 30, 0}, {250, 200, 60, 40, 0}};
  // The modeller lists larger first; the second object landed 3 mm off.
  const auto o = executor::observe_tray({seen_box(253, 200, 60, 40), seen_box(60, 50, 80, 30)}, expected, {});
  EXPECT_EQ(o.model_of, (std::vector<int>{1, 0}));
  EXPECT_TRUE(o.issues.empty()) << executor::describe(o.issues.front());
  ASSERT_EQ(o.tray_items.size(), 2u);
  // The planner keeps clear of the observed box, jaws across its short side.
  EXPECT_EQ(o.tray_items[1].item.x, packing::from_mm(223));
  EXPECT_EQ(o.tray_items[1].jaw_axis, packing::Axis::y);
}

TEST(ObserveTray, SeesOverlapsBlockedZonesWallsAndDrops) {
  executor::ObserveParams p;  // 380 x 280 tray, 10 mm zones, 1 mm clearance
  const std::vector<vision::Box> expected = {{60, 50, 80, 30, 0}, {60, 100, 80, 30, 0}, {300, 200, 40, 30, 0}};
  // Object 1 came down 4 mm into object 0's upper jaw zone (y 65..75); object 2 dropped 30 mm off and past the wall.
  const auto o = executor::observe_tray({seen_box(60, 86, 80, 30), seen_box(60, 50, 80, 30), seen_box(360, 210, 40, 30)}, expected, p);
  EXPECT_TRUE(has(o, Kind::zone_blocked, 1, 0));
  EXPECT_FALSE(has(o, Kind::overlap, 1, 0));
  EXPECT_TRUE(has(o, Kind::outside, 2));
  EXPECT_TRUE(has(o, Kind::off_target, 2));
  EXPECT_TRUE(has(o, Kind::off_target, 1));  // 14 mm off
  // Overlapping boxes, and one object nobody sees (the other lies on it).
  const auto o2 = executor::observe_tray({seen_box(60, 50, 80, 30), seen_box(90, 60, 80, 30)},
                                         {{60, 50, 80, 30, 0}, {90, 60, 80, 30, 0}, {95, 62, 30, 20, 0}}, p);
  EXPECT_TRUE(has(o2, Kind::overlap, 1, 0));
  EXPECT_TRUE(has(o2, Kind::unseen, 2, 1));
  // A blob that is nobody, over object 0.
  const auto o3 = executor::observe_tray({seen_box(60, 50, 80, 30), seen_box(70, 55, 20, 20)}, {{60, 50, 80, 30, 0}}, p);
  EXPECT_EQ(o3.unexplained_models, 1);
  EXPECT_TRUE(has(o3, Kind::unexplained, 0));
  // Nothing wrong 2 mm apart; within the clearance it is a violation.
  const auto ok = executor::observe_tray({seen_box(100, 100, 40, 30), seen_box(142, 100, 40, 30)},
                                         {{100, 100, 40, 30, 0}, {142, 100, 40, 30, 0}}, p);
  EXPECT_TRUE(ok.issues.empty());
  const auto near = executor::observe_tray({seen_box(100, 100, 40, 30), seen_box(140.5, 100, 40, 30)},
                                           {{100, 100, 40, 30, 0}, {140.5, 100, 40, 30, 0}}, p);
  EXPECT_TRUE(has(near, Kind::overlap, 1, 0));
}

TEST(ObserveTray, ASquareBoxKeepsTheJawAxisItWasStoredWith) {
  // A shaker stored with its jaws across y; the modeller happens to see its
  // nearly square box turned by 90 degrees.
  const auto o = executor::observe_tray({seen_box(100, 100, 40, 39, M_PI / 2)}, {{100, 100, 40, 39, 0}}, {});
  EXPECT_NEAR(std::remainder(o.boxes[0].angle, M_PI), 0.0, 1e-9);
  EXPECT_EQ(o.tray_items[0].jaw_axis, packing::Axis::y);
  // A clearly oblong box is left as seen.
  const auto o2 = executor::observe_tray({seen_box(100, 100, 60, 30, M_PI / 2)}, {{100, 100, 60, 30, 0}}, {});
  EXPECT_EQ(o2.tray_items[0].jaw_axis, packing::Axis::x);
}

TEST(ObserveTray, ShortJawZonesBlockOnlyWhereThePlannerReservedThem) {
  executor::ObserveParams p;  // 10 mm deep zones, 1 mm clearance
  // Object 0 (80 x 30) has a 24 mm zone centred 28 mm right of its middle
  // (jaws_outer's zone at its right end); object 1 sits above its left half.
  const std::vector<vision::Box> expected = {{100, 100, 80, 30, 0}, {75, 127, 30, 20, 0}};
  const std::vector<vision::ObjectModel> seen = {seen_box(100, 100, 80, 30), seen_box(75, 127, 30, 20)};
  EXPECT_TRUE(has(executor::observe_tray(seen, expected, p), Kind::zone_blocked, 1, 0));  // whole-side zones
  const std::vector<executor::ZonePlace> at_right_end = {{0, 28, 24}, {0, 0, 0}};
  EXPECT_FALSE(has(executor::observe_tray(seen, expected, p, at_right_end), Kind::zone_blocked, 1, 0));
  // The same object seen half a turn round: its zone stays at the object's right end.
  const std::vector<vision::ObjectModel> turned = {seen_box(100, 100, 80, 30, M_PI), seen_box(75, 127, 30, 20)};
  EXPECT_FALSE(has(executor::observe_tray(turned, expected, p, at_right_end), Kind::zone_blocked, 1, 0));
  const auto z = executor::jaw_zone_boxes({100, 100, 80, 30, M_PI}, 10, at_right_end[0]);
  EXPECT_NEAR(z[0].cx, 128, 1e-9);
  EXPECT_NEAR(z[0].w, 24, 1e-9);
  // Moved over the zone, object 1 blocks it.
  const std::vector<vision::ObjectModel> over = {seen_box(100, 100, 80, 30), seen_box(125, 127, 30, 20)};
  EXPECT_TRUE(has(executor::observe_tray(over, {{100, 100, 80, 30, 0}, {125, 127, 30, 20, 0}}, p, at_right_end),
                  Kind::zone_blocked, 1, 0));
}

TEST(ObserveTray, BoxPenetration) {
  EXPECT_NEAR(executor::box_penetration({0, 0, 10, 10, 0}, {8, 0, 10, 10, 0}), 2.0, 1e-9);
  EXPECT_NEAR(executor::box_penetration({0, 0, 10, 10, 0}, {13, 0, 10, 10, 0}), -3.0, 1e-9);
  // A diamond beside a square: apart although their bounding boxes overlap.
  EXPECT_LT(executor::box_penetration({0, 0, 10, 10, 0}, {12.5, 0, 10, 10, M_PI / 4}), 0.0);
}

TEST(OnlinePackerObserve, TakesOverlappingObservedItemsAndPlansAroundThem) {
  packing::PackParameters params;
  packing::OnlinePacker packer(packing::from_mm(200), packing::from_mm(100), params);
  // Two items the robot left overlapping, one reaching past the wall.
  packer.observe({{{packing::from_mm(0), packing::from_mm(0), packing::from_mm(60), packing::from_mm(60)}, packing::Axis::y},
                  {{packing::from_mm(50), packing::from_mm(20), packing::from_mm(60), packing::from_mm(90)}, packing::Axis::y}});
  ASSERT_EQ(packer.tray_items().size(), 2u);
  EXPECT_EQ(packer.tray_items()[1].item.y1(), packing::from_mm(100));  // clipped
  const auto p = packer.place(packing::from_mm(80), packing::from_mm(90));
  ASSERT_TRUE(p);
  for (const auto& t : packer.tray_items())
    if (!(t.item == p->item)) {
      EXPECT_FALSE(t.item.overlaps(p->item));
    }
  EXPECT_FALSE(packer.place(packing::from_mm(100), packing::from_mm(50)));
}

TEST(TidyLoop, CorrectingKeepsTraysValidWhereTheOpenExecutorFails) {
  // Medium errors with the fixed 4 mm margin on a family of tables: the open
  // executor leaves invalid trays; looking and correcting must leave no more,
  // and never one it did not report.
  executor::TidyParams open;
  open.errors = executor::ExecutionErrors::level("medium");
  open.regrasp_check = false;
  executor::TidyParams correct = open;
  correct.loop = executor::TrayLoop::correct;
  int valid_open = 0, valid_correct = 0, moved_open = 0, moved_correct = 0;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    const vision::Scene table = executor::random_table(12, seed);
    const auto a = executor::tidy(table, open, seed), b = executor::tidy(table, correct, seed);
    valid_open += a.summary.tray_valid;
    valid_correct += b.summary.tray_valid;
    moved_open += a.summary.moved;
    moved_correct += b.summary.moved;
    EXPECT_FALSE(b.summary.invalid_unreported) << "seed " << seed << ": " << b.summary.first_violation;
    EXPECT_TRUE(a.summary.tray_valid || a.summary.invalid_unreported);  // the open executor never looks
    for (const auto& s : b.steps)
      if (s.action == "replace") {
        EXPECT_GT(s.round, 0);
        EXPECT_FALSE(s.seen.empty() && s.issues > 0);
      }
  }
  EXPECT_GE(valid_correct, valid_open);
  EXPECT_EQ(valid_correct, 6);
  EXPECT_GE(moved_correct, moved_open * 9 / 10);
}

TEST(TidyLoop, InjectedFaultsAreSeen) {
  executor::TidyParams p;
  p.loop = executor::TrayLoop::correct;
  p.regrasp_check = false;
  p.faults = executor::Faults::parse("slip:1");
  const auto r = executor::tidy(six_apart(), p, 1);
  int slips = 0;
  for (const auto& s : r.steps)
    if (s.fault == "slip") {
      ++slips;
      EXPECT_NE(s.seen.find("off its place"), std::string::npos) << s.name << ": " << s.seen;
    }
  EXPECT_GE(slips, 6);
  EXPECT_EQ(r.summary.faults, slips);
  EXPECT_EQ(r.summary.faults_seen, slips);
  EXPECT_FALSE(r.summary.invalid_unreported) << r.summary.first_violation;
  // The same faults on the open executor go unseen.
  p.loop = executor::TrayLoop::open;
  const auto o = executor::tidy(six_apart(), p, 1);
  EXPECT_EQ(o.summary.faults_seen, 0);
  EXPECT_THROW(executor::Faults::parse("slip:2"), std::invalid_argument);
  EXPECT_THROW(executor::Faults::parse("wobble:0.1"), std::invalid_argument);
  EXPECT_THROW(executor::tray_loop_named("closed"), std::invalid_argument);
}
