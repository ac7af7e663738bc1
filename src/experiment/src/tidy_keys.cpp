// The tidy kind's keys, its outputs and its reader (an experiment file's [tidy]).
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "graspack/runner/options.hpp"
#include "graspack/instances/br_generator.hpp"
#include "sweep_reader.hpp"
#include "graspack/runner/cells.hpp"
#include "graspack/runner/metadata.hpp"
#include "graspack/io/atomic_file.hpp"
#include "graspack/io/error.hpp"
#include "graspack/vision/image_io.hpp"
#include "graspack/runner/schema.hpp"
#include "graspack/executor/tidy.hpp"
#include "graspack/grasp/grasp_planner.hpp"
#include "graspack/core/prng.hpp"
#include "graspack/io/atomic_file.hpp"
#include "graspack/io/csv.hpp"
#include "graspack/io/text.hpp"
#include "graspack/experiment/grasp_sweep.hpp"
#include "graspack/runner/options.hpp"
#include "graspack/experiment/tidy_sweep.hpp"

namespace graspack::experiment {
using namespace graspack::runner;  // the kinds run on the runner
namespace fs = std::filesystem;
// The [tidy] section of an experiment file.
std::vector<io::OutputSpec> sweep_outputs(const TidyOptions& s, const std::string& out) {
  return {{"rows", out}, {"summary", s.summary.empty() ? role_path(out, "summary") : s.summary}};
}

const std::vector<Key>& sweep_keys(std::type_identity<TidyOptions>) {
  using T = KeyType;
  static const std::vector<Key> keys = [] {
    std::vector<Key> k = {
        {"", "output", "--out", T::path, "", "", "Step CSV, one row per step", "", "results/tidy.csv"},
        {"tidy", "scene", "--scene", T::path, "", "", "A scene of one's own (shape name, JSON or file) instead of random tables"},
        {"tidy", "objects", "--objects", T::ranges, "", "10", "Objects per random table: N or a range like 5-25"},
        {"tidy", "scenes", "--scenes", T::integer, "", "1", "Random tables per error level (seeds seed, seed+1, ...)"},
        {"tidy", "seed", "--seed", T::integer, "", "1", "First table's seed"},
        {"tidy", "errors", "--errors", T::list, "", "none", "Error levels: none, low (0.5 mm, 0.5 deg, 0.3 mm opening, 0.5 mm slip), "
         "medium (1, 1, 0.5, 1), high (3, 3, 1.5, 3); standard deviations"},
        {"tidy", "safety", "--safety", T::list, "", "", "Safety margins to compare on the same tables: a margin in mm (4 is the "
         "executor's fixed default) or errors / errors:K, sized from the error level as K sqrt(2) sigma of where an object lands "
         "(K = 2; floor 4 mm), which also opens the jaws of every pick K sigma of the gripper's error wider; adds the columns "
         "safety, safety_mm"},
        {"tidy", "loop", "--loop", T::list, "", "", "Tray loops to compare: open (plan on where objects were planned to go, the "
         "paper), observe (model the tray after every placement), correct (observe, and regrasp and re-place an object seen "
         "breaking the tray's rules); adds the loop's columns"},
        {"tidy", "policy", "--policy", T::list, "", "", "The delivery planner's margin policies to compare: paper, shared (the "
         "default), jaws, jaws_outer; the tray check and the regrasps use the zones the policy reserved; adds the column policy"},
        {"tidy", "pick_order", "--pick-order", T::list, "", "", "Pick orders to compare: paper (the topmost object first) and/or "
         "best_place (of the objects nothing lies on, the one the delivery planner places best now); adds the column pick_order"},
        {"tidy", "faults", "--faults", T::text, "", "", "Seeded faults besides the errors: slip:P (an object slides 6-12 mm after "
         "release), drop:P (it drops on the way), noise:P (a tray image with a burst of noise), comma-separated, P in [0, 1]"},
        {"tidy", "tray", "--tray", T::text, "mm", "380x280", "Tray size LxW"},
        {"tidy", "planner", "--planner", T::text, "", "hough", "Grasp planner, for picking and the regrasp check (graspack list planners)"},
        {"tidy", "regrasp", "--regrasp", T::boolean, "", "true", "Check every stored object for regrasping after each placement (1/0)"},
    };
    const std::vector<Key> gripper = gripper_keys("tidy");
    k.insert(k.end(), gripper.begin(), gripper.end());
    k.insert(k.end(), {
        {"tidy", "summary", "--summary", T::path, "", "", "Summary CSV, one row per table (default: OUT with _summary.csv)"},
        {"tidy", "draw", "--draw", T::path, "", "", "Folder for the first table's step images (step_NN.png, with the step's table as "
         "a scene file step_NN.json that graspack render --scene reads), the loop's tray images and its final tray (tray.png)"},
        {"tidy", "timing", "--no-timing", T::boolean, "", "true", "Fill plan_ms; off gives byte-identical CSVs"},
        {"tidy", "jobs", "--jobs", T::integer, "", "0", "Threads (0: all cores); results do not depend on it"},
    });
    return k;
  }();
  return keys;
}

TidyOptions read_sweep(std::type_identity<TidyOptions>, const SweepReader& in) {
  const TomlReader& r = in.r;
  const toml::table& root = in.root;
  TidyOptions tidy;
  const toml::table& t = r.table(root, "tidy");
  r.only_keys(t, sweep_keys(std::type_identity<TidyOptions>{}), "tidy");
  tidy.gripper = r.gripper(t);
  if (t.get("scene")) {
    tidy.scene = in.beside(r.str(t, "scene"));  // a table of the user's
  }
  tidy.objects = r.str(t, "objects", "10");
  r.at(t, "objects", [&] { return parse_ranges(tidy.objects, 1, 60); });
  tidy.scenes = static_cast<int>(r.integer(t, "scenes", 1, 1, 100000));
  tidy.seed = static_cast<std::uint64_t>(r.integer(t, "seed", 1, 0, INT64_MAX));
  tidy.jobs = static_cast<int>(r.integer(t, "jobs", 0, 0, 1024));
  tidy.errors_list = r.list(t, "errors", "none");
  tidy.errors = parse_name_list(tidy.errors_list);
  r.at(t, "errors", [&] {
    for (const auto& e : tidy.errors) (void)executor::ExecutionErrors::level(e);
    if (tidy.errors.empty()) throw std::invalid_argument("give at least one level");
  });
  if (t.get("safety")) {
    tidy.safety = parse_name_list(r.list(t, "safety"));
    r.at(t, "safety", [&] {
      for (const auto& m : tidy.safety) tidy_safety_mm(m, {});
      if (tidy.safety.empty()) throw std::invalid_argument("'safety' lists no margin");
    });
  }
  if (t.get("loop")) {
    tidy.loops = parse_name_list(r.list(t, "loop"));
    r.at(t, "loop", [&] {
      for (const auto& l : tidy.loops) (void)executor::tray_loop_named(l);
      if (tidy.loops.empty()) throw std::invalid_argument("'loop' lists no tray loop");
    });
  }
  if (t.get("policy")) {
    tidy.policies = parse_name_list(r.list(t, "policy"));
    r.at(t, "policy", [&] {
      for (const auto& name : tidy.policies) (void)tidy_policy(name);
      if (tidy.policies.empty()) throw std::invalid_argument("'policy' lists no margin policy");
    });
  }
  if (t.get("pick_order")) {
    tidy.pick_orders = parse_name_list(r.list(t, "pick_order"));
    r.at(t, "pick_order", [&] {
      for (const auto& name : tidy.pick_orders) (void)executor::pick_order_named(name);
      if (tidy.pick_orders.empty()) throw std::invalid_argument("'pick_order' lists no pick order");
    });
  }
  tidy.faults = r.str(t, "faults", "");
  r.at(t, "faults", [&] { return executor::Faults::parse(tidy.faults); });
  tidy.tray = r.str(t, "tray", "380x280");
  r.at(t, "tray", [&] { return parse_tray(tidy.tray, "tray"); });
  tidy.regrasp = r.boolean(t, "regrasp", true);
  tidy.planner = r.planner(t);
  tidy.draw = r.str(t, "draw", "");  // a folder, relative to the working folder like 'output'
  tidy.summary = r.str(t, "summary", "");  // a file, relative to the working folder like 'output' 
  tidy.timing = r.boolean(t, "timing", true);
  tidy.out = in.x.output;
  in.check_cells(&t, static_cast<std::size_t>(tidy.scenes) * tidy.errors.size() * std::max<std::size_t>(1, tidy.safety.size()) *
                         std::max<std::size_t>(1, tidy.loops.size()) * std::max<std::size_t>(1, tidy.policies.size()));
  return tidy;
}

std::string_view sweep_help(std::type_identity<TidyOptions>) {
  return
      "Tidy a table into a tray with the mock executor: per step a fresh image, the object model of the topmost\n"
      "object, delivery planning on its box, grasp planning, execution with seeded robot errors, the exact tray\n"
      "check and the regrasp check of every stored object. One CSV row per step, one summary row per table.\n"
      "Every flag is a key of an experiment file's [tidy] (graspack list keys).\n"
      "Examples:\n"
      "  graspack tidy --objects 12 --seed 4 --errors low --out my_tidy.csv --draw tidy_pictures\n"
      "  graspack tidy --objects 5-25 --scenes 5 --errors none,low,medium,high --out my_tidies.csv";
}

}  // namespace graspack::experiment
