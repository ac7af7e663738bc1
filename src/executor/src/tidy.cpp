#include "graspack/executor/tidy.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "graspack/core/prng.hpp"
#include "graspack/validation/validator.hpp"
#include "graspack/vision/modeller.hpp"

namespace graspack::executor {
namespace {

using core::SplitMix64;

double gauss(SplitMix64& rng) {
  const double u1 = std::max(rng.uniform(), 1e-300), u2 = rng.uniform();
  return std::sqrt(-2 * std::log(u1)) * std::cos(2 * CV_PI * u2);
}

/// A rigid motion of the plane: p -> R(a) p + t.
struct Pose {
  double x = 0, y = 0, a = 0;
  [[nodiscard]] Pose compose(const Pose& o) const {  // this * o
    const double c = std::cos(a), s = std::sin(a);
    return {x + c * o.x - s * o.y, y + s * o.x + c * o.y, a + o.a};
  }
  [[nodiscard]] Pose inverse() const {
    const double c = std::cos(a), s = std::sin(a);
    return {-(c * x + s * y), -(-s * x + c * y), -a};
  }
};

/// Distance (mm) of a point outside an object's footprint; <= 0 inside.
double outside_by(const vision::TruthObject& t, double x, double y) {
  double best = 1e18;
  for (const auto& part : t.parts) {
    std::vector<cv::Point2f> c;
    for (const auto& v : part) c.emplace_back(static_cast<float>(v.x()), static_cast<float>(v.y()));
    best = std::min(best, -cv::pointPolygonTest(c, cv::Point2f(static_cast<float>(x), static_cast<float>(y)), true));
  }
  return best;
}

/// The truth object a model shows: the one that holds most of its outline
/// (within 2 mm), the topmost on ties. The box centre alone would miss
/// L-shapes and the rattle, whose box centre may lie outside them.
int match(const vision::ObjectModel& m, const std::vector<vision::TruthObject>& truth, const vision::Camera& cam) {
  std::vector<int> votes(truth.size(), 0);
  const std::size_t step = std::max<std::size_t>(1, m.contour.size() / 40);
  for (std::size_t i = 0; i < m.contour.size(); i += step) {
    const Eigen::Vector2d p = cam.pixel_to_table({m.contour[i].x, m.contour[i].y});
    for (std::size_t k = 0; k < truth.size(); ++k)
      if (outside_by(truth[k], p.x(), p.y()) <= 2.0) ++votes[k];
  }
  int best = -1;
  for (int k = static_cast<int>(truth.size()) - 1; k >= 0; --k)
    if (votes[static_cast<std::size_t>(k)] > 0 && (best < 0 || votes[static_cast<std::size_t>(k)] > votes[static_cast<std::size_t>(best)]))
      best = k;
  return best;
}

validation::Polygon to_polygon(const vision::Polygon2& p) {
  validation::Polygon out;
  for (const auto& v : p) out.push_back({v.x(), v.y()});
  return out;
}

/// Jaw zones of a stored object: beside the long sides of the box the
/// planner worked with (its model), carried along by the real motion.
std::vector<validation::Polygon> jaw_zones(const vision::Box& b, double depth) {
  if (depth <= 0) return {};
  const double c = std::cos(b.angle), s = std::sin(b.angle);
  const auto corner = [&](double u, double v) { return validation::Point{b.cx + c * u - s * v, b.cy + s * u + c * v}; };
  const double hw = b.w / 2, hh = b.h / 2;
  return {{corner(-hw, hh), corner(hw, hh), corner(hw, hh + depth), corner(-hw, hh + depth)},
          {corner(-hw, -hh - depth), corner(hw, -hh - depth), corner(hw, -hh), corner(-hw, -hh)}};
}

validation::Report check_tray(const std::vector<vision::TruthObject>& stored, const std::vector<vision::Box>& boxes,
                              const TidyParams& p) {
  validation::LayoutInput in;
  in.tray_w = p.tray_w_mm;
  in.tray_h = p.tray_h_mm;
  const double depth = p.gripper.jaw_thickness_mm + p.gripper.jaw_clearance_mm;
  for (std::size_t i = 0; i < stored.size(); ++i)
    for (std::size_t k = 0; k < stored[i].parts.size(); ++k) {
      validation::ItemInput it;
      it.footprint = to_polygon(stored[i].parts[k]);
      if (k == 0) it.jaw_zones = jaw_zones(boxes[i], depth);
      it.name = fmt::format("object {} ({})", i, stored[i].name);
      it.group = static_cast<int>(i);
      in.items.push_back(std::move(it));
    }
  return validation::validate(in);
}

const std::vector<std::string>& table_objects() {
  static const std::vector<std::string> names = {"remote_control", "music_player", "box", "pepper_shaker", "salt_shaker",
                                                 "rattle", "rectangle", "rounded_rectangle", "ellipse", "l_shape"};
  return names;
}

}  // namespace

ExecutionErrors ExecutionErrors::level(const std::string& name) {
  if (name == "none") return {};
  if (name == "low") return {0.5, 0.5, 0.3, 0.5, 0.5};
  if (name == "medium") return {1.0, 1.0, 0.5, 1.0, 1.0};
  if (name == "high") return {3.0, 3.0, 1.5, 3.0, 3.0};
  throw std::invalid_argument(fmt::format("unknown error level '{}': expected none, low, medium or high", name));
}

vision::Scene random_table(int n, std::uint64_t seed) {
  if (n < 1 || n > 60) throw std::invalid_argument("a table holds 1..60 objects");
  SplitMix64 rng(core::mix_seed(seed, 0x7ab1e));
  vision::Scene scene;
  scene.seed = seed;
  for (int i = 0; i < n; ++i) {
    vision::SceneObject o;
    o.spec.name = table_objects()[rng.below(table_objects().size())];
    o.spec.seed = rng.next();
    for (int attempt = 0; attempt < 30; ++attempt) {
      o.x_mm = -210 + 420 * rng.uniform();
      o.y_mm = -155 + 310 * rng.uniform();
      o.theta = 2 * CV_PI * rng.uniform();
      vision::Scene one;
      one.objects = {o};
      try {
        vision::check_scene_in_view(one, "");
        break;
      } catch (const std::exception&) {
        o.x_mm = o.y_mm = 0;
      }
    }
    scene.objects.push_back(o);
  }
  return scene;
}

TidyResult tidy(const vision::Scene& table, const TidyParams& p, std::uint64_t seed, bool keep_images) {
  using Clock = std::chrono::steady_clock;
  TidyResult res;
  SplitMix64 rng(core::mix_seed(seed, 0xe8ec));
  const std::size_t n = table.objects.size();
  std::vector<bool> on_table(n, true), given_up(n, false);
  std::vector<int> attempts(n, 0);
  // The tray's camera: straight above its centre, high enough to see it whole.
  const double h = std::max((p.tray_w_mm + 60) * 600 / 640, (p.tray_h_mm + 60) * 600 / 480);
  vision::Scene& tray = res.tray_scene;
  tray.camera = vision::Camera::looking_down(h, p.tray_w_mm / 2, p.tray_h_mm / 2);
  tray.render = table.render;
  packing::OnlinePacker packer(packing::from_mm(p.tray_w_mm), packing::from_mm(p.tray_h_mm), p.packing);
  std::vector<vision::Box> stored_boxes;  // the modelled boxes, moved as the objects really moved
  const int max_steps = static_cast<int>(n) * (p.max_attempts + 1) + 1;

  for (int step = 0; step < max_steps; ++step) {
    // The table as it is now: a fresh image every step.
    vision::Scene now = table;
    now.objects.clear();
    std::vector<int> index;  // scene position -> original object
    for (std::size_t i = 0; i < n; ++i)
      if (on_table[i]) {
        now.objects.push_back(table.objects[i]);
        index.push_back(static_cast<int>(i));
      }
    bool any = false;
    for (int i : index) any = any || !given_up[static_cast<std::size_t>(i)];
    if (!any) break;
    now.seed = core::mix_seed(seed, static_cast<std::uint64_t>(step));
    const cv::Mat img = vision::render(now);
    const auto truth = vision::ground_truth(now);
    Step st;
    st.step = step;
    const auto t0 = Clock::now();
    const auto models = vision::model_objects(img, now.camera);
    // The topmost object still to be moved.
    int pick = -1, target = -1;
    // Only whole outlines: an occluded model's box is its visible part only,
    // and delivering on it would collide in the tray.
    for (std::size_t m = 0; m < models.size() && pick < 0; ++m) {
      if (models[m].occluded || models[m].touches_border) continue;
      const int k = match(models[m], truth, now.camera);
      if (k >= 0 && !given_up[static_cast<std::size_t>(index[static_cast<std::size_t>(k)])]) {
        pick = static_cast<int>(m);
        target = k;
      }
    }
    if (pick < 0) {  // nothing left that the camera can make out whole
      for (int i : index) given_up[static_cast<std::size_t>(i)] = true;
      break;
    }
    const vision::ObjectModel& model = models[static_cast<std::size_t>(pick)];
    const int obj = index[static_cast<std::size_t>(target)];
    st.object = obj;
    st.name = truth[static_cast<std::size_t>(target)].name;
    // Delivery first (the paper's order): a place for the modelled box.
    packing::OnlinePacker trial = packer;
    const auto place = trial.place(packing::from_mm(model.box_mm.w), packing::from_mm(model.box_mm.h));
    if (!place) {
      st.grasp_outcome = "no_place";
      st.plan_ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
      given_up[static_cast<std::size_t>(obj)] = true;
      st.stored = static_cast<int>(tray.objects.size());
      st.regraspable = res.steps.empty() ? 0 : res.steps.back().regraspable;
      res.steps.push_back(st);
      continue;
    }
    std::vector<std::vector<cv::Point>> obstacles;
    for (std::size_t m = 0; m < models.size(); ++m)
      if (static_cast<int>(m) != pick && !models[m].occluded) obstacles.push_back(models[m].contour);
    const grasp::PlanResult plan = grasp::plan_grasps(model, now.camera, p.gripper, {}, obstacles);
    st.plan_ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    if (keep_images) {
      // The step's camera image with its grasp: regions red, supporting line green, box light blue.
      cv::Mat shown = img.clone();
      const cv::RotatedRect rr(cv::Point2f(static_cast<float>(model.box_px.cx), static_cast<float>(model.box_px.cy)),
                               cv::Size2f(static_cast<float>(model.box_px.w), static_cast<float>(model.box_px.h)),
                               static_cast<float>(model.box_px.angle * 180 / CV_PI));
      cv::Point2f v[4];
      rr.points(v);
      for (int i = 0; i < 4; ++i) cv::line(shown, v[i], v[(i + 1) % 4], cv::Scalar(255, 200, 120), 1, cv::LINE_AA);
      if (plan.status == grasp::PlanStatus::ok) {
        const auto& a = plan.grasps.front().regions_px[0];
        const auto& b = plan.grasps.front().regions_px[1];
        cv::line(shown, cv::Point2d((a.x0 + a.x1) / 2, (a.y0 + a.y1) / 2), cv::Point2d((b.x0 + b.x1) / 2, (b.y0 + b.y1) / 2),
                 cv::Scalar(0, 200, 0), 2, cv::LINE_AA);
        cv::line(shown, cv::Point2d(a.x0, a.y0), cv::Point2d(a.x1, a.y1), cv::Scalar(0, 0, 255), 3, cv::LINE_AA);
        cv::line(shown, cv::Point2d(b.x0, b.y0), cv::Point2d(b.x1, b.y1), cv::Scalar(0, 0, 255), 3, cv::LINE_AA);
      }
      res.step_images.push_back(shown);
    }
    const auto failed = [&](std::string why) {
      st.grasp_outcome = std::move(why);
      if (++attempts[static_cast<std::size_t>(obj)] >= p.max_attempts) given_up[static_cast<std::size_t>(obj)] = true;
      st.stored = static_cast<int>(tray.objects.size());
      st.regraspable = res.steps.empty() ? 0 : res.steps.back().regraspable;
      res.steps.push_back(st);
    };
    if (plan.status != grasp::PlanStatus::ok) {
      failed("plan:" + std::string(grasp::name(plan.status)));
      continue;
    }
    // Pick with the robot's errors; the exact check decides.
    const grasp::Grasp& planned = plan.grasps.front();
    grasp::Grasp actual = planned;
    const ExecutionErrors& e = p.errors;
    actual.x_mm += e.position_mm * gauss(rng);
    actual.y_mm += e.position_mm * gauss(rng);
    actual.yaw += e.yaw_deg * CV_PI / 180 * gauss(rng);
    actual.opening_mm += e.opening_mm * gauss(rng);
    const grasp::Evaluation ev = grasp::evaluate_grasp(actual, truth, target, p.gripper);
    if (ev.outcome != grasp::Outcome::success) {
      failed(std::string(grasp::name(ev.outcome)));
      continue;
    }
    st.grasp_outcome = "success";
    // The object in the gripper: centred by the closing jaws, then slipping.
    const vision::SceneObject& src = table.objects[static_cast<std::size_t>(obj)];
    const Pose grip{actual.x_mm, actual.y_mm, actual.yaw};
    Pose object{src.x_mm, src.y_mm, src.theta};
    object.x += ev.centre_offset_mm * std::cos(actual.yaw);
    object.y += ev.centre_offset_mm * std::sin(actual.yaw);
    const double slip = e.slip_mm * gauss(rng);
    object.x += -slip * std::sin(actual.yaw);
    object.y += slip * std::cos(actual.yaw);
    object.a += e.slip_deg * CV_PI / 180 * gauss(rng);
    const Pose in_grip = grip.inverse().compose(object);
    // Place: move the gripper so the modelled box would land on the planned box.
    const packing::Rect& r = place->item;
    const double pcx = packing::to_mm(r.x + r.w / 2), pcy = packing::to_mm(r.y + r.h / 2);
    const double target_angle = place->rotated ? CV_PI / 2 : 0;
    const double turn = std::remainder(target_angle - model.box_mm.angle, CV_PI);
    const double ct = std::cos(turn), sn = std::sin(turn);
    const Pose move{pcx - (ct * model.box_mm.cx - sn * model.box_mm.cy), pcy - (sn * model.box_mm.cx + ct * model.box_mm.cy), turn};
    Pose place_grip = move.compose(Pose{planned.x_mm, planned.y_mm, planned.yaw});
    place_grip.x += e.position_mm * gauss(rng);
    place_grip.y += e.position_mm * gauss(rng);
    place_grip.a += e.yaw_deg * CV_PI / 180 * gauss(rng);
    const Pose final_pose = place_grip.compose(in_grip);
    vision::SceneObject stored = src;
    stored.x_mm = final_pose.x;
    stored.y_mm = final_pose.y;
    stored.theta = final_pose.a;
    tray.objects.push_back(stored);
    {
      const Pose motion = final_pose.compose(Pose{src.x_mm, src.y_mm, src.theta}.inverse());
      const Pose box = motion.compose(Pose{model.box_mm.cx, model.box_mm.cy, model.box_mm.angle});
      stored_boxes.push_back(vision::Box{box.x, box.y, model.box_mm.w, model.box_mm.h, box.a});
    }
    packer = std::move(trial);
    on_table[static_cast<std::size_t>(obj)] = false;
    st.placed = true;
    const auto tray_truth = vision::ground_truth(tray);
    const vision::TruthObject& real = tray_truth.back();
    st.x_mm = real.box_cx;
    st.y_mm = real.box_cy;
    st.yaw_deg = real.box_angle * 180 / CV_PI;
    st.pos_err_mm = std::hypot(real.box_cx - pcx, real.box_cy - pcy);
    // Exact checks of the tray: did this object land on another or outside?
    const validation::Report rep = check_tray(tray_truth, stored_boxes, p);
    const int me = static_cast<int>(tray_truth.size()) - 1;
    for (const auto& v : rep.violations) {
      if (v.check != validation::Check::items_overlap && v.check != validation::Check::item_outside_tray) continue;
      // Item indices are per part: map back to objects by counting parts.
      int part = 0, ga = -1, gb = -1;
      for (int o = 0; o <= me; ++o)
        for (std::size_t k = 0; k < tray_truth[static_cast<std::size_t>(o)].parts.size(); ++k, ++part) {
          if (part == v.a) ga = o;
          if (part == v.b) gb = o;
        }
      st.collision = st.collision || ga == me || gb == me;
    }
    // Regrasp: every stored object from an image of the tray.
    if (p.regrasp_check) {
      vision::Scene shot = tray;
      shot.seed = core::mix_seed(seed, 0x10000u + static_cast<std::uint64_t>(step));
      const auto tray_models = vision::model_objects(vision::render(shot), tray.camera);
      int ok = 0;
      for (int j = 0; j <= me; ++j) {
        const vision::ObjectModel* mj = nullptr;
        for (const auto& m : tray_models)
          if (match(m, tray_truth, tray.camera) == j) {
            mj = &m;
            break;
          }
        if (!mj) continue;
        std::vector<std::vector<cv::Point>> others;
        for (const auto& m : tray_models)
          if (&m != mj) others.push_back(m.contour);
        const auto rp = grasp::plan_grasps(*mj, tray.camera, p.gripper, {}, others);
        if (rp.status == grasp::PlanStatus::ok &&
            grasp::evaluate_grasp(rp.grasps.front(), tray_truth, j, p.gripper).outcome == grasp::Outcome::success)
          ++ok;
      }
      st.regraspable = ok;
    }
    st.stored = static_cast<int>(tray.objects.size());
    res.steps.push_back(st);
  }

  TidySummary& s = res.summary;
  s.objects = static_cast<int>(n);
  s.moved = static_cast<int>(tray.objects.size());
  s.left_behind = s.objects - s.moved;
  s.steps = static_cast<int>(res.steps.size());
  for (const Step& st : res.steps) s.collisions += st.collision;
  s.regraspable = res.steps.empty() ? 0 : res.steps.back().regraspable;
  const validation::Report final_rep = check_tray(vision::ground_truth(tray), stored_boxes, p);
  s.density = final_rep.density;
  s.tray_valid = final_rep.valid();
  if (!final_rep.valid()) s.first_violation = final_rep.violations.front().message;
  return res;
}

}  // namespace graspack::executor
