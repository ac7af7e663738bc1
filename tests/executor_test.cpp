#include <gtest/gtest.h>

#include "graspack/executor/tidy.hpp"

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
