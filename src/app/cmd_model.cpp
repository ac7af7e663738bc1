// graspack model: the object modeller's accuracy against exact ground truth
// (graspack/experiment/model_sweep.hpp runs it).
#include <fmt/format.h>

#include <algorithm>
#include <memory>
#include <stdexcept>

#include "commands.hpp"
#include "graspack/experiment/cells.hpp"
#include "graspack/experiment/model_sweep.hpp"
#include "graspack/experiment/options.hpp"

namespace graspack::app {
namespace {

struct ModelFlags {
  ModelSweep sweep;
  std::string noise = "1,2,4";
  std::string out = "results/modeller.csv";
  bool no_timing = false;
  std::string pile;
  RunControl control;
};

}  // namespace

Runner add_model(CLI::App& app) {
  auto o = std::make_shared<ModelFlags>();
  app.description(
      "Measure the object modeller against exact ground truth: each trial renders one object of the library\n"
      "at a random pose (seeded), models it from the image alone and compares the minimum box (mm, degrees).\n"
      "Example:\n"
      "  graspack model --trials 1200 --noise 1,2,4 --out results/modeller.csv --force\n"
      "  graspack model --pile 3-6 --trials 400 --noise 2 --out piles.csv");
  app.add_option("--trials", o->sweep.trials, "Number of scenes (objects and noise levels cycle)")
      ->check(CLI::Range(1, 1000000))
      ->capture_default_str();
  app.add_option("--noise", o->noise, "Comma list of sensor noise levels (grey levels, standard deviation)")->capture_default_str();
  app.add_option("--objects", o->sweep.objects, "all, paper, or one shape name")->capture_default_str();
  app.add_option("--pile", o->pile,
                 "Random piles instead of single objects: N or MIN-MAX objects per scene (1..12), shapes drawn from\n"
                 "--objects; judges whether the first model (the one a tidy-up grasps) shows an object nothing lies on");
  app.add_option("--illumination", o->sweep.illumination, "Uneven lighting strength (0..0.6)")
      ->check(finite_in(0.0, 0.6))
      ->capture_default_str();
  app.add_option("--shadow", o->sweep.shadow, "Soft shadows on (1) or off (0)")->check(zero_or_one())->capture_default_str();
  app.add_option("--seed", o->sweep.seed, "Base seed; trial t uses a seed mixed from it and t")
      ->check(seed_check())
      ->capture_default_str();
  add_run_control(app, o->control);
  app.add_option("--out", o->out, "CSV output")->capture_default_str();
  app.add_flag("--no-timing", o->no_timing, "Leave model_ms empty (byte-identical CSV across runs)");
  return [o](const Context& ctx) {
    o->sweep.noises = parse_number_list(o->noise, 0, 50, "--noise");
    o->sweep.timing = !o->no_timing;
    if (!o->pile.empty()) {
      const std::vector<int> sizes = parse_ranges(o->pile, 1, 12, "--pile");
      o->sweep.pile_min = *std::min_element(sizes.begin(), sizes.end());
      o->sweep.pile_max = *std::max_element(sizes.begin(), sizes.end());
      if (o->sweep.pile_max - o->sweep.pile_min + 1 != static_cast<int>(sizes.size()))
        throw std::invalid_argument("--pile: expected N or MIN-MAX, e.g. 3-6");
    }
    o->control.overwrite = ctx.overwrite;
    const ExperimentRun run = run_sweep(o->sweep, RunTarget{"", o->out, "", o->control});
    fmt::print("{}", run.summary);
    return run.ok ? 0 : 1;
  };
}

}  // namespace graspack::app
