// graspack tidy: the tidy-up experiment's flags (graspack/experiment/tidy_sweep.hpp runs it).
#include <fmt/format.h>

#include <memory>

#include "commands.hpp"
#include "graspack/experiment/cells.hpp"
#include "graspack/experiment/options.hpp"
#include "graspack/experiment/tidy_sweep.hpp"
#include "graspack/grasp/grasp_planner.hpp"

namespace graspack::app {

Runner add_tidy(CLI::App& app) {
  auto o = std::make_shared<TidyOptions>();
  app.description(
      "Tidy a table into a tray with the mock executor: per step a fresh image, the object model of the topmost\n"
      "object, delivery planning on its box, grasp planning, execution with seeded robot errors, the exact tray\n"
      "check and the regrasp check of every stored object. One CSV row per step, one summary row per table.\n"
      "Examples:\n"
      "  graspack tidy --objects 12 --seed 4 --errors low --out my_tidy.csv --draw tidy_pictures\n"
      "  graspack tidy --objects 5-25 --scenes 5 --errors none,low,medium,high --out my_tidies.csv");
  app.add_option("--scene", o->scene, "A scene spec (shape name, JSON or file) instead of random tables");
  app.add_option("--objects", o->objects, "Objects per random table: N or a range like 5-25")->capture_default_str();
  app.add_option("--scenes", o->scenes, "Random tables per error level (seeds --seed, --seed+1, ...)")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  app.add_option("--seed", o->seed, "First table's seed")->check(seed_check())->capture_default_str();
  app.add_option("--errors", o->errors_list,
                 "Comma list of error levels: none, low (0.5 mm, 0.5 deg, 0.3 mm opening, 0.5 mm slip), medium (1, 1, "
                 "0.5, 1), high (3, 3, 1.5, 3); standard deviations")
      ->capture_default_str();
  auto safety = std::make_shared<std::string>();
  app.add_option("--safety", *safety,
                 "Comma list of safety margins to compare, each on the same tables: a margin in mm (4 is the "
                 "executor's fixed default) or errors / errors:K, sized from the error level as K sqrt(2) sigma of "
                 "where an object lands (K = 2; floor 4 mm), which also opens the jaws of every pick K sigma of the "
                 "gripper's error wider than the object (floor: --clearance-mm; README, graspack tidy); adds the "
                 "columns safety, safety_mm");
  auto loops = std::make_shared<std::string>();
  app.add_option("--loop", *loops,
                 "Comma list of tray loops to compare on the same tables: open (plan on where objects were planned "
                 "to go, the paper), observe (model the tray after every placement, plan on the observed boxes), "
                 "correct (observe, and regrasp and re-place an object seen breaking the tray's rules); adds the "
                 "columns loop, action, round, fault, issues, seen, observe_ms and the summary's loop columns");
  auto policies = std::make_shared<std::string>();
  app.add_option("--policy", *policies,
                 "Comma list of the delivery planner's margin policies to compare on the same tables: paper, shared "
                 "(the default: jaw zones along the whole jaw sides), jaws (zones as long as the jaws plus clearance, "
                 "mid-side), jaws_outer (such zones at the side's end nearer a wall); the tray check and the regrasps "
                 "use the zones the policy reserved (with short zones the regrasp closes there, the jaws opened to "
                 "the modelled box's width); adds the column policy");
  app.add_option("--faults", o->faults,
                 "Seeded faults besides the errors: slip:P (an object slides 6-12 mm after release), drop:P (it drops "
                 "on the way: 10-40 mm off, turned up to 45 deg), noise:P (a tray image with a burst of noise), "
                 "comma-separated, P in [0, 1]; adds the loop's columns");
  app.add_option("--tray", o->tray, "Tray size LxW in mm")->capture_default_str();
  app.add_option("--planner", o->planner, "Grasp planner, for picking and the regrasp check: " + grasp::grasp_planner_names())
      ->check(grasp_planner_check())
      ->capture_default_str();
  app.add_option("--regrasp", o->regrasp, "Check every stored object for regrasping after each placement (1/0)")
      ->check(zero_or_one())
      ->capture_default_str();
  app.add_flag("--no-timing", o->no_timing, "Leave plan_ms empty (byte-identical CSV across runs)");
  auto control = std::make_shared<RunControl>();
  add_run_control(app, *control);
  add_gripper_options(app, o->gripper);
  app.add_option("--out", o->out, "Step CSV")->capture_default_str();
  app.add_option("--summary", o->summary, "Summary CSV (default: OUT with _summary.csv)");
  app.add_option("--draw", o->draw, "Folder for the first table's step images (step_NN.png, with the step's table as a scene file step_NN.json that graspack render --scene reads), the loop's tray images (look_NN_R.png) and its final tray (tray.png, like Figure 5d)");
  return [o, control, safety, loops, policies, &app](const Context& ctx) {
    control->overwrite = ctx.overwrite;
    // Each name of a comma list checked by `check`, its error prefixed with the flag.
    const auto checked_names = [&app](const std::string& list, const char* flag, const auto& check) {
      std::vector<std::string> names = parse_name_list(list);
      if (names.empty() && app.count(flag) > 0) throw std::invalid_argument(std::string(flag) + ": give at least one name");
      for (const auto& name : names) {
        try {
          (void)check(name);
        } catch (const std::invalid_argument& e) {
          throw std::invalid_argument(std::string(flag) + ": " + e.what());
        }
      }
      return names;
    };
    o->safety = checked_names(*safety, "--safety", [](const std::string& m) { return tidy_safety_mm(m, {}); });
    o->loops = checked_names(*loops, "--loop", [](const std::string& l) { return executor::tray_loop_named(l); });
    o->policies = checked_names(*policies, "--policy", [](const std::string& name) { return tidy_policy(name); });
    try {
      (void)executor::Faults::parse(o->faults);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(std::string("--faults: ") + e.what());
    }
    o->errors = checked_names(o->errors_list, "--errors", [](const std::string& e) { return executor::ExecutionErrors::level(e); });
    if (o->errors.empty()) throw std::invalid_argument("--errors: give at least one level");
    o->timing = !o->no_timing;
    const ExperimentRun run = run_sweep(*o, RunTarget{"", o->out, "", *control});
    fmt::print("{}", run.summary);
    return run.ok ? 0 : 1;
  };
}

}  // namespace graspack::app
