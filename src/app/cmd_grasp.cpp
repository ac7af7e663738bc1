// graspack grasp: the grasp experiment's flags (graspack/experiment/grasp_sweep.hpp runs it).
#include <fmt/format.h>

#include <memory>

#include "commands.hpp"
#include "graspack/runner/cells.hpp"
#include "graspack/experiment/grasp_sweep.hpp"
#include "graspack/runner/options.hpp"
#include "graspack/experiment/definition.hpp"
#include "graspack/grasp/grasp_planner.hpp"

namespace graspack::app {

Runner add_grasp(CLI::App& app) {
  app.description(
      "Plan parallel-jaw grasps from rendered camera images and check each one against the exact footprints:\n"
      "each trial renders a fresh scene (new seed, pose, noise), models the top object, plans, evaluates.\n"
      "Outcomes: success, collision_on_descent, no_contact, too_wide, not_antipodal, contact_too_short.\n"
      "Every flag is a key of an experiment file's [grasp] (graspack list keys).\n"
      "Examples:\n"
      "  graspack grasp --object paper --trials 100 --out results/grasp.csv\n"
      "  graspack grasp --object rattle --trials 1 --draw rattle.png --out rattle.csv\n"
      "  graspack grasp --scene instances/regression/scenes/overlapping.json --trials 20 --jaw-length-mm 30 --out mine.csv");
  auto values = std::make_shared<FlagValues>();
  auto control = std::make_shared<RunControl>();
  add_key_options(app, sweep_keys(std::type_identity<GraspOptions>{}), values);
  add_run_control(app, *control, false);
  return [values, control](const Context& ctx) { return run_kind("grasp", *values, *control, ctx); };
}

}  // namespace graspack::app
