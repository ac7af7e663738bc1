// graspack tidy: the tidy-up experiment (graspack/experiment/tidy_sweep.hpp
// runs it; its flags are the [tidy] keys).
#include <fmt/format.h>

#include <memory>

#include "commands.hpp"
#include "graspack/runner/cells.hpp"
#include "graspack/experiment/definition.hpp"

namespace graspack::app {

Runner add_tidy(CLI::App& app) {
  app.description(
      "Tidy a table into a tray with the mock executor: per step a fresh image, the object model of the topmost\n"
      "object, delivery planning on its box, grasp planning, execution with seeded robot errors, the exact tray\n"
      "check and the regrasp check of every stored object. One CSV row per step, one summary row per table.\n"
      "Every flag is a key of an experiment file's [tidy] (graspack list keys).\n"
      "Examples:\n"
      "  graspack tidy --objects 12 --seed 4 --errors low --out my_tidy.csv --draw tidy_pictures\n"
      "  graspack tidy --objects 5-25 --scenes 5 --errors none,low,medium,high --out my_tidies.csv");
  auto values = std::make_shared<FlagValues>();
  auto control = std::make_shared<RunControl>();
  add_key_options(app, sweep_keys(std::type_identity<TidyOptions>{}), values);
  add_run_control(app, *control, false);
  return [values, control](const Context& ctx) { return run_kind("tidy", *values, *control, ctx); };
}

}  // namespace graspack::app
