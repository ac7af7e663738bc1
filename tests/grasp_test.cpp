#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "graspack/grasp/evaluate.hpp"
#include "graspack/grasp/planner.hpp"
#include "graspack/vision/scene.hpp"

using namespace graspack;
using grasp::Outcome;

namespace {
const vision::Camera kCam = vision::Camera::looking_down();

// The outline pixels of a polygon given in table millimetres, as the
// modeller would return them (50 % coverage at 16x supersampling).
vision::ObjectModel model_of(const vision::Polygon2& mm) {
  std::vector<cv::Point> px;
  for (const auto& v : mm) {
    const Eigen::Vector2d p = kCam.table_to_pixel(v);
    px.emplace_back(static_cast<int>(std::lround(p.x() * 16)), static_cast<int>(std::lround(p.y() * 16)));
  }
  cv::Mat big = cv::Mat::zeros(480 * 4, 640 * 4, CV_8U);  // 4x: enough for a clean outline
  std::vector<cv::Point> q;
  for (const auto& p : px) q.emplace_back(p.x / 4, p.y / 4);
  cv::fillPoly(big, std::vector<std::vector<cv::Point>>{q}, cv::Scalar(255), cv::LINE_8);
  cv::Mat small;
  cv::resize(big, small, cv::Size(640, 480), 0, 0, cv::INTER_AREA);
  cv::Mat mask = small >= 128;
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(mask, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  vision::ObjectModel m;
  m.contour = contours.front();
  return m;
}

vision::Polygon2 rect(double w, double h, double theta = 0, double x = 0, double y = 0) {
  return vision::place({{-w / 2, -h / 2}, {w / 2, -h / 2}, {w / 2, h / 2}, {-w / 2, h / 2}}, x, y, theta);
}

double yaw_diff_deg(double a, double b) { return std::fabs(std::remainder(a - b, CV_PI)) * 180 / CV_PI; }

vision::TruthObject truth_of(const vision::Polygon2& p) {
  vision::TruthObject t;
  t.parts = {p};
  return t;
}
}  // namespace

TEST(Planner, RectangleIsGraspedAcrossItsShortSide) {
  const auto plan = grasp::plan_grasps(model_of(rect(80, 40, 0.3)), kCam);
  ASSERT_EQ(plan.status, grasp::PlanStatus::ok);
  const grasp::Grasp& g = plan.grasps.front();
  EXPECT_NEAR(g.width_mm, 40, 1.0);
  EXPECT_LT(yaw_diff_deg(g.yaw, 0.3 + CV_PI / 2), 1.0);  // closing across the 40 mm side
  EXPECT_NEAR(std::hypot(g.x_mm, g.y_mm), 0, 1.0);
  EXPECT_NEAR(g.opening_mm, g.width_mm + 4, 1e-9);
  EXPECT_TRUE(g.refined);
}

TEST(Planner, LongSideWhenTheShortSideIsBlocked) {
  // Obstacles right beside both long edges leave only the 100 mm direction.
  const vision::ObjectModel m = model_of(rect(100, 40));
  std::vector<std::vector<cv::Point>> obstacles = {model_of(rect(30, 10, 0, 0, 27)).contour,
                                                   model_of(rect(30, 10, 0, 0, -27)).contour};
  const auto plan = grasp::plan_grasps(m, kCam, {}, {}, obstacles);
  ASSERT_EQ(plan.status, grasp::PlanStatus::ok);
  EXPECT_NEAR(plan.grasps.front().width_mm, 100, 1.5);
  EXPECT_LT(yaw_diff_deg(plan.grasps.front().yaw, 0), 1.0);
}

TEST(Planner, NoGraspWhenBothSidesAreTooWide) {
  const auto plan = grasp::plan_grasps(model_of(rect(140, 120, 0.2)), kCam);
  EXPECT_EQ(plan.status, grasp::PlanStatus::too_wide);
  EXPECT_TRUE(plan.grasps.empty());
}

TEST(Planner, TheRattleIsGraspedAndTheGraspHolds) {
  const vision::Scene s = vision::parse_scene(R"({"seed": 21, "objects": [{"shape": "rattle", "theta": 0.8}]})");
  const auto models = vision::model_objects(vision::render(s), s.camera);
  ASSERT_FALSE(models.empty());
  const auto plan = grasp::plan_grasps(models.front(), s.camera);
  ASSERT_EQ(plan.status, grasp::PlanStatus::ok);
  EXPECT_EQ(grasp::evaluate_grasp(plan.grasps.front(), vision::ground_truth(s), 0).outcome, Outcome::success);
}

TEST(Planner, SameInputSameGrasps) {
  const vision::ObjectModel m = model_of(rect(70, 45, 1.1, 20, 10));
  const auto a = grasp::plan_grasps(m, kCam), b = grasp::plan_grasps(m, kCam);
  ASSERT_EQ(a.grasps.size(), b.grasps.size());
  for (std::size_t i = 0; i < a.grasps.size(); ++i) {
    EXPECT_EQ(a.grasps[i].x_mm, b.grasps[i].x_mm);
    EXPECT_EQ(a.grasps[i].yaw, b.grasps[i].yaw);
    EXPECT_EQ(a.grasps[i].width_mm, b.grasps[i].width_mm);
  }
}

// Constructed grasps on a 60 x 40 box at the origin; jaws close along yaw.
namespace {
grasp::Grasp at(double x, double y, double yaw, double opening) {
  grasp::Grasp g;
  g.x_mm = x;
  g.y_mm = y;
  g.yaw = yaw;
  g.opening_mm = opening;
  return g;
}
Outcome outcome(const grasp::Grasp& g, const vision::Polygon2& p) {
  return grasp::evaluate_grasp(g, {truth_of(p)}, 0).outcome;
}
}  // namespace

TEST(Evaluator, Success) {
  const auto ev = grasp::evaluate_grasp(at(0, 0, CV_PI / 2, 44), {truth_of(rect(60, 40))}, 0);
  EXPECT_EQ(ev.outcome, Outcome::success);
  EXPECT_NEAR(ev.final_width_mm, 40, 1e-9);
  EXPECT_NEAR(ev.contact_mm[0], 20, 1e-9);  // the whole 20 mm jaw
}
TEST(Evaluator, CollisionOnDescent) {
  EXPECT_EQ(outcome(at(0, 0, CV_PI / 2, 38), rect(60, 40)), Outcome::collision_on_descent);
  // Another object where a jaw comes down.
  const auto ev = grasp::evaluate_grasp(at(0, 0, CV_PI / 2, 44), {truth_of(rect(60, 40)), truth_of(rect(10, 5, 0, 0, 25))}, 0);
  EXPECT_EQ(ev.outcome, Outcome::collision_on_descent);
  EXPECT_EQ(ev.collided_with, 1);
}
TEST(Evaluator, NoContact) { EXPECT_EQ(outcome(at(100, 0, CV_PI / 2, 44), rect(60, 40)), Outcome::no_contact); }
TEST(Evaluator, TooWide) { EXPECT_EQ(outcome(at(0, 0, 0, 135), rect(130, 40)), Outcome::too_wide); }
TEST(Evaluator, NotAntipodal) {
  // A parallelogram: in the jaw strip the two contacts are 18 mm apart along
  // the jaws, more than friction 0.4 x width 40 mm allows.
  EXPECT_EQ(outcome(at(30, 20, CV_PI / 2, 50), {{0, 0}, {20, 0}, {60, 40}, {40, 40}}), Outcome::not_antipodal);
}
TEST(Evaluator, ContactTooShort) {
  // A diamond grasped across two vertices: 1 mm of pad compliance touches 3 mm.
  EXPECT_EQ(outcome(at(0, 0, CV_PI / 2, 44), {{-30, 0}, {0, -20}, {30, 0}, {0, 20}}), Outcome::contact_too_short);
}

TEST(Cornell, MatchesTheShortSideGraspAndRejectsATurnedOne) {
  vision::TruthObject t = truth_of(rect(60, 40));
  t.box_cx = 0;
  t.box_cy = 0;
  t.box_w = 60;
  t.box_h = 40;
  t.box_angle = 0;
  EXPECT_TRUE(grasp::cornell(at(1, 1, CV_PI / 2 + 0.1, 44), t).match);
  EXPECT_FALSE(grasp::cornell(at(0, 0, CV_PI / 4, 44), t).match);  // 45 degrees off both
}

// --- the antipodal planner and the exhaustive bound --------------------------

#include "graspack/grasp/antipodal_planner.hpp"
#include "graspack/grasp/oracle.hpp"

namespace {
grasp::PlanResult antipodal(const vision::ObjectModel& m, const grasp::Outlines& obstacles = {}) {
  return grasp::AntipodalPlanner().plan(m, obstacles, kCam, core::Gripper{});
}
/// A scene of one member of a seeded family under the camera, turned by theta.
vision::Scene family_member(const std::string& family, std::uint64_t seed, double theta) {
  vision::Scene s;
  s.seed = seed;
  vision::SceneObject o;
  o.spec.name = family;
  o.spec.seed = seed;
  o.theta = theta;
  s.objects = {o};
  return s;
}
}  // namespace

TEST(Antipodal, RectangleIsGraspedAcrossItsShortSideAtItsCentre) {
  const auto plan = antipodal(model_of(rect(80, 40, 0.3, 10, -5)));
  ASSERT_EQ(plan.status, grasp::PlanStatus::ok);
  const grasp::Grasp& g = plan.grasps.front();
  EXPECT_LT(yaw_diff_deg(g.yaw, 0.3 + CV_PI / 2), 2.0);
  EXPECT_NEAR(g.width_mm, 40, 1.0);
  EXPECT_LT(std::hypot(g.x_mm - 10, g.y_mm + 5), 3.0);
  EXPECT_GE(g.robustness, 0.8);
  EXPECT_EQ(grasp::evaluate_grasp(g, {truth_of(rect(80, 40, 0.3, 10, -5))}, 0).outcome, Outcome::success);
}

TEST(Antipodal, UnknownObjectsAreGraspedWhereThePaperPlannerFails) {
  // Rendered members of families without parallel edges (stars, organic
  // outlines, combs), each graspable at all (the bound): the antipodal planner
  // must hold nearly all of them, the paper's Hough planner far fewer.
  int graspable = 0, antipodal_ok = 0, hough_ok = 0;
  for (const char* family : {"star", "fourier", "nonconvex_polygon", "comb"})
    for (std::uint64_t seed = 1; seed <= 6; ++seed) {
      const vision::Scene s = family_member(family, seed, 0.37 * static_cast<double>(seed));
      const auto truth = vision::ground_truth(s);
      if (!grasp::exhaustive_grasp(truth, 0).grasp) continue;
      ++graspable;
      const auto models = vision::model_objects(vision::render(s), s.camera);
      ASSERT_FALSE(models.empty()) << family << " " << seed;
      const auto a = antipodal(models.front());
      antipodal_ok += a.status == grasp::PlanStatus::ok &&
                      grasp::evaluate_grasp(a.grasps.front(), truth, 0).outcome == Outcome::success;
      const auto h = grasp::plan_grasps(models.front(), s.camera);
      hough_ok += h.status == grasp::PlanStatus::ok &&
                  grasp::evaluate_grasp(h.grasps.front(), truth, 0).outcome == Outcome::success;
    }
  ASSERT_GE(graspable, 20);
  EXPECT_GE(antipodal_ok, graspable - 2);
  EXPECT_LT(hough_ok, antipodal_ok);
}

TEST(Antipodal, NeighboursBlockTheJawsAndTooWideIsAStatus) {
  // Neighbours beside both long edges: only the 100 mm direction is left.
  const auto m = model_of(rect(100, 40));
  const grasp::Outlines sides = {model_of(rect(30, 10, 0, 0, 27)).contour, model_of(rect(30, 10, 0, 0, -27)).contour};
  const auto plan = antipodal(m, sides);
  ASSERT_EQ(plan.status, grasp::PlanStatus::ok);
  EXPECT_LT(yaw_diff_deg(plan.grasps.front().yaw, 0), 3.0);
  EXPECT_EQ(antipodal(model_of(rect(140, 120, 0.2))).status, grasp::PlanStatus::too_wide);
}

TEST(Antipodal, SameInputSameGrasps) {
  const vision::ObjectModel m = model_of(rect(70, 45, 1.1, 20, 10));
  const auto a = antipodal(m), b = antipodal(m);
  ASSERT_EQ(a.grasps.size(), b.grasps.size());
  for (std::size_t i = 0; i < a.grasps.size(); ++i) {
    EXPECT_EQ(a.grasps[i].x_mm, b.grasps[i].x_mm);
    EXPECT_EQ(a.grasps[i].yaw, b.grasps[i].yaw);
  }
}

TEST(Oracle, ATriangleAdmitsNoGraspAndARectangleDoes) {
  // Every side of an equilateral triangle faces a corner: no 5 mm contact on
  // the corner's jaw, in any direction.
  const vision::Polygon2 tri = {{-30, -17.32}, {30, -17.32}, {0, 34.64}};
  const auto none = grasp::exhaustive_grasp({truth_of(tri)}, 0);
  EXPECT_FALSE(none.grasp.has_value());
  const auto some = grasp::exhaustive_grasp({truth_of(rect(60, 30, 0.4))}, 0);
  ASSERT_TRUE(some.grasp.has_value());
  EXPECT_EQ(grasp::evaluate_grasp(*some.grasp, {truth_of(rect(60, 30, 0.4))}, 0).outcome, Outcome::success);
}

TEST(Antipodal, ContactIsNotOverstatedOnCurvesAndThinParts) {
  // The contact the planner expects against what the judge finds, on
  // rendered members of families with curved outlines and thin parts: a
  // chord across a curve, or a part the model misses, overstates it, and
  // where the judge then finds under 5 mm the grasp slips.
  int planned = 0, overstated = 0, slipped = 0, held = 0;
  for (const char* family : {"lobes", "animal", "insect", "neck", "tool", "fourier"})
    for (std::uint64_t seed = 1; seed <= 8; ++seed) {
      const vision::Scene s = family_member(family, seed, 0.41 * static_cast<double>(seed));
      const auto truth = vision::ground_truth(s);
      const auto models = vision::model_objects(vision::render(s), s.camera);
      ASSERT_FALSE(models.empty()) << family << " " << seed;
      const auto plan = antipodal(models.front());
      if (plan.status != grasp::PlanStatus::ok) continue;
      ++planned;
      const grasp::Grasp& g = plan.grasps.front();
      const grasp::Evaluation e = grasp::evaluate_grasp(g, truth, 0);
      held += e.outcome == Outcome::success;
      slipped += e.outcome == Outcome::contact_too_short;
      overstated += e.outcome != Outcome::collision_on_descent && g.contact_mm > std::min(e.contact_mm[0], e.contact_mm[1]) + 2.0;
    }
  ASSERT_GE(planned, 45);
  EXPECT_GE(held, planned - 3);
  EXPECT_LE(slipped, 2) << "of " << planned;     // 1 of 48 today
  EXPECT_LE(overstated, 2) << "of " << planned;  // by over 2 mm: 1 of 48 today
}

TEST(Antipodal, ThePixelsMustShowTheContactTheFittedLinesPromise) {
  // At 0.8 mm a pixel the fitted outline can cut a chord across a toe or an
  // ear a pixel high; a jaw it shows flush on a long face stops on the bump
  // and touches a few millimetres of it. The robustness checks ask the raw
  // contour for the contact too: on rendered animals, switching that off
  // lets grasps slip that hold with it (40 animals today: 39 held against
  // 37, 1 slipped against 3).
  grasp::AntipodalParams off;
  off.raw_contact_mm = 0;
  int held = 0, held_off = 0, slipped = 0, slipped_off = 0;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    const vision::Scene s = family_member("animal", seed, 0.41 * static_cast<double>(seed));
    const auto truth = vision::ground_truth(s);
    const auto models = vision::model_objects(vision::render(s), s.camera);
    if (models.empty()) continue;
    const auto outcome_of = [&](const grasp::PlanResult& p) {
      return p.status == grasp::PlanStatus::ok ? grasp::evaluate_grasp(p.grasps.front(), truth, 0).outcome : Outcome::no_contact;
    };
    const Outcome with = outcome_of(antipodal(models.front()));
    const Outcome without = outcome_of(grasp::AntipodalPlanner(off).plan(models.front(), {}, kCam, core::Gripper{}));
    held += with == Outcome::success;
    held_off += without == Outcome::success;
    slipped += with == Outcome::contact_too_short;
    slipped_off += without == Outcome::contact_too_short;
  }
  EXPECT_GT(held, held_off);
  EXPECT_LT(slipped, slipped_off);
}
