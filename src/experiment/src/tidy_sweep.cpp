// The tidy-up experiment: the mock executor, end to end, one cell per table.
#include <fmt/format.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <filesystem>
#include <map>
#include <memory>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "graspack/experiment/options.hpp"
#include "graspack/instances/br_generator.hpp"
#include "sweep_reader.hpp"
#include "graspack/experiment/cells.hpp"
#include "graspack/experiment/metadata.hpp"
#include "graspack/io/error.hpp"
#include "graspack/experiment/png.hpp"
#include "graspack/executor/tidy.hpp"
#include "graspack/grasp/grasp_planner.hpp"
#include "graspack/core/prng.hpp"
#include "graspack/io/atomic_file.hpp"
#include "graspack/io/csv.hpp"
#include "graspack/io/text.hpp"
#include "graspack/experiment/grasp_sweep.hpp"
#include "graspack/experiment/options.hpp"
#include "graspack/experiment/tidy_sweep.hpp"

namespace graspack::experiment {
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
void check_draw_folder(const std::string& dir, io::Overwrite overwrite) {
  if (dir.empty()) return;
  std::error_code ec;
  const fs::path d(dir);
  if (fs::exists(d, ec) && !fs::is_directory(d, ec))
    throw io::InputError(dir, 0, "--draw names a file; it takes a folder for the step pictures");
  if (!fs::is_directory(d, ec) || overwrite == io::Overwrite::replace) return;
  for (const auto& e : fs::directory_iterator(d, ec)) {
    const std::string n = e.path().filename().string();
    if (n == "tray.png" || (n.rfind("step_", 0) == 0 && e.path().extension() == ".png"))
      throw io::InputError(e.path().string(), 0, "--draw: pictures of an earlier run are here; pass --force to replace them");
  }
}

}  // namespace

ExperimentRun run_sweep(const TidyOptions& sweep, const RunTarget& target) {
  TidyOptions o = sweep;
  o.out = target.out;
  const std::string& experiment = target.experiment;
  const std::string& identity = target.identity;
  const RunControl& control = target.control;
  const std::string summary = o.summary.empty() ? role_path(o.out, "summary") : o.summary;
  io::check_outputs({{"--out", o.out}, {"--out's sidecar", sidecar_for(o.out)}, {"--summary", summary}}, control.overwrite);
  check_draw_folder(o.draw, control.overwrite);
  check_gripper(o.gripper, "--");
  const std::pair<std::int64_t, std::int64_t> tray_um = parse_tray(o.tray);
  const std::int64_t tw = tray_um.first, th = tray_um.second;  // not a structured binding: the cells capture them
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
                                                  o.errors_list, o.tray, o.regrasp, o.timing, gripper_key(o.gripper)) +
                                                  (o.planner == "hough" ? "" : ":" + o.planner);
  plan.outputs = {{"rows", o.out, io::csv_line(h1)}, {"summary", summary, io::csv_line(h2), true}};
  plan.failed = [&, h2](std::size_t i) {  // no steps; the table's summary row says why
    const Job& j = jobs[i];
    std::vector<std::string> keys = {io::CsvWriter::cell(j.scene), io::CsvWriter::cell(j.seed), j.errors};
    if (!experiment.empty()) keys.insert(keys.begin(), experiment);
    return io::CellLines{{}, {failed_row(io::csv_line(h2), std::move(keys))}};
  };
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
    p.planner = o.planner;
    const vision::Scene table = o.scene.empty() ? executor::random_table(j.objects, j.seed) : given;
    if (!o.scene.empty()) j.objects = static_cast<int>(table.objects.size());
    const bool drawn = !o.draw.empty() && i == 0;
    j.result = executor::tidy(table, p, j.seed, drawn);
    if (drawn) {
      const auto& r = j.result;
      for (std::size_t k = 0; k < r.step_images.size(); ++k)
        write_png((std::filesystem::path(o.draw) / fmt::format("step_{:02}.png", k)).string(), r.step_images[k], control.overwrite);
      if (!r.tray_scene.objects.empty())
        write_png((std::filesystem::path(o.draw) / "tray.png").string(), vision::render(r.tray_scene), control.overwrite);
    }
    using C = io::CsvWriter;
    io::CellLines lines(2);
    for (const auto& s : j.result.steps) {
      std::vector<std::string> c = {C::cell(j.scene), C::cell(j.seed), j.errors, C::cell(s.step), C::cell(s.object),
                                    s.name, executor::to_string(s.outcome), C::cell(s.placed),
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
  ExperimentRun result;
  result.cells = run_cells(plan, ctl);
  const CellRun& run = result.cells;
  std::string& out = result.summary;

  // Summary per error level, from the summary CSV (resumed tables included).
  const io::CsvTable sum = io::CsvTable::parse(io::TextFile::from_string(summary, run.csv[1]), {});
  out += fmt::format("{:<8}{:>8}{:>9}{:>9}{:>9}{:>10}{:>11}{:>8}\n", "errors", "tables", "objects", "moved", "density",
             "collisions", "regrasp", "valid");
  for (const std::string& level : o.errors) {
    long t = 0, objs = 0, moved = 0, coll = 0, regr = 0, valid = 0;
    double dens = 0;
    for (std::size_t r = 0; r < sum.size(); ++r) {
      if (cell_failed(sum, r)) continue;
      if (sum.text(r, "errors") != level) continue;
      ++t;
      objs += sum.integer(r, "objects", 0, 1000000);
      moved += sum.integer(r, "moved", 0, 1000000);
      coll += sum.integer(r, "collisions", 0, 1000000);
      regr += sum.integer(r, "regraspable", 0, 1000000);
      valid += sum.integer(r, "tray_valid", 0, 1);
      dens += sum.number(r, "density", 0, 1);
    }
    out += fmt::format("{:<8}{:>8}{:>9}{:>8.1f}%{:>8.1f}%{:>10}{:>10.1f}%{:>7}/{}\n", level, t, objs,
               100.0 * moved / std::max(objs, 1L), 100.0 * dens / std::max(t, 1L), coll, 100.0 * regr / std::max(moved, 1L),
               valid, t);
  }
  out += fmt::format("tables {}-{} of {} ({} resumed) in {:.1f} s -> {} and {}\n", run.first, run.end, run.total, run.resumed,
             run.seconds, o.out, summary);
  out += failure_note(run, summary, result.ok);
  return result;
}

// The [tidy] section of an experiment file.
TidyOptions read_sweep(std::type_identity<TidyOptions>, const SweepReader& in) {
  const TomlReader& r = in.r;
  const toml::table& root = in.root;
  TidyOptions tidy;
  const toml::table& t = r.table(root, "tidy");
  r.only_with_gripper(t, {"objects", "scenes", "errors", "seed", "tray", "regrasp", "timing", "jobs", "scene", "planner", "draw"},
                      "[tidy]");
  tidy.gripper = r.gripper(t);
  if (t.get("scene")) {
    tidy.scene = in.beside(r.str(t, "scene"));  // a table of the user's
  }
  tidy.objects = r.str(t, "objects", "10");
  r.at(t, "objects", [&] { return parse_ranges(tidy.objects, 1, 60); });
  tidy.scenes = static_cast<int>(r.integer(t, "scenes", 1, 1, 100000));
  tidy.seed = static_cast<std::uint64_t>(r.integer(t, "seed", 1, 0, INT64_MAX));
  tidy.jobs = static_cast<int>(r.integer(t, "jobs", 0, 0, 1024));
  tidy.errors = parse_name_list(r.list(t, "errors", "none"));
  tidy.tray = r.str(t, "tray", "380x280");
  r.at(t, "tray", [&] { return parse_tray(tidy.tray, "tray"); });
  tidy.regrasp = r.boolean(t, "regrasp", true);
  tidy.planner = r.planner(t);
  tidy.draw = r.str(t, "draw", "");  // a folder, relative to the working folder like 'output'
  tidy.timing = r.boolean(t, "timing", true);
  tidy.out = in.x.output;
  in.check_cells(&t, static_cast<std::size_t>(tidy.scenes) * tidy.errors.size());
  return tidy;
}

}  // namespace graspack::experiment
