// The tidy-up experiment: the mock executor, end to end, one cell per table.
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
namespace {

struct Job {
  int scene = 0;
  std::uint64_t seed = 0;
  std::string errors;
  std::string safety;  ///< the TidyOptions::safety level (empty: none given)
  double safety_mm = 0;
  std::string loop;    ///< the TidyOptions::loops level (empty: none given)
  std::string policy;  ///< the TidyOptions::policies level (empty: none given)
  std::string pick;    ///< the TidyOptions::pick_orders level (empty: none given)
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
    const bool step = n.rfind("step_", 0) == 0, look = n.rfind("look_", 0) == 0;
    const std::string ext = e.path().extension().string();
    if (n == "tray.png" || ((step || look) && ext == ".png") || (step && ext == ".json"))
      throw io::InputError(e.path().string(), 0, "--draw: pictures of an earlier run are here; pass --force to replace them");
  }
}

/// A row of each output: one per step, one per table.
struct StepRow {
  int scene = 0;
  std::uint64_t seed = 0;
  std::string errors, safety;
  double safety_mm = 0;
  std::string loop, policy, pick;
  executor::Step s;
};
struct TableRow {
  int scene = 0;
  std::uint64_t seed = 0;
  std::string errors, safety;
  double safety_mm = 0;
  std::string loop, policy, pick;
  executor::TidySummary m;
};

std::string mm3(double v) { return fmt::format("{:.3f}", v); }

/// The columns both files start with: scene, seed, errors and, when safety
/// margins are compared, safety and safety_mm; when tray loops are, loop;
/// when margin policies are, policy; when pick orders are, pick_order.
template <typename Row>
std::vector<Column<Row>> key_columns(bool by_safety, bool by_loop, bool by_policy, bool by_pick) {
  using C = io::CsvWriter;
  std::vector<Column<Row>> cols = {
      {"scene", [](const Row& r) { return C::cell(r.scene); }},
      {"seed", [](const Row& r) { return C::cell(r.seed); }},
      {"errors", [](const Row& r) { return r.errors; }, [](Row& r, std::string_view v) { r.errors = v; }},
  };
  if (by_safety) {
    cols.push_back({"safety", [](const Row& r) { return r.safety; }, [](Row& r, std::string_view v) { r.safety = v; }});
    cols.push_back({"safety_mm", [](const Row& r) { return mm3(r.safety_mm); },
                    [](Row& r, std::string_view v) { r.safety_mm = read_number(v); }});
  }
  if (by_loop) cols.push_back({"loop", [](const Row& r) { return r.loop; }, [](Row& r, std::string_view v) { r.loop = v; }});
  if (by_policy)
    cols.push_back({"policy", [](const Row& r) { return r.policy; }, [](Row& r, std::string_view v) { r.policy = v; }});
  if (by_pick)
    cols.push_back({"pick_order", [](const Row& r) { return r.pick; }, [](Row& r, std::string_view v) { r.pick = v; }});
  return cols;
}

/// K of an error-sized level (errors: 2, errors:K); nullopt for a fixed margin.
std::optional<double> error_level_k(const std::string& level) {
  if (level == "errors") return 2.0;
  if (level.rfind("errors:", 0) != 0) return std::nullopt;
  double k = 0;
  try {
    k = read_number(std::string_view(level).substr(7));
  } catch (const std::exception&) {
    throw std::invalid_argument(fmt::format("safety '{}': a margin in mm, errors or errors:K", level));
  }
  if (!(k > 0 && k <= 10)) throw std::invalid_argument(fmt::format("safety '{}': k must be in (0, 10]", level));
  return k;
}
}  // namespace

double tidy_safety_mm(const std::string& level, const executor::ExecutionErrors& e) {
  if (const auto k = error_level_k(level)) return executor::error_safety_mm(e, *k);
  double mm = 0;
  try {
    mm = read_number(level);
  } catch (const std::exception&) {
    throw std::invalid_argument(fmt::format("safety '{}': a margin in mm, errors or errors:K", level));
  }
  if (!(mm >= 0 && mm <= 100)) throw std::invalid_argument(fmt::format("safety '{}': a margin in 0..100 mm", level));
  return mm;
}

packing::MarginPolicy tidy_policy(const std::string& name) {
  if (const auto p = packing::parse_policy(name)) return *p;
  throw std::invalid_argument(fmt::format("policy '{}': expected paper, shared, jaws or jaws_outer", name));
}

double tidy_pick_clearance_mm(const std::string& level, const executor::ExecutionErrors& e, const packing::Gripper& g) {
  const auto k = error_level_k(level);
  return k ? executor::error_clearance_mm(e, *k, g.jaw_length_mm, g.jaw_clearance_mm) : 0;  // fixed: the gripper's own
}

namespace {

// The levels a sweep compares (each empty: not compared, one level "").
struct Levels {
  bool by_safety, by_loop, by_policy, by_pick, loop_columns;
  std::vector<std::string> margins, loops, policies, picks;
  explicit Levels(const TidyOptions& o)
      : by_safety(!o.safety.empty()), by_loop(!o.loops.empty()), by_policy(!o.policies.empty()),
        by_pick(!o.pick_orders.empty()), loop_columns(by_loop || !o.faults.empty()),
        margins(by_safety ? o.safety : std::vector<std::string>{""}),
        loops(by_loop ? o.loops : std::vector<std::string>{""}),
        policies(by_policy ? o.policies : std::vector<std::string>{""}),
        picks(by_pick ? o.pick_orders : std::vector<std::string>{""}) {}
};

// One job per table: error levels in the given order, seeds seed, seed+1, ...;
// with safety levels (loops, policies) each error level once per level, on the same tables.
std::vector<Job> tidy_jobs(const TidyOptions& o, const Levels& lv) {
  const auto r = parse_ranges(o.objects, 1, 60, "--objects");
  const int lo = r.front(), hi = r.back();
  for (const std::string& loop : lv.loops)
    if (!loop.empty()) (void)executor::tray_loop_named(loop);
  for (const std::string& policy : lv.policies)
    if (!policy.empty()) (void)tidy_policy(policy);
  for (const std::string& pick : lv.picks)
    if (!pick.empty()) (void)executor::pick_order_named(pick);
  std::vector<Job> jobs;
  for (const std::string& level : o.errors) {
    const executor::ExecutionErrors errors = executor::ExecutionErrors::level(level);  // validates the name
    for (const std::string& margin : lv.margins)
      for (const std::string& loop : lv.loops)
        for (const std::string& policy : lv.policies)
          for (const std::string& pick : lv.picks)
          for (int k = 0; k < o.scenes; ++k) {
            Job j;
            // The table's number, the same under every level, so that a
            // comparison across levels pairs the rows of one table by default.
            j.scene = k;
            j.seed = o.seed + static_cast<std::uint64_t>(k);
            j.errors = level, j.safety = margin, j.loop = loop, j.policy = policy, j.pick = pick;
            j.safety_mm = lv.by_safety ? tidy_safety_mm(margin, errors) : executor::TidyParams{}.packing.margins.safety_mm;
            core::SplitMix64 rng(core::mix_seed(j.seed, 0x0b1ec7));
            j.objects = lo + static_cast<int>(rng.below(static_cast<std::uint64_t>(hi - lo + 1)));
            jobs.push_back(j);
          }
  }
  return jobs;
}

// Steps: one row each.
Schema<StepRow> step_schema(const Levels& lv, bool timing) {
  using C = io::CsvWriter;
  std::vector<Column<StepRow>> cols = key_columns<StepRow>(lv.by_safety, lv.by_loop, lv.by_policy, lv.by_pick);
  const std::vector<Column<StepRow>> rest = {
      {"step", [](const StepRow& r) { return C::cell(r.s.step); }},
      {"object", [](const StepRow& r) { return C::cell(r.s.object); }},
      {"name", [](const StepRow& r) { return r.s.name; }},
      {"grasp_outcome", [](const StepRow& r) { return executor::to_string(r.s.outcome); }},
      {"placed", [](const StepRow& r) { return C::cell(r.s.placed); }},
      {"x_mm", [](const StepRow& r) { return r.s.placed ? mm3(r.s.x_mm) : ""; }},
      {"y_mm", [](const StepRow& r) { return r.s.placed ? mm3(r.s.y_mm) : ""; }},
      {"yaw_deg", [](const StepRow& r) { return r.s.placed ? mm3(r.s.yaw_deg) : ""; }},
      {"pos_err_mm", [](const StepRow& r) { return r.s.placed ? mm3(r.s.pos_err_mm) : ""; }},
      {"collision", [](const StepRow& r) { return C::cell(r.s.collision); }},
      {"regraspable", [](const StepRow& r) { return C::cell(r.s.regraspable); }},
      {"stored", [](const StepRow& r) { return C::cell(r.s.stored); }},
      {"plan_ms", [timing](const StepRow& r) { return timing ? mm3(r.s.plan_ms) : ""; }},
  };
  cols.insert(cols.end(), rest.begin(), rest.end());
  if (lv.loop_columns) {
    const std::vector<Column<StepRow>> loop = {
        {"action", [](const StepRow& r) { return r.s.action; }},
        {"round", [](const StepRow& r) { return C::cell(r.s.round); }},
        {"fault", [](const StepRow& r) { return r.s.fault; }},
        {"issues", [](const StepRow& r) { return C::cell(r.s.issues); }},
        {"seen", [](const StepRow& r) { return no_commas(r.s.seen); }},
        {"observe_ms", [timing](const StepRow& r) { return timing ? mm3(r.s.observe_ms) : ""; }},
    };
    cols.insert(cols.end(), loop.begin(), loop.end());
  }
  return Schema<StepRow>(std::move(cols));
}

// Tables: one summary row each, read back by the summary.
Schema<TableRow> table_schema(const Levels& lv) {
  using C = io::CsvWriter;
  std::vector<Column<TableRow>> cols = key_columns<TableRow>(lv.by_safety, lv.by_loop, lv.by_policy, lv.by_pick);
  const auto count = [](int executor::TidySummary::*field, const char* name) {
    return Column<TableRow>{name, [field](const TableRow& r) { return C::cell(r.m.*field); },
                            [field](TableRow& r, std::string_view v) { r.m.*field = static_cast<int>(read_integer(v)); }};
  };
  const std::vector<Column<TableRow>> rest = {
      count(&executor::TidySummary::objects, "objects"),
      count(&executor::TidySummary::moved, "moved"),
      {"left_behind", [](const TableRow& r) { return C::cell(r.m.left_behind); }},
      {"density", [](const TableRow& r) { return fmt::format("{:.6f}", r.m.density); },
       [](TableRow& r, std::string_view v) { r.m.density = read_number(v); }},
      count(&executor::TidySummary::collisions, "collisions"),
      count(&executor::TidySummary::regraspable, "regraspable"),
      {"regraspable_fraction",
       [](const TableRow& r) { return fmt::format("{:.4f}", r.m.moved ? static_cast<double>(r.m.regraspable) / r.m.moved : 0.0); }},
      {"tray_valid", [](const TableRow& r) { return C::cell(r.m.tray_valid); },
       [](TableRow& r, std::string_view v) { r.m.tray_valid = v == "1"; }},
      {"steps", [](const TableRow& r) { return C::cell(r.m.steps); }},
      {"first_violation", [](const TableRow& r) { return no_commas(r.m.first_violation); }},
  };
  cols.insert(cols.end(), rest.begin(), rest.end());
  if (lv.loop_columns) {
    cols.push_back(count(&executor::TidySummary::corrections, "corrections"));
    cols.push_back(count(&executor::TidySummary::set_aside, "set_aside"));
    cols.push_back(count(&executor::TidySummary::faults, "faults"));
    cols.push_back(count(&executor::TidySummary::faults_seen, "faults_seen"));
    cols.push_back(count(&executor::TidySummary::issues_left, "issues_left"));
    cols.push_back({"invalid_unreported", [](const TableRow& r) { return C::cell(r.m.invalid_unreported); },
                    [](TableRow& r, std::string_view v) { r.m.invalid_unreported = v == "1"; }});
  }
  return Schema<TableRow>(std::move(cols));
}

std::string tidy_identity(const TidyOptions& o, const Levels& lv) {
  return fmt::format("tidy:{}:{}:{}:{}:{}:{}:{}:{}:{}", o.scene, o.objects, o.scenes, o.seed, o.errors_list, o.tray, o.regrasp,
                     o.timing, gripper_key(o.gripper)) +
         (o.planner == "hough" ? "" : ":" + o.planner) +
         (lv.by_safety ? ":safety=" + fmt::format("{}", fmt::join(o.safety, "|")) : "") +
         (lv.by_loop ? ":loop=" + fmt::format("{}", fmt::join(o.loops, "|")) : "") +
         (lv.by_policy ? ":policy=" + fmt::format("{}", fmt::join(o.policies, "|")) : "") +
         (lv.by_pick ? ":pick=" + fmt::format("{}", fmt::join(o.pick_orders, "|")) : "") +
         (o.faults.empty() ? "" : ":faults=" + o.faults);
}

executor::TidyParams tidy_params(const TidyOptions& o, const Job& j, std::pair<std::int64_t, std::int64_t> tray,
                                 const executor::Faults& faults) {
  executor::TidyParams p;
  p.tray_w_mm = static_cast<double>(tray.first) / 1000;
  p.tray_h_mm = static_cast<double>(tray.second) / 1000;
  p.errors = executor::ExecutionErrors::level(j.errors);
  p.gripper = o.gripper;
  p.packing.margins.jaw_mm = o.gripper.jaw_thickness_mm;
  p.packing.margins.clearance_mm = o.gripper.jaw_clearance_mm;
  p.packing.margins.safety_mm = j.safety_mm;
  p.pick_clearance_mm = tidy_pick_clearance_mm(j.safety, p.errors, o.gripper);
  p.regrasp_check = o.regrasp;
  if (!j.loop.empty()) p.loop = executor::tray_loop_named(j.loop);
  if (!j.policy.empty()) p.packing.margins.policy = tidy_policy(j.policy);
  if (!j.pick.empty()) p.pick_order = executor::pick_order_named(j.pick);
  p.packing.margins.jaw_length_mm = o.gripper.jaw_length_mm;  // the zones' length under jaws and jaws_outer
  p.faults = faults;
  p.planner = o.planner;
  return p;
}

// The first table's pictures: each step's image and scene, the loop's tray images, the final tray.
void draw_table(io::OutputSet& drawings, const std::string& dir, const executor::TidyResult& r) {
  for (const auto& shot : r.step_images) {
    const std::filesystem::path base = std::filesystem::path(dir) / fmt::format("step_{:02}", shot.step);
    drawings.add(base.string() + ".png", vision::encode_png(shot.image));
    drawings.add(base.string() + ".json", shot.scene_json);
  }
  for (const auto& [name, image] : r.tray_images)
    drawings.add((std::filesystem::path(dir) / fmt::format("look_{}.png", name)).string(), vision::encode_png(image));
  if (!r.tray_scene.objects.empty())
    drawings.add((std::filesystem::path(dir) / "tray.png").string(), vision::encode_png(vision::render(r.tray_scene)));
}

// Per error level (and level compared), from the tables' rows (resumed tables included).
std::string tidy_summary(const std::vector<TableRow>& rows, const TidyOptions& o, const Levels& lv) {
  std::string out = fmt::format("{:<8}{}{}{}{}{:>8}{:>9}{:>9}{:>9}{:>10}{:>11}{:>8}{}\n", "errors",
                                lv.by_safety ? fmt::format("{:>10}{:>11}", "safety", "safety_mm") : "",
                                lv.by_loop ? fmt::format("{:>9}", "loop") : "", lv.by_policy ? fmt::format("{:>11}", "policy") : "",
                                lv.by_pick ? fmt::format("{:>11}", "pick_order") : "",
                                "tables", "objects", "moved", "density", "collisions", "regrasp", "valid",
                                lv.loop_columns ? fmt::format("{:>13}{:>10}{:>8}{:>12}", "corrections", "set_aside", "faults",
                                                              "unreported")
                                                : "");
  for (const std::string& level : o.errors)
    for (const std::string& margin : lv.margins)
      for (const std::string& loop : lv.loops)
        for (const std::string& policy : lv.policies)
        for (const std::string& pick : lv.picks) {
          long t = 0, objs = 0, moved = 0, coll = 0, regr = 0, valid = 0, corr = 0, aside = 0, flt = 0, flt_seen = 0, unrep = 0;
          double dens = 0, mm = 0;
          for (const TableRow& r : rows) {
            if (r.errors != level || r.safety != margin || r.loop != loop || r.policy != policy || r.pick != pick) continue;
            mm = r.safety_mm;
            ++t, objs += r.m.objects, moved += r.m.moved, coll += r.m.collisions, regr += r.m.regraspable;
            valid += r.m.tray_valid, dens += r.m.density, corr += r.m.corrections, aside += r.m.set_aside;
            flt += r.m.faults, flt_seen += r.m.faults_seen, unrep += r.m.invalid_unreported;
          }
          out += fmt::format("{:<8}{}{}{}{}{:>8}{:>9}{:>8.1f}%{:>8.1f}%{:>10}{:>10.1f}%{:>7}/{}{}\n", level,
                             lv.by_safety ? fmt::format("{:>10}{:>11.1f}", margin, mm) : "",
                             lv.by_loop ? fmt::format("{:>9}", loop) : "", lv.by_policy ? fmt::format("{:>11}", policy) : "",
                             lv.by_pick ? fmt::format("{:>11}", pick) : "", t,
                             objs, 100.0 * moved / std::max(objs, 1L), 100.0 * dens / std::max(t, 1L), coll,
                             100.0 * regr / std::max(moved, 1L), valid, t,
                             lv.loop_columns ? fmt::format("{:>13}{:>10}{:>8}{:>12}", corr, aside, fmt::format("{}/{}", flt_seen, flt), unrep)
                                             : "");
        }
  return out;
}

}  // namespace

ExperimentRun run_sweep(const TidyOptions& sweep, const RunTarget& target) {
  TidyOptions o = sweep;
  o.out = target.out;
  const std::string& experiment = target.experiment;
  const RunControl& control = target.control;
  const std::string summary = o.summary.empty() ? role_path(o.out, "summary") : o.summary;
  io::check_outputs({{"--out", o.out}, {"--out's sidecar", sidecar_for(o.out)}, {"--summary", summary}}, control.overwrite);
  check_draw_folder(o.draw, control.overwrite);
  check_gripper(o.gripper, "--");
  const auto tray = parse_tray(o.tray);
  const Levels lv(o);
  const executor::Faults faults = executor::Faults::parse(o.faults);  // validates the form
  std::vector<Job> jobs = tidy_jobs(o, lv);
  const vision::Scene given = o.scene.empty() ? vision::Scene{} : vision::parse_scene(o.scene);
  const Schema<StepRow> steps = step_schema(lv, o.timing);
  const Schema<TableRow> tables = table_schema(lv);
  const std::string h1 = steps.header(experiment), h2 = tables.header(experiment);
  CellPlan plan;
  plan.experiment = experiment.empty() ? "tidy" : experiment;
  plan.identity = !target.identity.empty() ? target.identity : tidy_identity(o, lv);
  plan.outputs = {{"rows", o.out, h1}, {"summary", summary, h2, true}};
  plan.failed = [&, h2](std::size_t i) {  // no steps; the table's summary row says why
    const Job& j = jobs[i];
    std::vector<std::string> keys = {io::CsvWriter::cell(j.scene), io::CsvWriter::cell(j.seed), j.errors};
    if (lv.by_safety) keys.insert(keys.end(), {j.safety, mm3(j.safety_mm)});
    if (lv.by_loop) keys.push_back(j.loop);
    if (lv.by_policy) keys.push_back(j.policy);
    if (lv.by_pick) keys.push_back(j.pick);
    if (!experiment.empty()) keys.insert(keys.begin(), experiment);
    return io::CellLines{{}, {failed_row(h2, std::move(keys))}};
  };
  plan.cells = jobs.size();
  plan.run = [&](std::size_t i) {
    Job j = jobs[i];
    const vision::Scene table = o.scene.empty() ? executor::random_table(j.objects, j.seed) : given;
    if (!o.scene.empty()) j.objects = static_cast<int>(table.objects.size());
    const bool drawn = !o.draw.empty() && i == 0;
    j.result = executor::tidy(table, tidy_params(o, j, tray, faults), j.seed, drawn);
    if (drawn) draw_table(*plan.files, o.draw, j.result);
    io::CellLines lines(2);
    for (const auto& step : j.result.steps)
      lines[0].push_back(steps.line(StepRow{j.scene, j.seed, j.errors, j.safety, j.safety_mm, j.loop, j.policy, j.pick, step}, experiment));
    lines[1].push_back(
        tables.line(TableRow{j.scene, j.seed, j.errors, j.safety, j.safety_mm, j.loop, j.policy, j.pick, j.result.summary}, experiment));
    return lines;
  };
  RunControl ctl = control;
  if (ctl.jobs == 0) ctl.jobs = o.jobs;
  ExperimentRun result;
  result.cells = run_cells(plan, ctl);
  const CellRun& run = result.cells;
  result.summary = tidy_summary(tables.read(run.csv[1], summary), o, lv);
  result.summary += fmt::format("tables {}-{} of {} ({} resumed) in {:.1f} s -> {} and {}\n", run.first, run.end, run.total, run.resumed,
                                run.seconds, o.out, summary);
  result.summary += failure_note(run, summary, result.ok);
  return result;
}


}  // namespace graspack::experiment
