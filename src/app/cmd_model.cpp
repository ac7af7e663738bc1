// graspack model: the object modeller's accuracy against exact ground truth
// (graspack/experiment/model_sweep.hpp runs it; its flags are the [model] keys).
#include <fmt/format.h>

#include <memory>

#include "commands.hpp"
#include "graspack/runner/cells.hpp"
#include "graspack/experiment/definition.hpp"

namespace graspack::app {

Runner add_model(CLI::App& app) {
  app.description(
      "Measure the object modeller against exact ground truth: each trial renders one object of the library\n"
      "at a random pose (seeded), models it from the image alone and compares the minimum box (mm, degrees).\n"
      "Every flag is a key of an experiment file's [model] (graspack list keys).\n"
      "Example:\n"
      "  graspack model --trials 1200 --noise 1,2,4 --out results/modeller.csv --force\n"
      "  graspack model --pile 3-6 --trials 400 --noise 2 --out piles.csv");
  auto values = std::make_shared<FlagValues>();
  auto control = std::make_shared<RunControl>();
  add_key_options(app, sweep_keys(std::type_identity<ModelSweep>{}), values);
  add_run_control(app, *control, false);
  return [values, control](const Context& ctx) { return run_kind("model", *values, *control, ctx); };
}

}  // namespace graspack::app
