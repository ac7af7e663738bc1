// The tidy-up's tray loop (TidyRun): perceive, pick, deliver, grasp, carry,
// check, and under observe and correct look at the tray and act on it.
#include "graspack/executor/tidy.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <optional>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <tuple>

#include "graspack/core/prng.hpp"
#include "graspack/grasp/draw.hpp"
#include "graspack/grasp/target.hpp"
#include "graspack/packing/lookahead.hpp"
#include "graspack/validation/validator.hpp"
#include "graspack/vision/model_accuracy.hpp"
#include "graspack/vision/modeller.hpp"
#include "graspack/executor/observe.hpp"
#include "tray_check.hpp"

namespace graspack::executor {
namespace {

using core::SplitMix64;
using detail::check_tray;
using detail::grasp_at_zones;
using detail::jaw_zones;
using detail::zone_place;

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


}  // namespace



namespace {

/// A burst of noise over a random rectangle of one camera image, a half to
/// three quarters of its width and height (fault injection).
void noise_burst(cv::Mat& image, std::uint64_t seed) {
  cv::RNG rng(seed);
  const int w = image.cols / 2 + rng.uniform(0, image.cols / 4), h = image.rows / 2 + rng.uniform(0, image.rows / 4);
  const cv::Rect r(rng.uniform(0, image.cols - w + 1), rng.uniform(0, image.rows - h + 1), w, h);
  cv::Mat noise(h, w, CV_16SC3);
  rng.fill(noise, cv::RNG::NORMAL, 0, 60);
  cv::Mat roi;
  image(r).convertTo(roi, CV_16SC3);
  roi += noise;
  roi.convertTo(image(r), image.type());
}

/// One tidy-up in named stages: perceive the table, pick the top object,
/// deliver (find its place), plan the grasp, execute pick and place with the
/// robot's errors, check the tray exactly, check every stored object for
/// regrasping, and under observe and correct look at the tray and act on it.
/// The random draws happen in a fixed order, so a seed gives the same
/// tidy-up everywhere; faults draw from their own stream.
class TidyRun {
 public:
  TidyRun(const vision::Scene& table, const TidyParams& p, std::uint64_t seed, bool keep_images)
      : table_(table),
        p_(p),
        seed_(seed),
        keep_images_(keep_images),
        rng_(core::mix_seed(seed, 0xe8ec)),
        faults_(core::mix_seed(seed, 0xfa17)),
        n_(table.objects.size()),
        on_table_(n_, true),
        given_up_(n_, false),
        kept_(n_, false),
        regrasp_failures_(n_, 0),
        attempts_(n_, 0),
        packer_(packing::from_mm(p.tray_w_mm), packing::from_mm(p.tray_h_mm), p.packing),
        planner_(grasp::make_grasp_planner(p.planner)) {
    // The tray's camera: straight above its centre, high enough to see it
    // whole. (Seeing 60 mm around it instead of 30 let the loop regrasp more
    // objects that landed across a wall, but the coarser pixels cost more
    // regrasps elsewhere: 97.5 % instead of 100 % at medium errors.)
    const double h = std::max((p.tray_w_mm + 60) * 600 / 640, (p.tray_h_mm + 60) * 600 / 480);
    res_.tray_scene.camera = vision::Camera::looking_down(h, p.tray_w_mm / 2, p.tray_h_mm / 2);
    res_.tray_scene.render = table.render;
    observe_.tray_w_mm = p.tray_w_mm;
    observe_.tray_h_mm = p.tray_h_mm;
    observe_.zone_depth_mm = p.gripper.jaw_thickness_mm + p.gripper.jaw_clearance_mm;
    observe_.clearance_mm = p.observe_clearance_mm;
    if (p.pick_clearance_mm > 0) pick_gripper_.jaw_clearance_mm = p.pick_clearance_mm;
  }

  TidyResult run() {
    const int max_steps = static_cast<int>(n_) * (p_.max_attempts + 1) + 1;
    for (int step = 0; step < max_steps; ++step)
      if (!take_step(step)) break;
    summarise();
    return std::move(res_);
  }

 private:
  struct View {  // the table as the camera sees it at one step
    vision::Scene scene;
    std::vector<int> index;  // scene position -> original object
    cv::Mat image;
    std::vector<vision::TruthObject> truth;
    std::vector<vision::ObjectModel> models;
  };

  /// The tray as its camera saw it after an action (observe and correct).
  struct Look {
    std::vector<vision::ObjectModel> models;
    TrayObservation seen;
    std::vector<std::vector<grasp::Grasp>> regrasps;   // per slot: the grasps planned on its model, best first
    std::vector<grasp::PlanStatus> plan_status;        // per slot: how planning it went
    std::vector<TrayIssue> violations;
  };

  using Clock = std::chrono::steady_clock;

  [[nodiscard]] bool looking() const { return p_.loop != TrayLoop::open; }
  [[nodiscard]] bool picks_open_wider() const { return pick_gripper_.jaw_clearance_mm != p_.gripper.jaw_clearance_mm; }

  /// One step; false when nothing is left to try.
  bool take_step(int step) {
    std::optional<View> view = perceive(step);
    if (!view) return false;
    Step st;
    st.step = step;
    const auto t0 = Clock::now();
    view->models = vision::model_objects(view->image, view->scene.camera, vision::modeller_params_for(view->scene));
    const auto target = pick(*view);
    if (!target) {  // nothing left that the camera can make out whole
      for (int i : view->index) given_up_[static_cast<std::size_t>(i)] = true;
      return false;
    }
    const auto& [chosen, k] = *target;
    const vision::ObjectModel& model = view->models[chosen.model];
    const int obj = view->index[static_cast<std::size_t>(k)];
    st.object = obj;
    st.name = view->truth[static_cast<std::size_t>(k)].name;
    // Delivery first (the paper's order): a place for the modelled box.
    if (keep_images_) {
      res_.step_images.push_back({step, view->image.clone(), vision::scene_spec_json(view->scene)});
      grasp::draw_box(res_.step_images.back().image, model.box_px);
    }
    packing::OnlinePacker trial = packer_;
    const auto place = trial.place(packing::from_mm(model.box_mm.w), packing::from_mm(model.box_mm.h));
    if (!place) {
      st.outcome = NoPlace{};
      st.plan_ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
      given_up_[static_cast<std::size_t>(obj)] = true;
      record_unmoved(st);
      return true;
    }
    grasp::PlanResult plan = planner_->plan(model, chosen.obstacles, vision::camera_for(model, view->scene.camera), pick_gripper_);
    if (plan.status != grasp::PlanStatus::ok && picks_open_wider())
      plan = planner_->plan(model, chosen.obstacles, vision::camera_for(model, view->scene.camera), p_.gripper);
    st.plan_ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    if (keep_images_ && plan.status == grasp::PlanStatus::ok) grasp::draw_grasp(res_.step_images.back().image, plan.grasps.front());
    if (plan.status != grasp::PlanStatus::ok) {
      failed(st, obj, plan.status);
      return true;
    }
    const std::optional<Landing> landing =
        carry(st, table_.objects[static_cast<std::size_t>(obj)], view->truth, k, model, plan.grasps.front(), *place);
    if (!landing) {
      failed(st, obj, st.outcome);
      return true;
    }
    store(*landing, obj);
    packer_ = std::move(trial);
    on_table_[static_cast<std::size_t>(obj)] = false;
    const std::vector<vision::TruthObject> tray_truth = landed(st);
    if (!looking()) {
      if (p_.regrasp_check) st.regraspable = regraspable(tray_truth, step);
      st.stored = static_cast<int>(res_.tray_scene.objects.size());
      res_.steps.push_back(st);
      return true;
    }
    close_loop(st, step);
    return true;
  }

  /// A fresh image of what is still on the table; nullopt when every object
  /// left has been given up.
  std::optional<View> perceive(int step) {
    View v;
    v.scene = table_;
    v.scene.objects.clear();
    bool any = false;
    for (std::size_t i = 0; i < n_; ++i)
      if (on_table_[i]) {
        v.scene.objects.push_back(table_.objects[i]);
        v.index.push_back(static_cast<int>(i));
        any = any || !given_up_[i];
      }
    if (!any) return std::nullopt;
    v.scene.seed = core::mix_seed(seed_, static_cast<std::uint64_t>(step));
    v.image = vision::render(v.scene);
    v.truth = vision::ground_truth(v.scene);
    return v;
  }

  /// The whole object still to be moved that the pick order takes, and
  /// which truth object it shows: the topmost (the paper's order), or the
  /// one the delivery planner places best now (where none fits, the topmost,
  /// which then finds no place).
  std::optional<std::pair<grasp::Target, int>> pick(const View& v) const {
    std::vector<std::pair<std::size_t, int>> pickable;  // (model, truth object), topmost first
    for (std::size_t m = 0; m < v.models.size(); ++m) {
      if (v.models[m].occluded || v.models[m].touches_border) continue;
      const int k = vision::shown_truth(v.models[m], v.truth, v.scene.camera);
      if (k >= 0 && !given_up_[static_cast<std::size_t>(v.index[static_cast<std::size_t>(k)])]) pickable.emplace_back(m, k);
      if (p_.pick_order == PickOrder::paper && !pickable.empty()) break;
    }
    if (pickable.empty()) return std::nullopt;
    std::size_t chosen = 0;
    if (p_.pick_order == PickOrder::best_place) {
      std::vector<packing::ItemBox> boxes;
      for (const auto& [m, k] : pickable)
        boxes.push_back({packing::from_mm(v.models[m].box_mm.w), packing::from_mm(v.models[m].box_mm.h)});
      if (const auto best = packing::place_best(packer_, packing::from_mm(p_.tray_w_mm), packing::from_mm(p_.tray_h_mm), boxes))
        chosen = best->item;
    }
    const auto [m, k] = pickable[chosen];
    return std::pair{grasp::Target{m, grasp::obstacles_for(v.models, m)}, k};
  }

  void record_unmoved(Step& st) {
    st.stored = static_cast<int>(res_.tray_scene.objects.size());
    st.regraspable = res_.steps.empty() ? 0 : res_.steps.back().regraspable;
    res_.steps.push_back(st);
  }

  void failed(Step& st, int obj, StepOutcome why) {
    st.outcome = why;
    if (++attempts_[static_cast<std::size_t>(obj)] >= p_.max_attempts) given_up_[static_cast<std::size_t>(obj)] = true;
    record_unmoved(st);
  }

  /// Where an object landed: its pose, the modelled box carried along by the
  /// real motion, and the box it was planned to land on.
  struct Landing {
    vision::SceneObject object;
    vision::Box box, planned;
    ZonePlace zones;  // where the planner reserved its jaw zones
  };

  /// The gripper closes on truth object k with the robot's errors; the exact
  /// check says whether the grasp holds.
  std::pair<grasp::Grasp, grasp::Evaluation> grip(const grasp::Grasp& planned, const std::vector<vision::TruthObject>& truth,
                                                  int k) {
    grasp::Grasp actual = planned;
    const ExecutionErrors& e = p_.errors;
    actual.x_mm += e.position_mm * gauss(rng_);
    actual.y_mm += e.position_mm * gauss(rng_);
    actual.yaw += e.yaw_deg * CV_PI / 180 * gauss(rng_);
    actual.opening_mm += e.opening_mm * gauss(rng_);
    return {actual, grasp::evaluate_grasp(actual, truth, k, p_.gripper)};
  }

  /// Pick `src` (truth object k of `truth`) with the robot's errors (the
  /// exact check decides whether the grasp holds), then place it so the
  /// modelled box would land on the planned box. nullopt when the grasp
  /// failed; st.outcome says how it went.
  std::optional<Landing> carry(Step& st, const vision::SceneObject& src, const std::vector<vision::TruthObject>& truth, int k,
                               const vision::ObjectModel& model, const grasp::Grasp& planned, const packing::Placement& place) {
    const auto [actual, ev] = grip(planned, truth, k);
    const ExecutionErrors& e = p_.errors;
    st.outcome = ev.outcome;
    if (ev.outcome != grasp::Outcome::success) return std::nullopt;
    // The object in the gripper: centred by the closing jaws, then slipping.
    const Pose grip{actual.x_mm, actual.y_mm, actual.yaw};
    Pose object{src.x_mm, src.y_mm, src.theta};
    object.x += ev.centre_offset_mm * std::cos(actual.yaw);
    object.y += ev.centre_offset_mm * std::sin(actual.yaw);
    const double slip = e.slip_mm * gauss(rng_);
    object.x += -slip * std::sin(actual.yaw);
    object.y += slip * std::cos(actual.yaw);
    object.a += e.slip_deg * CV_PI / 180 * gauss(rng_);
    const Pose in_grip = grip.inverse().compose(object);
    const packing::Rect& r = place.item;
    planned_cx_ = packing::to_mm(r.x + r.w / 2);
    planned_cy_ = packing::to_mm(r.y + r.h / 2);
    const double target_angle = place.rotated ? CV_PI / 2 : 0;
    const double turn = std::remainder(target_angle - model.box_mm.angle, CV_PI);
    const double ct = std::cos(turn), sn = std::sin(turn);
    const Pose move{planned_cx_ - (ct * model.box_mm.cx - sn * model.box_mm.cy),
                    planned_cy_ - (sn * model.box_mm.cx + ct * model.box_mm.cy), turn};
    Pose place_grip = move.compose(Pose{planned.x_mm, planned.y_mm, planned.yaw});
    place_grip.x += e.position_mm * gauss(rng_);
    place_grip.y += e.position_mm * gauss(rng_);
    place_grip.a += e.yaw_deg * CV_PI / 180 * gauss(rng_);
    Pose final_pose = place_grip.compose(in_grip);
    inject_landing_fault(st, final_pose);
    Landing l;
    l.object = src;
    l.object.x_mm = final_pose.x;
    l.object.y_mm = final_pose.y;
    l.object.theta = final_pose.a;
    const Pose motion = final_pose.compose(Pose{src.x_mm, src.y_mm, src.theta}.inverse());
    const Pose box = motion.compose(Pose{model.box_mm.cx, model.box_mm.cy, model.box_mm.angle});
    l.box = vision::Box{box.x, box.y, model.box_mm.w, model.box_mm.h, box.a};
    l.planned = vision::Box{planned_cx_, planned_cy_, model.box_mm.w, model.box_mm.h, target_angle};
    l.zones = zone_place(place, p_, target_angle);
    st.placed = true;
    return l;
  }

  /// A drop on the way or a slide after release (Faults), turning the pose
  /// the errors gave; drawn only when such faults are asked for.
  void inject_landing_fault(Step& st, Pose& pose) {
    const Faults& f = p_.faults;
    if (f.drop <= 0 && f.slip <= 0) return;
    const double u_drop = faults_.uniform(), u_slip = faults_.uniform(), dir = 2 * CV_PI * faults_.uniform();
    const double size = faults_.uniform(), turn = 2 * faults_.uniform() - 1;
    if (u_drop < f.drop) {
      pose.x += (10 + 30 * size) * std::cos(dir);
      pose.y += (10 + 30 * size) * std::sin(dir);
      pose.a += CV_PI / 4 * turn;
      add_fault(st, "drop");
    } else if (u_slip < f.slip) {
      pose.x += f.slip_mm * (0.5 + 0.5 * size) * std::cos(dir);
      pose.y += f.slip_mm * (0.5 + 0.5 * size) * std::sin(dir);
      pose.a += 5 * CV_PI / 180 * turn;
      add_fault(st, "slip");
    }
  }

  void add_fault(Step& st, const char* what) {
    st.fault += st.fault.empty() ? what : std::string("+") + what;
    ++res_.summary.faults;
  }

  /// The object is in the tray now, on top of everything there.
  void store(const Landing& l, int obj) {
    res_.tray_scene.objects.push_back(l.object);
    stored_boxes_.push_back(l.box);
    zone_places_.push_back(l.zones);
    expected_.push_back(l.planned);
    tray_object_.push_back(obj);
  }

  void unstore(std::size_t slot) {
    const auto at = [slot](auto& v) { v.erase(v.begin() + static_cast<std::ptrdiff_t>(slot)); };
    at(res_.tray_scene.objects);
    at(stored_boxes_);
    at(zone_places_);
    at(expected_);
    at(tray_object_);
  }

  /// The newest object's real pose, how far it landed from its planned box,
  /// and whether it landed on another or outside (exact check of the tray).
  /// Returns the tray's ground truth it checked.
  std::vector<vision::TruthObject> landed(Step& st) {
    const auto tray_truth = vision::ground_truth(res_.tray_scene);
    const vision::TruthObject& real = tray_truth.back();
    st.x_mm = real.box_cx;
    st.y_mm = real.box_cy;
    st.yaw_deg = real.box_angle * 180 / CV_PI;
    st.pos_err_mm = std::hypot(real.box_cx - planned_cx_, real.box_cy - planned_cy_);
    const validation::Report rep = check_tray(tray_truth, stored_boxes_, zone_places_, p_);
    const int me = static_cast<int>(tray_truth.size()) - 1;
    for (const auto& v : rep.violations) {
      if (v.check != validation::Check::items_overlap && v.check != validation::Check::item_outside_tray) continue;
      // Item indices are per part: map back to objects by counting parts.
      int part = 0, ga = -1, gb = -1;
      for (int o = 0; o <= me; ++o)
        for (std::size_t q = 0; q < tray_truth[static_cast<std::size_t>(o)].parts.size(); ++q, ++part) {
          if (part == v.a) ga = o;
          if (part == v.b) gb = o;
        }
      st.collision = st.collision || ga == me || gb == me;
    }
    return tray_truth;
  }

  /// The regrasps of the object in `slot`, seen as models[m] in an image of
  /// the tray, best first: the planner's on the model, the others' models
  /// its obstacles; with its jaw zones at one place, the grasp there
  /// (grasp_at_zones, no planning).
  std::pair<grasp::PlanStatus, std::vector<grasp::Grasp>> plan_regrasps(const std::vector<vision::ObjectModel>& models,
                                                                       std::size_t m, std::size_t slot) const {
    if (zone_places_[slot].length_mm > 0)
      return {grasp::PlanStatus::ok, {grasp_at_zones(models[m].box_mm, zone_places_[slot], p_.gripper, observe_.square_ratio)}};
    grasp::PlanResult rp = planner_->plan(models[m], grasp::obstacles_for(models, m, true),
                                              vision::camera_for(models[m], res_.tray_scene.camera), p_.gripper);
    return {rp.status, std::move(rp.grasps)};
  }

  /// Every stored object, modelled from an image of the tray, grasped anew.
  int regraspable(const std::vector<vision::TruthObject>& tray_truth, int step) const {
    const vision::Scene& tray = res_.tray_scene;
    vision::Scene shot = tray;
    shot.seed = core::mix_seed(seed_, 0x10000u + static_cast<std::uint64_t>(step));
    const auto tray_models = vision::model_objects(vision::render(shot), tray.camera, vision::modeller_params_for(shot));
    int ok = 0;
    for (int j = 0; j < static_cast<int>(tray_truth.size()); ++j) {
      std::size_t mj = tray_models.size();
      for (std::size_t m = 0; m < tray_models.size() && mj == tray_models.size(); ++m)
        if (vision::shown_truth(tray_models[m], tray_truth, tray.camera) == j) mj = m;
      if (mj == tray_models.size()) continue;
      const auto [status, grasps] = plan_regrasps(tray_models, mj, static_cast<std::size_t>(j));
      if (status == grasp::PlanStatus::ok &&
          grasp::evaluate_grasp(grasps.front(), tray_truth, j, p_.gripper).outcome == grasp::Outcome::success)
        ++ok;
    }
    return ok;
  }

  // ---- Observe and correct ------------------------------------------------

  std::vector<std::string> slot_names() const {
    std::vector<std::string> names;
    for (const int obj : tray_object_)
      names.push_back(fmt::format("object {} ({})", obj, table_.objects[static_cast<std::size_t>(obj)].spec.name));
    return names;
  }

  /// The tray's image after an action, modelled and matched to the stored
  /// objects; a second and third image when the first does not add up (an
  /// object unseen, a blob nobody explains: noise, most likely). Then the
  /// regrasp of every seen object is planned on its model (the regrasp
  /// check), and the row says what was seen wrong. The planner's tray becomes
  /// the observed boxes.
  Look look(Step& row, int step) {
    Look lk;
    const vision::Scene& tray = res_.tray_scene;
    std::string retakes;
    cv::Mat shown;
    for (int take = 0;; ++take) {
      vision::Scene shot = tray;
      // The first look of a step is the regrasp check's image of the open loop.
      shot.seed = row.round == 0 && take == 0
                      ? core::mix_seed(seed_, 0x10000u + static_cast<std::uint64_t>(step))
                      : core::mix_seed(seed_, 0x20000u + 256 * static_cast<std::uint64_t>(step) +
                                                  8 * static_cast<std::uint64_t>(row.round) + static_cast<std::uint64_t>(take));
      cv::Mat image = vision::render(shot);
      if (p_.faults.noise > 0 && faults_.uniform() < p_.faults.noise) {
        noise_burst(image, faults_.next());
        add_fault(row, "noise");
      }
      lk.models = vision::model_objects(image, tray.camera, p_.tray_modeller);
      if (keep_images_) shown = image;
      const auto t0 = Clock::now();
      lk.seen = observe_tray(lk.models, expected_, observe_, zone_places_);
      row.observe_ms += std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
      const bool adds_up = lk.seen.unexplained_models == 0 &&
                           std::find(lk.seen.model_of.begin(), lk.seen.model_of.end(), -1) == lk.seen.model_of.end();
      if (adds_up || take == 2) break;
      retakes += fmt::format("image {} shows {} objects for {}; ", take + 1, lk.models.size(), expected_.size());
    }
    const std::vector<vision::TruthObject> tray_truth = vision::ground_truth(tray);
    lk.regrasps.assign(expected_.size(), {});
    lk.plan_status.assign(expected_.size(), grasp::PlanStatus::no_contour);
    // Correct needs the regrasps; observe plans them for the regrasp check only.
    const bool want_regrasps = p_.loop == TrayLoop::correct || p_.regrasp_check;
    for (std::size_t j = 0; j < expected_.size() && want_regrasps; ++j) {
      const int m = lk.seen.model_of[j];
      if (m < 0) continue;
      const auto mm = static_cast<std::size_t>(m);
      std::tie(lk.plan_status[j], lk.regrasps[j]) = plan_regrasps(lk.models, mm, j);
      if (lk.plan_status[j] == grasp::PlanStatus::ok) {
        // The metric, not the loop: does that grasp hold on the real object?
        if (p_.regrasp_check &&
            grasp::evaluate_grasp(lk.regrasps[j].front(), tray_truth, static_cast<int>(j), p_.gripper).outcome == grasp::Outcome::success)
          ++row.regraspable;
      } else {
        lk.seen.issues.push_back({TrayIssue::Kind::no_regrasp, static_cast<int>(j), -1, 0});
      }
    }
    std::string seen = retakes;
    const auto names = slot_names();
    for (const TrayIssue& i : lk.seen.issues) {
      if (i.violation()) lk.violations.push_back(i);
      seen += describe(i, names) + "; ";
    }
    if (seen.size() >= 2) seen.resize(seen.size() - 2);
    row.seen = seen;
    row.issues = static_cast<int>(lk.violations.size());
    row.stored = static_cast<int>(tray.objects.size());
    if (!row.fault.empty() && !row.seen.empty()) ++res_.summary.faults_seen;
    if (keep_images_) res_.tray_images.emplace_back(fmt::format("{:02}_{}", step, row.round), draw_look(shown.clone(), lk));
    // Expect each seen object where it was seen; plan around what was seen.
    for (std::size_t j = 0; j < expected_.size(); ++j)
      if (lk.seen.model_of[j] >= 0) expected_[j] = stored_boxes_[j] = lk.seen.boxes[j];
    packer_.observe(lk.seen.tray_items);
    return lk;
  }

  /// The observed boxes and their jaw zones over the tray's image: red for
  /// objects in a violation, green for the rest.
  cv::Mat draw_look(cv::Mat image, const Look& lk) const {
    const vision::Camera& cam = res_.tray_scene.camera;
    const auto poly = [&](const vision::Box& b, const cv::Scalar& colour, int thickness) {
      const double c = std::cos(b.angle), s = std::sin(b.angle);
      std::vector<cv::Point> px;
      for (const auto& [u, v] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}) {
        const Eigen::Vector2d p = cam.table_to_pixel(
            {b.cx + c * u * b.w / 2 - s * v * b.h / 2, b.cy + s * u * b.w / 2 + c * v * b.h / 2});
        px.emplace_back(static_cast<int>(std::lround(p.x())), static_cast<int>(std::lround(p.y())));
      }
      cv::polylines(image, px, true, colour, thickness, cv::LINE_AA);
    };
    const double depth = observe_.zone_depth_mm;
    for (std::size_t j = 0; j < lk.seen.boxes.size(); ++j) {
      bool bad = false;
      for (const TrayIssue& i : lk.violations) bad = bad || i.slot == static_cast<int>(j) || i.other == static_cast<int>(j);
      const cv::Scalar colour = bad ? cv::Scalar(0, 0, 230) : cv::Scalar(0, 170, 0);
      const vision::Box& b = lk.seen.boxes[j];
      poly(b, colour, 2);
      for (const vision::Box& z : jaw_zone_boxes(b, depth, zone_places_[j])) poly(z, colour, 1);
    }
    const cv::Point tl = [&] {
      const Eigen::Vector2d p = cam.table_to_pixel({0, 0});
      return cv::Point(static_cast<int>(std::lround(p.x())), static_cast<int>(std::lround(p.y())));
    }();
    const cv::Point br = [&] {
      const Eigen::Vector2d p = cam.table_to_pixel({p_.tray_w_mm, p_.tray_h_mm});
      return cv::Point(static_cast<int>(std::lround(p.x())), static_cast<int>(std::lround(p.y())));
    }();
    cv::rectangle(image, tl, br, cv::Scalar(200, 120, 0), 1);
    return image;
  }

  /// Who to move: the objects the violations involve, newest first (moving
  /// the newest undoes the last action that broke the tray), leaving out
  /// those kept for good and those whose regrasp failed in this step (their
  /// neighbour in the violation may be the one to move).
  std::vector<std::size_t> suspects(const Look& lk, const std::vector<int>& failed) const {
    std::vector<std::size_t> out;
    for (const TrayIssue& i : lk.violations)
      for (const int slot : {i.slot, i.other}) {
        if (slot < 0) continue;
        const int obj = tray_object_[static_cast<std::size_t>(slot)];
        if (kept_[static_cast<std::size_t>(obj)] || std::find(failed.begin(), failed.end(), obj) != failed.end()) continue;
        out.push_back(static_cast<std::size_t>(slot));
      }
    std::sort(out.begin(), out.end(), std::greater<>());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
  }

  /// After a placement: look; under correct, move the newest suspect of
  /// what was seen and look again; after max_corrections re-placements in a
  /// step, set the suspect aside. An object no grasp is planned on is kept
  /// and planned around for good (a `keep` row); a failed regrasp passes to
  /// the next suspect, and the step ends when none is left.
  void close_loop(Step& st, int step) {
    Look lk = look(st, step);
    res_.steps.push_back(st);
    if (p_.loop != TrayLoop::correct) return;
    std::vector<int> failed;
    int replaced = 0;
    for (int round = 1; !lk.violations.empty(); ++round) {
      const std::vector<std::size_t> who = suspects(lk, failed);
      if (who.empty()) return;
      const std::size_t slot = who.front();
      Step row;
      row.step = step;
      row.round = round;
      row.object = tray_object_[slot];
      row.name = table_.objects[static_cast<std::size_t>(row.object)].spec.name;
      if (!correct(row, lk, slot, replaced >= p_.max_corrections)) {
        row.action = "keep";
        row.issues = static_cast<int>(lk.violations.size());
        row.seen = "planned around: no regrasp planned";
        kept_[static_cast<std::size_t>(row.object)] = true;
        record_unmoved(row);
        continue;
      }
      if (row.outcome == StepOutcome{grasp::Outcome::success}) {
        ++replaced;
      } else {
        failed.push_back(row.object);
      }
      lk = look(row, step);
      res_.steps.push_back(row);
    }
  }

  /// Regrasp the object in `slot` from the tray and re-place it where the
  /// planner finds room around the others as seen, or (`set_aside`, or no
  /// room) take it out of the tray. False when nothing was done (no grasp
  /// planned on it: it is kept and planned around).
  bool correct(Step& row, const Look& lk, std::size_t slot, bool set_aside) {
    const auto t0 = Clock::now();
    const int m = lk.seen.model_of[slot];
    if (m < 0 || lk.regrasps[slot].empty()) {
      row.outcome = lk.plan_status[slot];
      return false;
    }
    const vision::ObjectModel& model = lk.models[static_cast<std::size_t>(m)];
    // A grasp that failed on this object will fail the same way on the next
    // image: take the next one the planner ranked.
    // Picking it up errs as a pick from the table does: the wider jaws
    // where they find a grasp.
    std::vector<grasp::Grasp> wide;
    // (Not from zones at one place: the tray keeps room there for the gripper's own clearance only.)
    if (picks_open_wider() && zone_places_[slot].length_mm <= 0) {
      const auto rp = planner_->plan(model, grasp::obstacles_for(lk.models, static_cast<std::size_t>(m), true),
                                     vision::camera_for(model, res_.tray_scene.camera), pick_gripper_);
      if (rp.status == grasp::PlanStatus::ok) wide = rp.grasps;
    }
    const std::vector<grasp::Grasp>& ranked = wide.empty() ? lk.regrasps[slot] : wide;
    const grasp::Grasp& regrasp =
        ranked[std::min(ranked.size() - 1, static_cast<std::size_t>(regrasp_failures_[static_cast<std::size_t>(row.object)]))];
    std::vector<packing::TrayItem> others = lk.seen.tray_items;
    others.erase(others.begin() + static_cast<std::ptrdiff_t>(slot));
    packing::OnlinePacker around(packing::from_mm(p_.tray_w_mm), packing::from_mm(p_.tray_h_mm), p_.packing);
    around.observe(others);
    const auto place = set_aside ? std::nullopt : around.place(packing::from_mm(model.box_mm.w), packing::from_mm(model.box_mm.h));
    row.plan_ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    const std::vector<vision::TruthObject> tray_truth = vision::ground_truth(res_.tray_scene);
    const vision::SceneObject src = res_.tray_scene.objects[slot];
    if (!place) {  // pick it up and put it beside the tray
      row.action = "set_aside";
      row.outcome = grip(regrasp, tray_truth, static_cast<int>(slot)).second.outcome;
      if (row.outcome == StepOutcome{grasp::Outcome::success}) {
        given_up_[static_cast<std::size_t>(row.object)] = true;
        unstore(slot);
        ++res_.summary.set_aside;
      } else {
        ++regrasp_failures_[static_cast<std::size_t>(row.object)];
      }
      return true;
    }
    row.action = "replace";
    const std::optional<Landing> l = carry(row, src, tray_truth, static_cast<int>(slot), model, regrasp, *place);
    if (!l) {  // the grasp failed: the object stays where it is, is seen again, and gets the next grasp
      ++regrasp_failures_[static_cast<std::size_t>(row.object)];
      return true;
    }
    unstore(slot);
    store(*l, row.object);
    landed(row);
    ++res_.summary.corrections;
    return true;
  }

  void summarise() {
    TidySummary& s = res_.summary;
    s.objects = static_cast<int>(n_);
    s.moved = static_cast<int>(res_.tray_scene.objects.size());
    s.left_behind = s.objects - s.moved;
    s.steps = static_cast<int>(res_.steps.size());
    for (const Step& st : res_.steps) s.collisions += st.collision;
    s.regraspable = res_.steps.empty() ? 0 : res_.steps.back().regraspable;
    for (auto it = res_.steps.rbegin(); it != res_.steps.rend(); ++it)
      if (it->placed || it->action != "place") {  // the last action that looked at the tray
        s.issues_left = it->issues;
        break;
      }
    const validation::Report final_rep = check_tray(vision::ground_truth(res_.tray_scene), stored_boxes_, zone_places_, p_);
    s.density = final_rep.density;
    s.tray_valid = final_rep.valid();
    if (!final_rep.valid()) s.first_violation = final_rep.violations.front().message;
    s.invalid_unreported = !s.tray_valid && (!looking() || s.issues_left == 0);
  }

  const vision::Scene& table_;
  const TidyParams& p_;
  std::uint64_t seed_;
  bool keep_images_;
  SplitMix64 rng_, faults_;
  std::size_t n_;
  std::vector<bool> on_table_, given_up_;
  std::vector<bool> kept_;  // correct: left where it is and planned around for good (no regrasp planned)
  std::vector<int> regrasp_failures_;  // correct: regrasps from the tray that failed, per object
  std::vector<int> attempts_;
  packing::OnlinePacker packer_;
  // Per tray slot, in the order the objects went in (the top one last):
  std::vector<vision::Box> stored_boxes_;  // the boxes it would be regrasped by (check_tray)
  std::vector<ZonePlace> zone_places_;     // where its jaw zones lie on them
  std::vector<vision::Box> expected_;      // where the executor expects them: planned, then last seen
  std::vector<int> tray_object_;           // the table object
  std::unique_ptr<grasp::GraspPlanner> planner_;
  packing::Gripper pick_gripper_ = p_.gripper;  // picks from the table: the clearance may be wider
  ObserveParams observe_;
  double planned_cx_ = 0, planned_cy_ = 0;  // the planned box centre of the current step
  TidyResult res_;
};

}  // namespace


TidyResult tidy(const vision::Scene& table, const TidyParams& p, std::uint64_t seed, bool keep_images) {
  return TidyRun(table, p, seed, keep_images).run();
}

}  // namespace graspack::executor
