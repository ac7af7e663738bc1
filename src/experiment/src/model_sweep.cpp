#include "graspack/experiment/model_sweep.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>

#include "graspack/core/prng.hpp"
#include "graspack/runner/metadata.hpp"
#include "graspack/runner/options.hpp"
#include "graspack/runner/schema.hpp"
#include "graspack/io/csv.hpp"
#include "graspack/io/text.hpp"
#include "graspack/vision/model_accuracy.hpp"
#include "graspack/vision/modeller.hpp"
#include "graspack/vision/scene.hpp"
#include "graspack/vision/shapes.hpp"
#include "sweep_reader.hpp"

namespace graspack::experiment {
using namespace graspack::runner;  // the kinds run on the runner
namespace {

struct Trial {
  std::size_t trial = 0;
  std::uint64_t seed = 0;
  std::string object;
  double noise = 0;
  bool detected = false;
  vision::BoxError err;
  double model_ms = 0;
  // Piles only:
  int pile = 1;
  int models = 0;          ///< models the image gave
  std::string top;         ///< the truth object the first model shows ("" when none)
  double top_hidden = 0;   ///< how much of it later objects cover (0: nothing lies on it)
};

/// The trial's object count and noise level: noise cycles fastest, then the
/// object (or the pile's size).
int pile_size(const ModelSweep& o, std::size_t t) {
  if (!o.piles()) return 1;
  return o.pile_min + static_cast<int>((t / o.noises.size()) % static_cast<std::size_t>(o.pile_max - o.pile_min + 1));
}

/// A random pile: which object does the first model show, and is it on top?
Trial run_pile(const ModelSweep& o, const std::vector<std::string>& names, std::size_t t) {
  Trial r;
  r.trial = t;
  r.seed = core::mix_seed(o.seed, static_cast<std::uint64_t>(t));
  r.object = "pile";
  r.noise = o.noises[t % o.noises.size()];
  r.pile = pile_size(o, t);
  vision::Scene scene = vision::random_pile(names, r.pile, r.seed);
  scene.render.noise = r.noise;
  scene.render.illumination = o.illumination;
  scene.render.shadow = o.shadow;
  const cv::Mat img = vision::render(scene);
  const auto t0 = std::chrono::steady_clock::now();
  const auto models = vision::model_objects(img, scene.camera, vision::modeller_params_for(scene));
  r.model_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  r.models = static_cast<int>(models.size());
  if (models.empty()) return r;
  const auto truth = vision::ground_truth(scene);
  const int k = vision::shown_truth(models.front(), truth, scene.camera);
  if (k < 0) return r;
  r.detected = true;
  r.top = truth[static_cast<std::size_t>(k)].name;
  r.top_hidden = vision::hidden_fraction(scene)[static_cast<std::size_t>(k)];
  r.err = vision::compare_box(models.front().box_mm, truth[static_cast<std::size_t>(k)]);
  return r;
}

Trial run_trial(const ModelSweep& o, const std::vector<std::string>& names, std::size_t t) {
  if (o.piles()) return run_pile(o, names, t);
  Trial r;
  r.trial = t;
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
  const auto models = vision::model_objects(img, scene.camera, vision::modeller_params_for(scene));
  r.model_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  const auto truth = vision::ground_truth(scene);
  if (!models.empty()) {
    r.detected = true;
    r.err = vision::compare_box(models.front().box_mm, truth.front());
  }
  return r;
}


/// An object is on top when later objects hide at most this fraction of it
/// (a neighbour's anti-aliased rim may cover a few pixels).
constexpr double kOnTop = 0.01;

std::string mm4(double v) { return std::isnan(v) ? std::string() : fmt::format("{:.4f}", v); }

/// Mean and worst box errors per object and noise level.
std::string summary_table(const std::vector<Trial>& trials, const std::vector<std::string>& names,
                          const std::vector<double>& noises) {
  std::string out = fmt::format("{:<18}{:>6}{:>7}{:>10}{:>10}{:>10}{:>10}{:>10}{:>10}\n", "object", "noise", "found",
                                "ctr_mean", "ctr_max", "ang_mean", "ang_max", "|w|_mean", "|h|_mean");
  for (const auto& name : names)
    for (double nz : noises) {
      int n = 0, found = 0, angles = 0;
      double cm = 0, cx = 0, am = 0, ax = 0, wm = 0, hm = 0;
      for (const Trial& t : trials) {
        if (t.object != name || t.noise != nz) continue;
        ++n;
        if (!t.detected) continue;
        ++found;
        cm += t.err.centre_mm;
        cx = std::max(cx, t.err.centre_mm);
        wm += std::fabs(t.err.width_mm);
        hm += std::fabs(t.err.height_mm);
        if (!std::isnan(t.err.angle_deg)) {
          ++angles;
          am += t.err.angle_deg;
          ax = std::max(ax, t.err.angle_deg);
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

/// Per pile size and noise level: how often the model a tidy-up would grasp
/// shows an object nothing lies on, and how well its box fits when it does.
std::string pile_table(const std::vector<Trial>& trials, const ModelSweep& o) {
  std::string out = fmt::format("{:<6}{:>6}{:>8}{:>10}{:>10}{:>10}{:>10}\n", "pile", "noise", "scenes", "top_right", "box_ok",
                                "ctr_med", "ctr_max");
  for (int n = o.pile_min; n <= o.pile_max; ++n)
    for (double nz : o.noises) {
      int scenes = 0, right = 0, ok = 0;
      std::vector<double> ctr;
      for (const Trial& t : trials) {
        if (t.pile != n || t.noise != nz) continue;
        ++scenes;
        if (!t.detected || !(t.top_hidden <= kOnTop)) continue;
        ++right;
        ctr.push_back(t.err.centre_mm);
        ok += t.err.centre_mm <= 2 && std::fabs(t.err.width_mm) <= 2 && std::fabs(t.err.height_mm) <= 2 &&
              !(t.err.angle_deg > 3);
      }
      if (scenes == 0) continue;
      std::sort(ctr.begin(), ctr.end());
      out += fmt::format("{:<6}{:>6}{:>8}{:>9.1f}%{:>9.1f}%{:>10}{:>10}\n", n, nz, scenes, 100.0 * right / scenes,
                         right ? 100.0 * ok / right : 0.0, ctr.empty() ? "-" : fmt::format("{:.3f}", ctr[ctr.size() / 2]),
                         ctr.empty() ? "-" : fmt::format("{:.3f}", ctr.back()));
    }
  return out + fmt::format("top_right: the first model shows an object at most {:.0f} % hidden; box_ok: of those, centre, sides\n"
                           "within 2 mm and angle within 3 degrees\n", 100 * kOnTop);
}

}  // namespace

std::vector<std::string> model_object_names(const std::string& objects) {
  const std::vector<std::string> names = objects == "all"     ? vision::shape_names()
                                         : objects == "paper" ? vision::paper_objects()
                                         : objects == "families" ? vision::shape_families()
                                                              : parse_name_list(objects);
  for (const auto& n : names) vision::make_shape(n);  // throws on unknown names
  return names;
}

ExperimentRun run_sweep(const ModelSweep& o, const RunTarget& target) {
  const std::vector<std::string> names = model_object_names(o.objects);
  using C = io::CsvWriter;
  const auto if_found = [](const Trial& t, double v) { return t.detected ? mm4(v) : std::string(); };
  std::vector<Column<Trial>> columns({
      {"trial", [](const Trial& t) { return C::cell(t.trial); }},
      {"seed", [](const Trial& t) { return C::cell(t.seed); }},
      {"object", [](const Trial& t) { return t.object; }, [](Trial& t, std::string_view v) { t.object = v; }},
      {"noise", [](const Trial& t) { return C::cell(t.noise); }, [](Trial& t, std::string_view v) { t.noise = read_number(v); }},
      {"illumination", [&](const Trial&) { return C::cell(o.illumination); }},
      {"shadow", [&](const Trial&) { return C::cell(o.shadow); }},
      {"detected", [](const Trial& t) { return C::cell(t.detected); }, [](Trial& t, std::string_view v) { t.detected = v == "1"; }},
      {"centre_err_mm", [&](const Trial& t) { return if_found(t, t.err.centre_mm); },
       [](Trial& t, std::string_view v) { t.err.centre_mm = read_number(v); }},
      {"angle_err_deg", [&](const Trial& t) { return if_found(t, t.err.angle_deg); },
       [](Trial& t, std::string_view v) { t.err.angle_deg = read_number(v); }},
      {"w_err_mm", [&](const Trial& t) { return if_found(t, t.err.width_mm); },
       [](Trial& t, std::string_view v) { t.err.width_mm = read_number(v); }},
      {"h_err_mm", [&](const Trial& t) { return if_found(t, t.err.height_mm); },
       [](Trial& t, std::string_view v) { t.err.height_mm = read_number(v); }},
      {"model_ms", [&](const Trial& t) { return o.timing ? mm4(t.model_ms) : std::string(); }},
  });
  if (o.piles())
    columns.insert(columns.end(), {
        {"pile", [](const Trial& t) { return C::cell(t.pile); }, [](Trial& t, std::string_view v) { t.pile = static_cast<int>(read_integer(v)); }},
        {"models", [](const Trial& t) { return C::cell(t.models); }},
        {"top_object", [](const Trial& t) { return t.top; }},
        {"top_hidden", [](const Trial& t) { return t.detected ? mm4(t.top_hidden) : std::string(); },
         [](Trial& t, std::string_view v) { t.top_hidden = read_number(v); }},
    });
  const Schema<Trial> schema(std::move(columns));
  CellPlan plan;
  plan.experiment = target.experiment.empty() ? "model" : target.experiment;
  std::string noise_key;
  for (double n : o.noises) noise_key += fmt::format("{},", n);
  plan.identity = !target.identity.empty() ? target.identity
                                           : fmt::format("model:{}:{}:{}:{}:{}:{}:{}", o.trials, noise_key, o.objects,
                                                         o.illumination, o.shadow, o.seed, o.timing) +
                                                 (o.piles() ? fmt::format(":pile{}-{}", o.pile_min, o.pile_max) : "");
  plan.outputs = {{"rows", target.out, schema.header(target.experiment), true}};
  plan.cells = static_cast<std::size_t>(o.trials);
  const auto lead = [&](std::vector<std::string> cells) {  // the experiment column of a failed row
    if (!target.experiment.empty()) cells.insert(cells.begin(), target.experiment);
    return cells;
  };
  plan.run = [&](std::size_t t) { return io::CellLines{{schema.line(run_trial(o, names, t), target.experiment)}}; };
  plan.failed = [&](std::size_t t) {
    const std::vector<std::string> keys =
        o.piles() ? lead({C::cell(t), C::cell(core::mix_seed(o.seed, t)), "pile", C::cell(o.noises[t % o.noises.size()])})
                  : lead({C::cell(t), C::cell(core::mix_seed(o.seed, t)), names[t % names.size()],
                          C::cell(o.noises[(t / names.size()) % o.noises.size()])});
    return io::CellLines{{failed_row(plan.outputs.front().header, keys)}};
  };
  RunControl ctl = target.control;
  if (ctl.jobs == 0) ctl.jobs = o.jobs;
  ExperimentRun result;
  result.cells = run_cells(plan, ctl);
  const auto rows = schema.read(result.cells.csv.front(), target.out);
  result.summary = (o.piles() ? pile_table(rows, o) : summary_table(rows, names, o.noises)) +
                   fmt::format("trials {}-{} of {} ({} resumed) in {:.1f} s -> {}\n", result.cells.first, result.cells.end,
                               result.cells.total, result.cells.resumed, result.cells.seconds, target.out);
  result.summary += failure_note(result.cells, target.out, result.ok);
  return result;
}

}  // namespace graspack::experiment
