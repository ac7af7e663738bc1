// graspack tidy: the mock executor, end to end.
#include <fmt/format.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <filesystem>
#include <map>
#include <memory>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "cell_run.hpp"
#include "commands.hpp"
#include "experiment.hpp"
#include "graspack/io/error.hpp"
#include "png.hpp"
#include "graspack/executor/tidy.hpp"
#include "graspack/core/prng.hpp"
#include "graspack/io/atomic_file.hpp"
#include "graspack/io/csv.hpp"
#include "graspack/io/text.hpp"
#include "grasp_sweep.hpp"
#include "options.hpp"
#include "tidy_sweep.hpp"

namespace graspack::app {
namespace fs = std::filesystem;
namespace {

struct Job {
  int scene = 0;
  std::uint64_t seed = 0;
  std::string errors;
  int objects = 0;
  executor::TidyResult result;
};

std::string no_commas(std::string s) {
  for (char& c : s)
    if (c == ',' || c == '"' || c == '\n') c = ';';
  return s;
}

// The pictures go into a folder: refuse, before any work, a file in its
// place or pictures of an earlier run that --force does not allow replacing.
void check_draw_folder(const std::string& dir) {
  if (dir.empty()) return;
  std::error_code ec;
  const fs::path d(dir);
  if (fs::exists(d, ec) && !fs::is_directory(d, ec))
    throw io::InputError(dir, 0, "--draw names a file; it takes a folder for the step pictures");
  if (!fs::is_directory(d, ec) || io::overwrite_allowed()) return;
  for (const auto& e : fs::directory_iterator(d, ec)) {
    const std::string n = e.path().filename().string();
    if (n == "tray.png" || (n.rfind("step_", 0) == 0 && e.path().extension() == ".png"))
      throw io::InputError(e.path().string(), 0, "--draw: pictures of an earlier run are here; pass --force to replace them");
  }
}

}  // namespace

int run_tidy_experiment(const TidyOptions& o, const std::string& experiment, const RunControl& control,
                        const std::string& identity) {
  const std::string summary = o.summary.empty() ? role_path(o.out, "summary") : o.summary;
  io::check_outputs({{"--out", o.out}, {"--out's sidecar", sidecar_for(o.out)}, {"--summary", summary}});
  check_draw_folder(o.draw);
  check_gripper(o.gripper, "--");
  const auto [tw, th] = parse_tray(o.tray);
  int lo = 0, hi = 0;
  {
    const auto r = parse_ranges(o.objects, 1, 60, "--objects");
    lo = r.front();
    hi = r.back();
  }
  // One cell per table: error levels in the given order, seeds seed, seed+1, ...
  std::vector<Job> jobs;
  for (const std::string& level : o.errors) {
    executor::ExecutionErrors::level(level);  // validates the name
    for (int k = 0; k < o.scenes; ++k) {
      Job j;
      j.scene = static_cast<int>(jobs.size());
      j.seed = o.seed + static_cast<std::uint64_t>(k);
      j.errors = level;
      core::SplitMix64 rng(core::mix_seed(j.seed, 0x0b1ec7));
      j.objects = lo + static_cast<int>(rng.below(static_cast<std::uint64_t>(hi - lo + 1)));
      jobs.push_back(j);
    }
  }
  const vision::Scene given = o.scene.empty() ? vision::Scene{} : vision::parse_scene(o.scene);
  // Steps: one row each; summaries in their own file (one row per table).
  std::vector<std::string> h1 = {"scene", "seed", "errors", "step", "object", "name", "grasp_outcome", "placed", "x_mm",
                                 "y_mm", "yaw_deg", "pos_err_mm", "collision", "regraspable", "stored", "plan_ms"};
  std::vector<std::string> h2 = {"scene", "seed", "errors", "objects", "moved", "left_behind", "density", "collisions",
                                 "regraspable", "regraspable_fraction", "tray_valid", "steps", "first_violation"};
  if (!experiment.empty()) {
    h1.insert(h1.begin(), "experiment");
    h2.insert(h2.begin(), "experiment");
  }
  CellPlan plan;
  plan.experiment = experiment.empty() ? "tidy" : experiment;
  plan.identity = !identity.empty() ? identity
                                    : fmt::format("tidy:{}:{}:{}:{}:{}:{}:{}:{}:{}", o.scene, o.objects, o.scenes, o.seed,
                                                  o.errors_list, o.tray, o.regrasp, o.timing, gripper_key(o.gripper));
  plan.outputs = {{"rows", o.out, io::csv_line(h1)}, {"summary", summary, io::csv_line(h2)}};
  plan.cells = jobs.size();
  plan.run = [&](std::size_t i) {
    Job j = jobs[i];
    executor::TidyParams p;
    p.tray_w_mm = static_cast<double>(tw) / 1000;
    p.tray_h_mm = static_cast<double>(th) / 1000;
    p.errors = executor::ExecutionErrors::level(j.errors);
    p.gripper = o.gripper;
    p.packing.margins.jaw_mm = o.gripper.jaw_thickness_mm;
    p.packing.margins.clearance_mm = o.gripper.jaw_clearance_mm;
    p.regrasp_check = o.regrasp;
    const vision::Scene table = o.scene.empty() ? executor::random_table(j.objects, j.seed) : given;
    if (!o.scene.empty()) j.objects = static_cast<int>(table.objects.size());
    const bool drawn = !o.draw.empty() && i == 0;
    j.result = executor::tidy(table, p, j.seed, drawn);
    if (drawn) {
      const auto& r = j.result;
      for (std::size_t k = 0; k < r.step_images.size(); ++k)
        write_png((std::filesystem::path(o.draw) / fmt::format("step_{:02}.png", k)).string(), r.step_images[k]);
      if (!r.tray_scene.objects.empty())
        write_png((std::filesystem::path(o.draw) / "tray.png").string(), vision::render(r.tray_scene));
    }
    using C = io::CsvWriter;
    io::CellLines lines(2);
    for (const auto& s : j.result.steps) {
      std::vector<std::string> c = {C::cell(j.scene), C::cell(j.seed), j.errors, C::cell(s.step), C::cell(s.object),
                                    s.name, s.grasp_outcome, C::cell(s.placed),
                                    s.placed ? fmt::format("{:.3f}", s.x_mm) : "", s.placed ? fmt::format("{:.3f}", s.y_mm) : "",
                                    s.placed ? fmt::format("{:.3f}", s.yaw_deg) : "",
                                    s.placed ? fmt::format("{:.3f}", s.pos_err_mm) : "", C::cell(s.collision),
                                    C::cell(s.regraspable), C::cell(s.stored), o.timing ? fmt::format("{:.3f}", s.plan_ms) : ""};
      if (!experiment.empty()) c.insert(c.begin(), experiment);
      lines[0].push_back(io::csv_line(c));
    }
    const auto& m = j.result.summary;
    std::vector<std::string> c = {C::cell(j.scene), C::cell(j.seed), j.errors, C::cell(m.objects), C::cell(m.moved),
                                  C::cell(m.left_behind), fmt::format("{:.6f}", m.density), C::cell(m.collisions),
                                  C::cell(m.regraspable),
                                  fmt::format("{:.4f}", m.moved ? static_cast<double>(m.regraspable) / m.moved : 0.0),
                                  C::cell(m.tray_valid), C::cell(m.steps), no_commas(m.first_violation)};
    if (!experiment.empty()) c.insert(c.begin(), experiment);
    lines[1].push_back(io::csv_line(c));
    return lines;
  };
  RunControl ctl = control;
  if (ctl.jobs == 0) ctl.jobs = o.jobs;
  const CellRun run = run_cells(plan, ctl);

  // Summary per error level, from the summary CSV (resumed tables included).
  const io::CsvTable sum = io::CsvTable::parse(io::TextFile::from_string(summary, run.csv[1]), {});
  fmt::print("{:<8}{:>8}{:>9}{:>9}{:>9}{:>10}{:>11}{:>8}\n", "errors", "tables", "objects", "moved", "density",
             "collisions", "regrasp", "valid");
  for (const std::string& level : o.errors) {
    long t = 0, objs = 0, moved = 0, coll = 0, regr = 0, valid = 0;
    double dens = 0;
    for (std::size_t r = 0; r < sum.size(); ++r) {
      if (sum.text(r, "errors") != level) continue;
      ++t;
      objs += sum.integer(r, "objects", 0, 1000000);
      moved += sum.integer(r, "moved", 0, 1000000);
      coll += sum.integer(r, "collisions", 0, 1000000);
      regr += sum.integer(r, "regraspable", 0, 1000000);
      valid += sum.integer(r, "tray_valid", 0, 1);
      dens += sum.number(r, "density", 0, 1);
    }
    fmt::print("{:<8}{:>8}{:>9}{:>8.1f}%{:>8.1f}%{:>10}{:>10.1f}%{:>7}/{}\n", level, t, objs,
               100.0 * moved / std::max(objs, 1L), 100.0 * dens / std::max(t, 1L), coll, 100.0 * regr / std::max(moved, 1L),
               valid, t);
  }
  fmt::print("tables {}-{} of {} ({} resumed) in {:.1f} s -> {} and {}\n", run.first, run.end, run.total, run.resumed,
             run.seconds, o.out, summary);
  return 0;
}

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
  app.add_option("--seed", o->seed, "First table's seed")->capture_default_str();
  app.add_option("--errors", o->errors_list,
                 "Comma list of error levels: none, low (0.5 mm, 0.5 deg, 0.3 mm opening, 0.5 mm slip), medium (1, 1, "
                 "0.5, 1), high (3, 3, 1.5, 3); standard deviations")
      ->capture_default_str();
  app.add_option("--tray", o->tray, "Tray size LxW in mm")->capture_default_str();
  app.add_option("--regrasp", o->regrasp, "Check every stored object for regrasping after each placement (1/0)")
      ->capture_default_str();
  app.add_flag("--no-timing", o->no_timing, "Leave plan_ms empty (byte-identical CSV across runs)");
  auto control = std::make_shared<RunControl>();
  add_run_control(app, *control);
  add_gripper_options(app, o->gripper);
  app.add_option("--out", o->out, "Step CSV")->capture_default_str();
  app.add_option("--summary", o->summary, "Summary CSV (default: OUT with _summary.csv)");
  app.add_option("--draw", o->draw, "Folder for the first table's step images and its final tray (like Figure 5d)");
  return [o, control] {
    o->errors = parse_name_list(o->errors_list);
    if (o->errors.empty()) throw std::invalid_argument("--errors: give at least one level");
    o->timing = !o->no_timing;
    return run_tidy_experiment(*o, "", *control);
  };
}

}  // namespace graspack::app
