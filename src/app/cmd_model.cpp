// graspack model: the object modeller's accuracy against exact ground truth.
#include <fmt/format.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <chrono>
#include <cmath>
#include <iostream>
#include <map>
#include <memory>

#include "commands.hpp"
#include "graspack/experiment/options.hpp"
#include "graspack/experiment/metadata.hpp"
#include "graspack/experiment/definition.hpp"
#include "graspack/experiment/grasp_sweep.hpp"
#include "graspack/core/prng.hpp"
#include "graspack/io/atomic_file.hpp"
#include "graspack/io/csv.hpp"
#include "graspack/vision/modeller.hpp"
#include "graspack/vision/scene.hpp"

namespace graspack::app {
namespace {

struct ModelOptions {
  int trials = 1200;
  std::string noise = "1,2,4";
  std::string objects = "all";
  double illumination = 0.25;
  bool shadow = true;
  std::uint64_t seed = 1;
  int jobs = 0;
  std::string out = "results/modeller.csv";
};

struct Trial {
  int trial = 0;
  std::uint64_t seed = 0;
  std::string object;
  double noise = 0;
  bool detected = false;
  vision::BoxError err;
  double model_ms = 0;
};

Trial run_trial(const ModelOptions& o, const std::vector<std::string>& names, const std::vector<double>& noises, int t) {
  Trial r;
  r.trial = t;
  r.seed = core::mix_seed(o.seed, static_cast<std::uint64_t>(t));
  r.object = names[static_cast<std::size_t>(t) % names.size()];
  r.noise = noises[static_cast<std::size_t>(t / static_cast<int>(names.size())) % noises.size()];
  core::SplitMix64 rng(r.seed);
  vision::Scene scene;
  scene.seed = r.seed;
  scene.render.noise = r.noise;
  scene.render.illumination = o.illumination;
  scene.render.shadow = o.shadow;
  vision::SceneObject obj;
  obj.spec.name = r.object;
  obj.spec.seed = r.seed;
  obj.theta = 2 * CV_PI * rng.uniform();
  // Anywhere the whole object stays in view.
  for (int attempt = 0; attempt < 50; ++attempt) {
    obj.x_mm = -150 + 300 * rng.uniform();
    obj.y_mm = -100 + 200 * rng.uniform();
    scene.objects = {obj};
    try {
      vision::check_scene_in_view(scene, "");
      break;
    } catch (const std::exception&) {
      obj.x_mm = obj.y_mm = 0;
      scene.objects = {obj};
    }
  }
  const cv::Mat img = vision::render(scene);
  const auto t0 = std::chrono::steady_clock::now();
  const auto models = vision::model_objects(img, scene.camera);
  r.model_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  const auto truth = vision::ground_truth(scene);
  if (!models.empty()) {
    r.detected = true;
    r.err = vision::compare_box(models.front().box_mm, truth.front());
  }
  return r;
}

int run_model(const ModelOptions& o, io::Overwrite overwrite) {
  const auto t0 = std::chrono::steady_clock::now();
  io::check_outputs({{"--out", o.out}, {"--out's sidecar", sidecar_for(o.out)}}, overwrite);
  const std::vector<std::string> names = o.objects == "all" ? vision::shape_names()
                                         : o.objects == "paper" ? vision::paper_objects()
                                                                : std::vector<std::string>{o.objects};
  for (const auto& n : names) vision::make_shape(vision::ShapeSpec{n});
  const std::vector<double> noises = parse_number_list(o.noise, 0, 50, "--noise");
  std::vector<Trial> trials(static_cast<std::size_t>(o.trials));
  tbb::task_arena arena(o.jobs > 0 ? o.jobs : tbb::this_task_arena::max_concurrency());
  arena.execute([&] {
    tbb::parallel_for(0, o.trials, [&](int t) { trials[static_cast<std::size_t>(t)] = run_trial(o, names, noises, t); });
  });
  io::AtomicFile out(o.out, overwrite);
  io::CsvWriter w(out.stream(), {"trial", "seed", "object", "noise", "illumination", "shadow", "detected", "centre_err_mm",
                                 "angle_err_deg", "w_err_mm", "h_err_mm", "model_ms"});
  for (const Trial& t : trials)
    w.row(t.trial, t.seed, t.object, t.noise, o.illumination, o.shadow, t.detected,
          t.detected ? fmt::format("{:.4f}", t.err.centre_mm) : "",
          t.detected && !std::isnan(t.err.angle_deg) ? fmt::format("{:.4f}", t.err.angle_deg) : "",
          t.detected ? fmt::format("{:.4f}", t.err.width_mm) : "", t.detected ? fmt::format("{:.4f}", t.err.height_mm) : "",
          fmt::format("{:.4f}", t.model_ms));
  out.commit();
  write_sidecar(o.out, "model", std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), overwrite);
  // Summary: per object and noise, mean and worst errors.
  std::map<std::pair<std::string, double>, std::vector<const Trial*>> groups;
  for (const Trial& t : trials) groups[{t.object, t.noise}].push_back(&t);
  fmt::print("{:<18}{:>6}{:>7}{:>10}{:>10}{:>10}{:>10}{:>10}{:>10}\n", "object", "noise", "found", "ctr_mean", "ctr_max",
             "ang_mean", "ang_max", "|w|_mean", "|h|_mean");
  for (const auto& name : names)
    for (double nz : noises) {
      const auto& g = groups[{name, nz}];
      if (g.empty()) continue;
      double cm = 0, cx = 0, am = 0, ax = 0, wm = 0, hm = 0;
      int found = 0, angles = 0;
      for (const Trial* t : g) {
        if (!t->detected) continue;
        ++found;
        cm += t->err.centre_mm;
        cx = std::max(cx, t->err.centre_mm);
        wm += std::fabs(t->err.width_mm);
        hm += std::fabs(t->err.height_mm);
        if (!std::isnan(t->err.angle_deg)) {
          ++angles;
          am += t->err.angle_deg;
          ax = std::max(ax, t->err.angle_deg);
        }
      }
      const double n = std::max(found, 1);
      fmt::print("{:<18}{:>6}{:>4}/{:<2}{:>10.3f}{:>10.3f}{:>10}{:>10}{:>10.3f}{:>10.3f}\n", name, nz, found, g.size(),
                 cm / n, cx, angles ? fmt::format("{:.3f}", am / angles) : "-", angles ? fmt::format("{:.3f}", ax) : "-",
                 wm / n, hm / n);
    }
  fmt::print("{} trials -> {}\n", trials.size(), o.out);
  return 0;
}

}  // namespace

Runner add_model(CLI::App& app) {
  auto o = std::make_shared<ModelOptions>();
  app.description(
      "Measure the object modeller against exact ground truth: each trial renders one object of the library\n"
      "at a random pose (seeded), models it from the image alone and compares the minimum box (mm, degrees).\n"
      "Example:\n"
      "  graspack model --trials 1200 --noise 1,2,4 --out results/modeller.csv --force");
  app.add_option("--trials", o->trials, "Number of scenes (objects and noise levels cycle)")
      ->check(CLI::Range(1, 1000000))
      ->capture_default_str();
  app.add_option("--noise", o->noise, "Comma list of sensor noise levels (grey levels, standard deviation)")->capture_default_str();
  app.add_option("--objects", o->objects, "all, paper, or one shape name")->capture_default_str();
  app.add_option("--illumination", o->illumination, "Uneven lighting strength (0..0.6)")
      ->check(CLI::Range(0.0, 0.6))
      ->capture_default_str();
  app.add_option("--shadow", o->shadow, "Soft shadows on (1) or off (0)")->capture_default_str();
  app.add_option("--seed", o->seed, "Base seed; trial t uses a seed mixed from it and t")->capture_default_str();
  app.add_option("--jobs", o->jobs, "Threads (0: all cores); results do not depend on it")->check(CLI::Range(0, 1024));
  app.add_option("--out", o->out, "CSV output")->capture_default_str();
  return [o](const Context& ctx) { return run_model(*o, ctx.overwrite); };
}

}  // namespace graspack::app
