// The grasp experiment: plan grasps on rendered scenes and check them against
// the exact footprints (the paper's Figure 4 success experiment, and timing).
#include <fmt/format.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <filesystem>
#include <optional>
#include <cmath>
#include <iostream>
#include <map>
#include <tuple>
#include <memory>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "graspack/runner/options.hpp"
#include "graspack/instances/br_generator.hpp"
#include "sweep_reader.hpp"
#include "graspack/runner/cells.hpp"
#include "graspack/runner/options.hpp"
#include "graspack/runner/metadata.hpp"
#include "graspack/io/error.hpp"
#include "graspack/vision/image_io.hpp"
#include "graspack/runner/schema.hpp"
#include "graspack/experiment/grasp_sweep.hpp"
#include "graspack/experiment/grasp_photo.hpp"
#include "graspack/grasp/evaluate.hpp"
#include "graspack/grasp/draw.hpp"
#include "graspack/grasp/grasp_planner.hpp"
#include "graspack/grasp/oracle.hpp"
#include "graspack/grasp/target.hpp"
#include "graspack/core/prng.hpp"
#include "graspack/instances/stream.hpp"
#include "graspack/io/atomic_file.hpp"
#include "graspack/io/csv.hpp"
#include "graspack/io/text.hpp"
#include "graspack/vision/modeller.hpp"
#include "graspack/vision/outline_io.hpp"
#include "graspack/vision/scene.hpp"
#include "graspack/vision/model_accuracy.hpp"
#include "graspack/photoreal/photoreal.hpp"

namespace graspack::experiment {
using namespace graspack::runner;  // the kinds run on the runner
namespace {


/// The objects of a trial: one library shape, or "overlapping": a box lying
/// across a remote control (the paper's Figure 5c). Returns the target index.
int make_scene(const std::string& object, const vision::ShapeSpec* custom, std::uint64_t seed, vision::Scene& scene) {
  core::SplitMix64 rng(seed);
  scene.objects.clear();
  const double x = -120 + 240 * rng.uniform(), y = -80 + 160 * rng.uniform(), th = 2 * CV_PI * rng.uniform();
  if (object == "overlapping") {
    vision::SceneObject below, above;
    below.spec.name = "remote_control";
    below.x_mm = x * 0.5;
    below.y_mm = y * 0.5;
    below.theta = th;
    above.spec.name = "box";
    above.x_mm = below.x_mm + 30 * std::cos(th) + 10 * rng.uniform();
    above.y_mm = below.y_mm + 30 * std::sin(th) + 10 * rng.uniform();
    above.theta = th + 0.3 + 0.9 * rng.uniform();
    scene.objects = {below, above};
    return 1;
  }
  vision::SceneObject o;
  if (custom) o.spec = *custom;
  else o.spec.name = object;
  o.spec.seed = seed;
  o.x_mm = x;
  o.y_mm = y;
  o.theta = th;
  scene.objects = {o};
  try {
    vision::check_scene_in_view(scene, "");
  } catch (const std::exception&) {
    scene.objects[0].x_mm = scene.objects[0].y_mm = 0;
  }
  return 0;
}

// A trial turns the object any way under the camera: refuse, when read, an
// object that does not fit the view centred and turned (instead of a run of
// no_contour rows).
void check_fits_view(const vision::ShapeSpec& spec, const std::string& file) {
  vision::Scene scene;
  vision::SceneObject o;
  o.spec = spec;
  scene.objects = {o};
  for (int k = 0; k < 24; ++k) {
    scene.objects[0].theta = k * CV_PI / 12;
    try {
      vision::check_scene_in_view(scene, file);
    } catch (const io::InputError&) {
      throw io::InputError(file, 0, fmt::format("object '{}' does not fit the camera's view when turned ({} x {} px at {:.2f} "
                                                "mm/px); scale it down", spec.label, scene.camera.intrinsics().width,
                                                scene.camera.intrinsics().height, scene.camera.mm_per_pixel()));
    }
  }
}

struct Row {
  std::string planner;
  std::string object;
  double noise = 0;
  int trial = 0;
  std::uint64_t seed = 0;
  grasp::PlanStatus status = grasp::PlanStatus::no_contour;
  bool planned = false;
  grasp::Outcome outcome = grasp::Outcome::no_contact;
  grasp::Grasp g;
  double yaw_err = NAN, width_err = NAN, centre_err = NAN, yaw_err_raw = NAN, width_err_raw = NAN;
  bool cornell = false;
  int graspable = -1;  // the exhaustive search on the exact footprints: 1 found, 0 none, -1 not run
  double plan_ms = 0, model_ms = 0;
  grasp::PlanTimings timings;
  // Under the povray engine: the look of the scene, and the modeller on the
  // target (outline IoU, box centre and angle errors, the height its top
  // was seen at; NaN when it was missed).
  std::string material, table;
  double tilt_deg = 0;
  double iou = NAN, model_centre_err = NAN, model_angle_err = NAN, model_height = NAN;
  cv::Mat image;
  std::vector<vision::ObjectModel> models;  // kept for drawing only
};

grasp::PlanStatus parse_status(std::string_view v) {
  for (int i = 0; i <= static_cast<int>(grasp::PlanStatus::collision); ++i)
    if (grasp::name(static_cast<grasp::PlanStatus>(i)) == v) return static_cast<grasp::PlanStatus>(i);
  throw std::logic_error("schema: unknown plan status " + std::string(v));
}
grasp::Outcome parse_outcome(std::string_view v) {
  for (grasp::Outcome x : grasp::all_outcomes())
    if (grasp::name(x) == v) return x;
  throw std::logic_error("schema: unknown outcome " + std::string(v));
}

/// Every trial's scene seed: from the base seed, the object and the trial.
std::uint64_t trial_seed(std::uint64_t seed, const std::string& object, std::uint64_t trial) {
  return core::mix_seed(core::mix_seed(seed, core::fnv1a64(object)), trial);
}

/// The planner under test and, for the Hough planner, the same without its
/// refinement step (the *_raw columns).
struct Planners {
  std::unique_ptr<grasp::GraspPlanner> main, unrefined;
  explicit Planners(const std::string& name)
      : main(grasp::make_grasp_planner(name)),
        unrefined(name == "hough" ? grasp::make_grasp_planner("hough_unrefined") : nullptr) {}
};

/// How a povray trial looks: the objects' material, the table and the
/// camera's tilt. The synthetic engine has one look, empty.
struct Look {
  std::string material, table;
  double tilt_deg = 0;
};

std::vector<Look> looks_of(const GraspOptions& o) {
  if (o.engine != "povray") return {Look{}};
  std::vector<Look> looks;
  for (const std::string& m : o.materials)
    for (const std::string& t : o.tables)
      for (double tilt : o.tilts_deg) looks.push_back({m, t, tilt});
  return looks;
}

/// Dresses a trial's scene in its look: the camera tipped to look at the
/// table's centre from the same height, then the table and the target's
/// material (the objects under it stay matte in their own colours: two
/// objects of one wood or one paper would be one blob to any modeller).
void set_camera(const Look& look, vision::Scene& scene) {
  if (look.tilt_deg == 0) return;
  const double t = look.tilt_deg * CV_PI / 180, h = scene.camera.centre().z();
  scene.camera = vision::Camera::looking_down(h, 0, h * std::tan(t), 0, scene.camera.intrinsics(), t);
}
void dress(const GraspOptions& o, const Look& look, vision::Scene& scene) {
  if (look.material.empty()) return;
  scene.render.engine = o.engine;
  scene.render.table = look.table;
  for (vision::SceneObject& so : scene.objects) so.thickness_mm = o.thickness_mm;
  scene.objects.back().material = look.material;
}

/// The modeller against the truth on the trial's target (povray trials).
void judge_model(const vision::ObjectModel& model, const std::vector<vision::TruthObject>& truth, int target,
                 const vision::Camera& camera, Row& r) {
  if (vision::shown_truth(model, truth, camera) != target) return;
  const vision::TruthObject& t = truth[static_cast<std::size_t>(target)];
  r.iou = vision::outline_iou(model, t, camera);
  const vision::BoxError e = vision::compare_box(model.box_mm, t);
  r.model_centre_err = e.centre_mm;
  r.model_angle_err = e.angle_deg;
  r.model_height = model.height_mm;
}

/// A trial's scene, dressed in its look; returns the target's index.
int trial_scene(const GraspOptions& o, const vision::Scene* given, const std::map<std::string, vision::ShapeSpec>& own,
                const std::string& object, double noise, std::uint64_t seed, const Look& look, vision::Scene& scene) {
  int target = 0;
  if (given) {  // the user's scene as it is; only the seed (texture, sensor noise) and the noise level vary
    scene = *given;
    set_camera(look, scene);
    scene.seed = seed;
    scene.render.noise = noise;
    target = static_cast<int>(scene.objects.size()) - 1;
  } else {
    scene.seed = seed;
    scene.render.noise = noise;
    scene.render.illumination = o.illumination;
    scene.render.shadow = o.shadow;
    set_camera(look, scene);
    const auto it = own.find(object);
    target = make_scene(object, it == own.end() ? nullptr : &it->second, seed, scene);
  }
  dress(o, look, scene);
  return target;
}

Row run_trial(const GraspOptions& o, const std::string& planner, const Planners& planners, const vision::Scene* given,
              const std::map<std::string, vision::ShapeSpec>& own, const std::string& object, double noise, int trial,
              const Look& look, bool keep_image) {
  Row r;
  r.material = look.material;
  r.table = look.table;
  r.tilt_deg = look.tilt_deg;
  r.planner = planner;
  r.object = object;
  r.trial = trial;
  r.noise = noise;
  r.seed = trial_seed(o.seed, object, static_cast<std::uint64_t>(trial));
  vision::Scene scene;
  const int target = trial_scene(o, given, own, object, noise, r.seed, look, scene);
  const cv::Mat img = photoreal::render(scene, {o.render_cache, true});
  const auto truth = vision::ground_truth(scene);
  if (o.bound) r.graspable = grasp::exhaustive_grasp(truth, target, o.gripper).grasp.has_value() ? 1 : 0;
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  const auto models = vision::model_objects(img, scene.camera, vision::modeller_params_for(scene));
  const auto t1 = Clock::now();
  r.model_ms = std::chrono::duration<double, std::milli>(t1 - t0).count();
  if (keep_image) {
    r.image = img.clone();
    r.models = models;
  }
  const std::optional<grasp::Target> t = grasp::choose_target(models);
  if (!t) return r;
  const vision::ObjectModel& model = models[t->model];
  if (!look.material.empty()) judge_model(model, truth, target, scene.camera, r);
  const auto t2 = Clock::now();
  const grasp::PlanResult plan = planners.main->plan(model, t->obstacles, vision::camera_for(model, scene.camera), o.gripper);
  r.plan_ms = std::chrono::duration<double, std::milli>(Clock::now() - t2).count() + r.model_ms;
  r.timings = plan.timings;
  r.status = plan.status;
  if (plan.status != grasp::PlanStatus::ok) return r;
  r.planned = true;
  r.g = plan.grasps.front();
  const grasp::Evaluation ev = grasp::evaluate_grasp(r.g, truth, target, o.gripper);
  r.outcome = ev.outcome;
  r.centre_err = ev.centre_offset_mm;
  if (ev.final_width_mm > 0) r.width_err = r.g.width_mm - ev.final_width_mm;
  const grasp::CornellResult cr = grasp::cornell(r.g, truth[static_cast<std::size_t>(target)]);
  r.cornell = cr.match;
  if (truth[static_cast<std::size_t>(target)].straight_sides) r.yaw_err = cr.yaw_err_deg;
  // The same pair without the Ceres refinement, for its effect (Hough planner only).
  if (!planners.unrefined) return r;
  const grasp::PlanResult plan_raw = planners.unrefined->plan(model, t->obstacles, vision::camera_for(model, scene.camera), o.gripper);
  if (plan_raw.status == grasp::PlanStatus::ok) {
    const grasp::Grasp& g0 = plan_raw.grasps.front();
    const grasp::Evaluation ev0 = grasp::evaluate_grasp(g0, truth, target, o.gripper);
    if (ev0.final_width_mm > 0) r.width_err_raw = g0.width_mm - ev0.final_width_mm;
    if (truth[static_cast<std::size_t>(target)].straight_sides)
      r.yaw_err_raw = grasp::cornell(g0, truth[static_cast<std::size_t>(target)]).yaw_err_deg;
  }
  return r;
}

void draw(const Row& r, const std::string& path, io::OutputSet& files) {
  cv::Mat img = r.image.clone();
  for (const auto& m : r.models) grasp::draw_box(img, m.box_px);
  if (r.planned) grasp::draw_grasp(img, r.g);
  files.add(path, vision::encode_png(img));
}

std::string num(double v, int digits = 4) { return std::isnan(v) ? std::string() : fmt::format("{:.{}f}", v, digits); }

}  // namespace

namespace {
// A real photo instead of rendered trials: one image, no ground truth.
ExperimentRun run_photo(const GraspOptions& o, const RunTarget& target) {
  PhotoOptions p;
  p.image = o.image;
  p.camera = o.camera;
  p.table_roi = o.table_roi;
  p.planner = o.planner;
  p.gripper = o.gripper;
  p.out = target.out;
  p.draw = o.draw;
  ExperimentRun run;
  run.summary = plan_photo(p, target.control.overwrite).summary;
  return run;
}
}  // namespace

namespace {

// The objects a sweep grasps: a scene of one's own, a folder of one's own
// objects (`own`, by name), or shape names.
std::vector<std::string> grasp_objects(const GraspOptions& o, std::optional<vision::Scene>& given,
                                       std::map<std::string, vision::ShapeSpec>& own) {
  std::vector<std::string> objects;
  if (!o.scene.empty()) {
    given = vision::parse_scene(o.scene, o.seed);
    const std::string stem = o.scene.front() == '{' ? "scene" : std::filesystem::path(o.scene).stem().string();
    return {instances::is_valid_label(stem) ? stem : "scene"};
  }
  if (!o.objects_dir.empty()) {
    for (const std::string& f : vision::object_files(o.objects_dir)) {
      vision::ShapeSpec spec = vision::shape_from_file(f, o.mask_length_mm);
      if (!instances::is_valid_label(spec.label))
        throw io::InputError(f, 0, "the file's name must be a label (letters, digits, '_', '-', '.') to name its rows");
      if (own.count(spec.label)) throw io::InputError(f, 0, fmt::format("a second object named '{}' in the folder", spec.label));
      check_fits_view(spec, f);
      objects.push_back(spec.label);
      own.emplace(spec.label, std::move(spec));
    }
    return objects;
  }
  if (o.objects == "paper") return {"rattle", "salt_shaker", "pepper_shaker", "remote_control", "music_player", "overlapping"};
  if (o.objects == "families") return vision::shape_families();
  if (o.objects == "all") {
    objects = vision::shape_names();
    objects.push_back("overlapping");
    return objects;
  }
  objects = parse_name_list(o.objects);
  if (objects.empty()) throw std::invalid_argument("--object: no object named");
  for (const auto& n : objects)
    if (n != "overlapping") {
      try {
        vision::make_shape(n);
      } catch (const std::invalid_argument& e) {
        throw std::invalid_argument(fmt::format("--object '{}': {}", n, e.what()));
      }
    }
  return objects;
}

// One row per trial; the summary reads the columns it needs back through the same schema.
// The povray engine's columns, after noise: the look and the modeller on the target.
std::vector<Column<Row>> look_columns() {
  using C = io::CsvWriter;
  return {
      {"material", [](const Row& r) { return r.material; }, [](Row& r, std::string_view v) { r.material = v; }},
      {"table", [](const Row& r) { return r.table; }, [](Row& r, std::string_view v) { r.table = v; }},
      {"tilt_deg", [](const Row& r) { return C::cell(r.tilt_deg); }, [](Row& r, std::string_view v) { r.tilt_deg = read_number(v); }},
      {"outline_iou", [](const Row& r) { return num(r.iou); }, [](Row& r, std::string_view v) { r.iou = read_number(v); }},
      {"model_center_err_mm", [](const Row& r) { return num(r.model_centre_err); },
       [](Row& r, std::string_view v) { r.model_centre_err = read_number(v); }},
      {"model_angle_err_deg", [](const Row& r) { return num(r.model_angle_err); },
       [](Row& r, std::string_view v) { r.model_angle_err = read_number(v); }},
      {"model_height_mm", [](const Row& r) { return num(r.model_height); },
       [](Row& r, std::string_view v) { r.model_height = read_number(v); }},
  };
}

Schema<Row> grasp_schema(bool timing, bool photoreal) {
  using C = io::CsvWriter;
  const auto if_planned = [](const Row& r, std::string v) { return r.planned ? v : std::string(); };
  const auto timed = [timing](double v, int digits) { return timing ? num(v, digits) : std::string(); };
  std::vector<Column<Row>> columns = {
      {"planner", [](const Row& r) { return r.planner; }, [](Row& r, std::string_view v) { r.planner = v; }},
      {"object", [](const Row& r) { return r.object; }, [](Row& r, std::string_view v) { r.object = v; }},
      {"trial", [](const Row& r) { return C::cell(r.trial); }},
      {"seed", [](const Row& r) { return C::cell(r.seed); }},
      {"noise", [](const Row& r) { return C::cell(r.noise); }, [](Row& r, std::string_view v) { r.noise = read_number(v); }},
  };
  if (photoreal) {
    const auto look = look_columns();
    columns.insert(columns.end(), look.begin(), look.end());
  }
  const std::vector<Column<Row>> rest = {
      {"status", [](const Row& r) { return std::string(grasp::name(r.status)); },
       [](Row& r, std::string_view v) { r.status = parse_status(v); }},
      {"outcome", [if_planned](const Row& r) { return if_planned(r, std::string(grasp::name(r.outcome))); },
       [](Row& r, std::string_view v) {
         r.planned = !v.empty();
         if (r.planned) r.outcome = parse_outcome(v);
       }},
      {"yaw_err_deg", [](const Row& r) { return num(r.yaw_err); }, [](Row& r, std::string_view v) { r.yaw_err = read_number(v); }},
      {"width_err_mm", [](const Row& r) { return num(r.width_err); },
       [](Row& r, std::string_view v) { r.width_err = read_number(v); }},
      {"center_err_mm", [](const Row& r) { return num(r.centre_err); }},
      {"yaw_err_raw_deg", [](const Row& r) { return num(r.yaw_err_raw); },
       [](Row& r, std::string_view v) { r.yaw_err_raw = read_number(v); }},
      {"width_err_raw_mm", [](const Row& r) { return num(r.width_err_raw); },
       [](Row& r, std::string_view v) { r.width_err_raw = read_number(v); }},
      {"cornell", [if_planned](const Row& r) { return if_planned(r, r.cornell ? "1" : "0"); }},
      {"graspable", [](const Row& r) { return r.graspable < 0 ? std::string() : std::to_string(r.graspable); },
       [](Row& r, std::string_view v) { r.graspable = v.empty() ? -1 : v == "1" ? 1 : 0; }},
      {"score", [if_planned](const Row& r) { return if_planned(r, num(r.g.score)); }},
      {"opening_mm", [if_planned](const Row& r) { return if_planned(r, num(r.g.opening_mm)); }},
      {"plan_ms", [timed](const Row& r) { return timed(r.plan_ms, 4); }, [](Row& r, std::string_view v) { r.plan_ms = read_number(v); }},
      {"model_ms", [timed](const Row& r) { return timed(r.model_ms, 4); }},
      {"hough_us", [timed](const Row& r) { return timed(r.timings.hough_us, 1); }},
      {"pairing_us", [timed](const Row& r) { return timed(r.timings.pairing_us, 1); }},
      {"refine_us", [timed](const Row& r) { return timed(r.timings.refine_us, 1); }},
  };
  columns.insert(columns.end(), rest.begin(), rest.end());
  return Schema<Row>(std::move(columns));
}

std::string grasp_identity(const GraspOptions& o) {
  return fmt::format("grasp:{}:{}:{}:{}:{}:{}:{}:{}:{}",
                     o.objects_dir.empty() ? o.objects : "dir=" + o.objects_dir + ":" + io::CsvWriter::cell(o.mask_length_mm),
                     o.scene, o.trials, o.noise_list, o.illumination, o.shadow, o.seed, o.timing, gripper_key(o.gripper)) +
         ":" + o.planner + (o.bound ? ":bound" : "") +
         (o.engine == "povray" ? fmt::format(":povray:{}:{}:{}:{}", fmt::join(o.materials, ","), fmt::join(o.tables, ","),
                                             fmt::join(o.tilts_deg, ","), o.thickness_mm)
                               : std::string());
}

// Under the povray engine: per look (material, table, tilt), and per
// material and per table over the rest, the planners' success side by side,
// the bound, and the modeller on the target (mean outline IoU, median box
// centre and angle errors over the trials that found it; found: the share).
std::string look_table(const std::vector<Row>& rows, const std::vector<std::string>& planners) {
  const auto median = [](std::vector<double> v) {
    if (v.empty()) return std::nan("");
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
  };
  std::string out = fmt::format("{:<12}{:<14}{:>5}{:>7}", "material", "table", "tilt", "trials");
  for (const std::string& p : planners) out += fmt::format("{:>{}}", p, std::max<std::size_t>(10, p.size() + 2));
  out += fmt::format("{:>8}{:>7}{:>7}{:>11}{:>10}{:>11}\n", "bound", "found", "IoU", "centre mm", "angle deg", "height mm");
  const auto line = [&](const std::string& m, const std::string& t, const std::string& tilt, const auto& keep) {
    std::vector<int> ok(planners.size(), 0);
    int n = 0, graspable = 0, found = 0;
    std::vector<double> iou, centre, angle, height;
    for (const Row& r : rows) {
      if (!keep(r)) continue;
      const std::size_t p = static_cast<std::size_t>(std::find(planners.begin(), planners.end(), r.planner) - planners.begin());
      ok[p] += r.planned && r.outcome == grasp::Outcome::success;
      if (p != 0) continue;  // the look's scenes, counted once
      ++n;
      graspable += r.graspable > 0;
      if (std::isnan(r.iou)) continue;
      ++found;
      iou.push_back(r.iou);
      centre.push_back(r.model_centre_err);
      if (!std::isnan(r.model_angle_err)) angle.push_back(r.model_angle_err);
      height.push_back(r.model_height);
    }
    if (n == 0) return std::string();
    std::string l = fmt::format("{:<12}{:<14}{:>5}{:>7}", m, t, tilt, n);
    for (std::size_t p = 0; p < planners.size(); ++p)
      l += fmt::format("{:>{}.1f}%", 100.0 * ok[p] / n, std::max<std::size_t>(10, planners[p].size() + 2) - 1);
    double mean_iou = 0;
    for (double v : iou) mean_iou += v / static_cast<double>(iou.size());
    return l + fmt::format("{:>7.1f}%{:>6.0f}%{:>7.3f}{:>11.2f}{:>10.2f}{:>11.1f}\n", 100.0 * graspable / n, 100.0 * found / n,
                           iou.empty() ? std::nan("") : mean_iou, median(centre), median(angle), median(height));
  };
  std::vector<std::tuple<std::string, std::string, double>> looks;
  for (const Row& r : rows)
    if (std::find(looks.begin(), looks.end(), std::tuple{r.material, r.table, r.tilt_deg}) == looks.end())
      looks.emplace_back(r.material, r.table, r.tilt_deg);
  for (const auto& [m, t, tilt] : looks)
    out += line(m, t, io::CsvWriter::cell(tilt), [&, m = m, t = t, tilt = tilt](const Row& r) {
      return r.material == m && r.table == t && r.tilt_deg == tilt;
    });
  std::vector<std::string> materials, tables;
  for (const auto& [m, t, tilt] : looks) {
    if (std::find(materials.begin(), materials.end(), m) == materials.end()) materials.push_back(m);
    if (std::find(tables.begin(), tables.end(), t) == tables.end()) tables.push_back(t);
  }
  if (looks.size() > 1) {
    for (const std::string& m : materials) out += line(m, "all", "all", [&](const Row& r) { return r.material == m; });
    for (const std::string& t : tables) out += line("all", t, "all", [&](const Row& r) { return r.table == t; });
    out += line("all", "all", "all", [](const Row&) { return true; });
  }
  return out + "\n";
}

// Like the paper's Figure 4: success per object with failure causes; with
// several planners one block per planner; with the bound, the share of
// trials that admit a grasp at all.
std::string success_table(const std::vector<Row>& rows, bool several) {
  const bool bounded = std::any_of(rows.begin(), rows.end(), [](const Row& r) { return r.graspable >= 0; });
  std::size_t width = 11;  // the planner column: its longest name and a space
  for (const Row& r : rows) width = std::max(width, r.planner.size());
  const auto planner_cell = [&](std::string_view p) { return several ? fmt::format("{:<{}}", p, width + 1) : std::string(); };
  std::string out = fmt::format("{}{:<18}{:>6}{:>8}{:>9}{}  {}\n", planner_cell("planner"), "object", "noise",
                                "trials", "success", bounded ? fmt::format("{:>9}", "bound") : "", "failures");
  std::vector<std::tuple<std::string, double, std::string>> groups;  // (planner, noise, object), first-seen order
  for (const Row& r : rows)
    if (std::find(groups.begin(), groups.end(), std::tuple{r.planner, r.noise, r.object}) == groups.end())
      groups.emplace_back(r.planner, r.noise, r.object);
  for (const auto& [pl, nz, name] : groups) {
    int n = 0, ok = 0, graspable = 0;
    std::map<std::string, int> why;
    for (const Row& r : rows) {
      if (r.planner != pl || r.object != name || r.noise != nz) continue;
      ++n;
      graspable += r.graspable > 0;
      const std::string cause = r.planned ? std::string(grasp::name(r.outcome)) : "plan:" + std::string(grasp::name(r.status));
      if (cause == "success") ++ok; else ++why[cause];
    }
    std::string causes;
    for (const auto& [k, v] : why) causes += fmt::format("{}{} {}", causes.empty() ? "" : ", ", k, v);
    out += fmt::format("{}{:<18}{:>6}{:>8}{:>8.1f}%{}  {}\n", planner_cell(pl), name, io::CsvWriter::cell(nz), n,
                       100.0 * ok / std::max(n, 1), bounded ? fmt::format("{:>8.1f}%", 100.0 * graspable / std::max(n, 1)) : "",
                       causes.empty() ? "-" : causes);
  }
  return out;
}

// With several planners: success per object and noise level with the
// planners side by side (the bound last), and each planner over all objects.
std::string side_by_side(const std::vector<Row>& rows, const std::vector<std::string>& planners) {
  const bool bounded = std::any_of(rows.begin(), rows.end(), [](const Row& r) { return r.graspable >= 0; });
  std::vector<std::pair<double, std::string>> groups;  // (noise, object), first-seen order
  for (const Row& r : rows)
    if (std::find(groups.begin(), groups.end(), std::pair{r.noise, r.object}) == groups.end()) groups.emplace_back(r.noise, r.object);
  std::map<std::string, std::size_t> column;
  for (std::size_t i = 0; i < planners.size(); ++i) column[planners[i]] = i;
  const auto width = [](const std::string& name) { return std::max<std::size_t>(8, name.size() + 2); };
  std::string out = fmt::format("\nsuccess, planners side by side\n{:<18}{:>6}", "object", "noise");
  for (const std::string& p : planners) out += fmt::format("{:>{}}", p, width(p));
  if (bounded) out += fmt::format("{:>8}", "bound");
  out += "\n";
  std::map<double, std::vector<std::array<int, 2>>> totals;  // per noise: (success, trials) per planner, then the bound
  const auto line = [&](const std::string& name, double noise, const std::vector<std::array<int, 2>>& c) {
    std::string l = fmt::format("{:<18}{:>6}", name, io::CsvWriter::cell(noise));
    for (std::size_t i = 0; i < planners.size(); ++i)
      l += fmt::format("{:>{}.1f}%", 100.0 * c[i][0] / std::max(c[i][1], 1), width(planners[i]) - 1);
    if (bounded) l += fmt::format("{:>7.1f}%", 100.0 * c.back()[0] / std::max(c.back()[1], 1));
    return l + "\n";
  };
  for (const auto& [noise, object] : groups) {
    std::vector<std::array<int, 2>> c(planners.size() + 1, {0, 0});
    for (const Row& r : rows) {
      if (r.noise != noise || r.object != object) continue;
      auto& cell = c[column[r.planner]];
      cell[0] += r.planned && r.outcome == grasp::Outcome::success;
      ++cell[1];
      if (r.planner == planners.front()) c.back()[0] += r.graspable > 0, ++c.back()[1];
    }
    out += line(object, noise, c);
    auto& t = totals[noise];
    if (t.empty()) t.assign(c.size(), {0, 0});
    for (std::size_t i = 0; i < c.size(); ++i) t[i][0] += c[i][0], t[i][1] += c[i][1];
  }
  for (const auto& [noise, t] : totals) out += line("all", noise, t);
  return out;
}

// Planning time per planner and the refinement's effect on the errors.
std::string timing_lines(const std::vector<Row>& rows, const std::vector<std::string>& planner_names) {
  std::string out;
  for (const std::string& pl : planner_names) {
    std::vector<double> plan_ms;
    for (const Row& r : rows)
      if (r.planner == pl && !std::isnan(r.plan_ms)) plan_ms.push_back(r.plan_ms);
    if (plan_ms.empty()) continue;
    std::sort(plan_ms.begin(), plan_ms.end());
    double mean = 0;
    for (double v : plan_ms) mean += v;
    mean /= static_cast<double>(plan_ms.size());
    out += fmt::format("{}model + plan time over {} runs: mean {:.3f} ms, median {:.3f} ms, p99 {:.3f} ms, max {:.3f} ms "
                       "(paper: 26.51 ms mean, 34.45 ms max)\n",
                       planner_names.size() > 1 ? pl + ": " : "", plan_ms.size(), mean, plan_ms[plan_ms.size() / 2],
                       plan_ms[plan_ms.size() * 99 / 100], plan_ms.back());
  }
  double we = 0, wr = 0, ye = 0, yr = 0;
  int nw = 0, ny = 0;
  for (const Row& r : rows) {
    if (!std::isnan(r.width_err) && !std::isnan(r.width_err_raw)) we += std::fabs(r.width_err), wr += std::fabs(r.width_err_raw), ++nw;
    if (!std::isnan(r.yaw_err) && !std::isnan(r.yaw_err_raw)) ye += r.yaw_err, yr += r.yaw_err_raw, ++ny;
  }
  if (nw && ny)
    out += fmt::format("Ceres refinement: mean |width error| {:.3f} -> {:.3f} mm, mean yaw error {:.3f} -> {:.3f} deg\n", wr / nw,
                       we / nw, yr / ny, ye / ny);
  return out;
}

}  // namespace

ExperimentRun run_sweep(const GraspOptions& sweep, const RunTarget& target) {
  if (!sweep.image.empty()) return run_photo(sweep, target);
  GraspOptions o = sweep;
  o.out = target.out;
  const std::string& experiment = target.experiment;
  io::check_outputs({{"--out", o.out}, {"--out's sidecar", sidecar_for(o.out)}, {"--draw", o.draw}}, target.control.overwrite);
  check_gripper(o.gripper, "--");
  std::map<std::string, vision::ShapeSpec> own;  // the user's objects (--objects DIR), by name
  std::optional<vision::Scene> given;
  const std::vector<std::string> objects = grasp_objects(o, given, own);
  const std::vector<std::string> planner_names = parse_name_list(o.planner);
  if (planner_names.empty()) throw std::invalid_argument("--planner: no planner named");
  std::vector<Planners> planners;
  for (const std::string& p : planner_names) planners.emplace_back(p);
  // One cell per trial, in a fixed order (planner, look, noise, object, trial).
  const std::vector<Look> looks = looks_of(o);
  const std::size_t per_noise = objects.size() * static_cast<std::size_t>(o.trials);
  const std::size_t per_look = o.noises.size() * per_noise;
  const std::size_t per_planner = looks.size() * per_look;
  const Schema<Row> schema = grasp_schema(o.timing, o.engine == "povray");
  const std::string header = schema.header(experiment);
  CellPlan plan;
  plan.experiment = experiment.empty() ? "grasp" : experiment;
  plan.identity = !target.identity.empty() ? target.identity : grasp_identity(o);
  plan.outputs = {{"rows", o.out, header, true}};
  plan.failed = [&, header](std::size_t i) {
    const std::size_t j = i % per_look, k = j % per_noise;
    const Look& look = looks[(i % per_planner) / per_look];
    const std::string& object = objects[k / static_cast<std::size_t>(o.trials)];
    const auto trial = static_cast<std::uint64_t>(k % static_cast<std::size_t>(o.trials));
    std::vector<std::string> keys = {planner_names[i / per_planner], object, io::CsvWriter::cell(trial),
                                     io::CsvWriter::cell(trial_seed(o.seed, object, trial)),
                                     io::CsvWriter::cell(o.noises[j / per_noise])};
    if (!look.material.empty()) keys.insert(keys.end(), {look.material, look.table, io::CsvWriter::cell(look.tilt_deg)});
    if (!experiment.empty()) keys.insert(keys.begin(), experiment);
    return io::CellLines{{failed_row(header, std::move(keys))}};
  };
  plan.cells = planners.size() * per_planner;
  plan.run = [&](std::size_t i) {
    const std::size_t p = i / per_planner, j = i % per_look, k = j % per_noise;
    // Cells run planner, look, noise, object, trial outermost first: cell
    // draw_trial is that trial of the first of each.
    const bool drawn = !o.draw.empty() && i == static_cast<std::size_t>(o.draw_trial);
    const Row r = run_trial(o, planner_names[p], planners[p], given ? &*given : nullptr, own, objects[k / static_cast<std::size_t>(o.trials)],
                            o.noises[j / per_noise], static_cast<int>(k % static_cast<std::size_t>(o.trials)),
                            looks[(i % per_planner) / per_look], drawn);
    if (drawn) draw(r, o.draw, *plan.files);
    return io::CellLines{{schema.line(r, experiment)}};
  };
  if (o.engine == "povray") {  // POV-Ray missing, or the cache unusable: one line before any work
    vision::Scene first;
    (void)trial_scene(o, given ? &*given : nullptr, own, objects.front(), o.noises.front(), trial_seed(o.seed, objects.front(), 0),
                      looks.front(), first);
    photoreal::check_render(first, {o.render_cache, true});
  }
  RunControl ctl = target.control;
  if (ctl.jobs == 0) ctl.jobs = o.jobs;
  ExperimentRun result;
  result.cells = run_cells(plan, ctl);
  const CellRun& run = result.cells;
  const std::vector<Row> rows = schema.read(run.csv.front(), o.out);
  result.summary = (o.engine == "povray" ? look_table(rows, planner_names) : std::string()) +
                   success_table(rows, planner_names.size() > 1) +
                   (planner_names.size() > 1 ? side_by_side(rows, planner_names) + "\n" : "") + timing_lines(rows, planner_names);
  result.summary += fmt::format("cells {}-{} of {} ({} resumed) in {:.1f} s -> {}\n", run.first, run.end, run.total, run.resumed,
                                run.seconds, o.out);
  result.summary += failure_note(run, o.out, result.ok);
  return result;
}


}  // namespace graspack::experiment
