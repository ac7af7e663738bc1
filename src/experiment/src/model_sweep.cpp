#include "graspack/experiment/model_sweep.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <map>

#include "graspack/core/prng.hpp"
#include "graspack/experiment/metadata.hpp"
#include "graspack/experiment/options.hpp"
#include "graspack/io/csv.hpp"
#include "graspack/io/text.hpp"
#include "graspack/vision/modeller.hpp"
#include "graspack/vision/scene.hpp"
#include "graspack/vision/shapes.hpp"
#include "sweep_reader.hpp"

namespace graspack::experiment {
namespace {

struct Trial {
  std::uint64_t seed = 0;
  std::string object;
  double noise = 0;
  bool detected = false;
  vision::BoxError err;
  double model_ms = 0;
};

Trial run_trial(const ModelSweep& o, const std::vector<std::string>& names, std::size_t t) {
  Trial r;
  r.seed = core::mix_seed(o.seed, static_cast<std::uint64_t>(t));
  r.object = names[t % names.size()];
  r.noise = o.noises[(t / names.size()) % o.noises.size()];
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

std::vector<std::string> object_names(const std::string& objects) {
  const std::vector<std::string> names = objects == "all"     ? vision::shape_names()
                                         : objects == "paper" ? vision::paper_objects()
                                                              : std::vector<std::string>{objects};
  for (const auto& n : names) vision::make_shape(vision::ShapeSpec{n});  // throws on unknown names
  return names;
}

std::string mm4(double v) { return std::isnan(v) ? std::string() : fmt::format("{:.4f}", v); }

/// Mean and worst box errors per object and noise level.
std::string summary_table(const io::CsvTable& csv, const std::vector<std::string>& names, const std::vector<double>& noises) {
  std::string out = fmt::format("{:<18}{:>6}{:>7}{:>10}{:>10}{:>10}{:>10}{:>10}{:>10}\n", "object", "noise", "found",
                                "ctr_mean", "ctr_max", "ang_mean", "ang_max", "|w|_mean", "|h|_mean");
  for (const auto& name : names)
    for (double nz : noises) {
      int n = 0, found = 0, angles = 0;
      double cm = 0, cx = 0, am = 0, ax = 0, wm = 0, hm = 0;
      for (std::size_t r = 0; r < csv.size(); ++r) {
        if (cell_failed(csv, r) || csv.text(r, "object") != name || csv.number(r, "noise", 0, 50) != nz) continue;
        ++n;
        if (csv.text(r, "detected") != "1") continue;
        ++found;
        const double c = csv.number(r, "centre_err_mm", 0, 1e9);
        cm += c;
        cx = std::max(cx, c);
        wm += std::fabs(csv.number(r, "w_err_mm", -1e9, 1e9));
        hm += std::fabs(csv.number(r, "h_err_mm", -1e9, 1e9));
        if (!csv.text(r, "angle_err_deg").empty()) {
          const double a = csv.number(r, "angle_err_deg", 0, 360);
          ++angles;
          am += a;
          ax = std::max(ax, a);
        }
      }
      if (n == 0) continue;
      const double d = std::max(found, 1);
      out += fmt::format("{:<18}{:>6}{:>4}/{:<2}{:>10.3f}{:>10.3f}{:>10}{:>10}{:>10.3f}{:>10.3f}\n", name, nz, found, n, cm / d,
                         cx, angles ? fmt::format("{:.3f}", am / angles) : "-", angles ? fmt::format("{:.3f}", ax) : "-",
                         wm / d, hm / d);
    }
  return out;
}

}  // namespace

ExperimentRun run_sweep(const ModelSweep& o, const RunTarget& target) {
  const std::vector<std::string> names = object_names(o.objects);
  std::vector<std::string> header = {"trial", "seed", "object", "noise", "illumination", "shadow", "detected",
                                     "centre_err_mm", "angle_err_deg", "w_err_mm", "h_err_mm", "model_ms"};
  if (!target.experiment.empty()) header.insert(header.begin(), "experiment");
  CellPlan plan;
  plan.experiment = target.experiment.empty() ? "model" : target.experiment;
  std::string noise_key;
  for (double n : o.noises) noise_key += fmt::format("{},", n);
  plan.identity = !target.identity.empty() ? target.identity
                                           : fmt::format("model:{}:{}:{}:{}:{}:{}:{}", o.trials, noise_key, o.objects,
                                                         o.illumination, o.shadow, o.seed, o.timing);
  plan.outputs = {{"rows", target.out, io::csv_line(header), true}};
  plan.cells = static_cast<std::size_t>(o.trials);
  const auto lead = [&](std::vector<std::string> cells) {
    if (!target.experiment.empty()) cells.insert(cells.begin(), target.experiment);
    return cells;
  };
  plan.run = [&](std::size_t t) {
    using C = io::CsvWriter;
    const Trial r = run_trial(o, names, t);
    const bool d = r.detected;
    return io::CellLines{{io::csv_line(lead({C::cell(t), C::cell(r.seed), r.object, C::cell(r.noise), C::cell(o.illumination),
                                             C::cell(o.shadow), C::cell(d), d ? mm4(r.err.centre_mm) : "",
                                             d ? mm4(r.err.angle_deg) : "", d ? mm4(r.err.width_mm) : "",
                                             d ? mm4(r.err.height_mm) : "", o.timing ? mm4(r.model_ms) : ""}))}};
  };
  plan.failed = [&](std::size_t t) {
    using C = io::CsvWriter;
    const std::vector<std::string> keys =
        lead({C::cell(t), C::cell(core::mix_seed(o.seed, t)), names[t % names.size()],
              C::cell(o.noises[(t / names.size()) % o.noises.size()])});
    return io::CellLines{{failed_row(plan.outputs.front().header, keys)}};
  };
  RunControl ctl = target.control;
  if (ctl.jobs == 0) ctl.jobs = o.jobs;
  ExperimentRun result;
  result.cells = run_cells(plan, ctl);
  const io::CsvTable csv = io::CsvTable::parse(io::TextFile::from_string(target.out, result.cells.csv.front()), {});
  result.summary = summary_table(csv, names, o.noises) +
                   fmt::format("trials {}-{} of {} ({} resumed) in {:.1f} s -> {}\n", result.cells.first, result.cells.end,
                               result.cells.total, result.cells.resumed, result.cells.seconds, target.out);
  result.summary += failure_note(result.cells, target.out, result.ok);
  return result;
}

ModelSweep read_sweep(std::type_identity<ModelSweep>, const SweepReader& in) {
  const TomlReader& r = in.r;
  const toml::table& m = r.table(in.root, "model");
  r.only(m, {"trials", "noise", "objects", "illumination", "shadow", "seed", "jobs", "timing"}, "[model]");
  ModelSweep s;
  s.trials = static_cast<int>(r.integer(m, "trials", s.trials, 1, 1'000'000));
  s.noises = r.numbers(m, "noise", s.noises, 0, 50);
  s.objects = r.str(m, "objects", s.objects);
  r.at(m, "objects", [&] { return object_names(s.objects); });
  s.illumination = r.number(m, "illumination", s.illumination, 0, 0.6);
  s.shadow = r.boolean(m, "shadow", s.shadow);
  s.seed = static_cast<std::uint64_t>(r.integer(m, "seed", 1, 0, INT64_MAX));
  s.jobs = static_cast<int>(r.integer(m, "jobs", 0, 0, 1024));
  s.timing = r.boolean(m, "timing", true);
  in.check_cells(&m, static_cast<std::size_t>(s.trials));
  return s;
}

}  // namespace graspack::experiment
