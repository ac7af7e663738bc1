// graspack paper: the main job. Regenerates the instance streams, runs the
// paper's experiment files (graspack/experiment/paper.hpp), writes
// SUMMARY.md beside their CSVs and, with matplotlib, the plots.
#include <fmt/format.h>
#include <tbb/task_arena.h>

#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "graspack/runner/metadata.hpp"
#include "graspack/runner/options.hpp"
#include "graspack/experiment/paper.hpp"
#include "graspack/io/process.hpp"
#include "graspack/instances/br_generator.hpp"
#include "graspack/instances/stream.hpp"
#include "graspack/io/atomic_file.hpp"

namespace graspack::app {
namespace {
namespace fs = std::filesystem;

struct PaperFlags {
  PaperOptions o;
  std::string only;
  int trials = 0, tables = 0;
  std::string problems;
};

fs::path stream_file(const PaperOptions& o, int c) {
  return fs::path(o.instances_dir) / "streams" / (instances::BrClass::name(c) + ".csv");
}

/// The instance streams; a resumed run keeps those an earlier start wrote
/// (they depend on nothing but the generator).
void write_streams(const PaperOptions& o, io::Overwrite overwrite) {
  using namespace instances;
  for (int c = 1; c <= 7; ++c) {
    const std::string label = BrClass::name(c);
    std::error_code ec;
    if (o.control.resume && fs::is_regular_file(stream_file(o, c), ec)) continue;
    io::AtomicFile out(stream_file(o, c).string(), overwrite);
    write_stream_csv_header(out.stream());
    for (int p = 1; p <= BrClass::kProblems; ++p)
      write_stream_csv_rows(out.stream(), make_stream(generate_br_problem(c, p), label, StreamOrder::shuffled, kDefaultStreamSeed));
    out.commit();
  }
}

int run_paper(PaperFlags& f, io::Overwrite overwrite) {
  PaperOptions& o = f.o;
  o.control.overwrite = overwrite;
  if (!f.only.empty()) o.only = parse_name_list(f.only);
  if (f.trials) o.trials = f.trials;
  if (f.tables) o.tables = f.tables;
  if (!f.problems.empty()) o.problems = f.problems;
  const auto t_start = std::chrono::steady_clock::now();
  const std::vector<PaperPart> parts = paper_parts(o);
  // Everything this run writes is checked before any work (with --resume:
  // what the finished parts and an earlier start wrote is kept, not rewritten).
  std::vector<io::OutputSpec> outputs;
  for (int c = 1; c <= 7; ++c) {
    std::error_code ec;
    if (!o.control.resume || !fs::is_regular_file(stream_file(o, c), ec)) outputs.push_back({"--instances", stream_file(o, c).string()});
  }
  for (const PaperPart& p : parts)
    if (!o.control.resume || !part_done(p))
      for (auto& spec : part_outputs(p)) outputs.push_back(std::move(spec));
  io::check_outputs(outputs, overwrite);
  // The report is derived from the results alone: a resumed run rewrites it.
  const io::Overwrite report = o.control.resume ? io::Overwrite::replace : overwrite;
  const fs::path dir(o.results_dir);
  std::vector<io::OutputSpec> report_files = {{"--results", (dir / "SUMMARY.md").string()},
                                              {"--results", (dir / "paper.meta.json").string()}};
  // The pictures plots/plot_paper.py draws (a test keeps this list and the script in step).
  for (const char* png : {"density_per_class.png", "density_vs_margin.png", "grasp_success.png", "timing.png",
                          "layout_figure3.png"})
    report_files.push_back({"--plots", (fs::path(o.plots_dir) / png).string()});
  io::check_outputs(report_files, report);

  write_streams(o, overwrite);
  const int ran = run_paper_parts(parts, o, std::cerr);
  const std::string reference = (fs::path(o.experiments_dir) / "reference.csv").string();
  std::string md = paper_summary(o.results_dir, reference);
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  md += fmt::format("\nWall time of this run: {:.0f} s on {} hardware threads{}.\n", secs, tbb::this_task_arena::max_concurrency(),
                    ran < static_cast<int>(parts.size())
                        ? fmt::format(" (resumed: {} of {} parts run, each part's own time is in its .meta.json)", ran, parts.size())
                        : std::string());
  io::OutputSet summary(report);
  summary.add((dir / "SUMMARY.md").string(), md);
  summary.add((dir / "paper.meta.json").string(),
              metadata_json("paper", o.experiments_dir, tbb::this_task_arena::max_concurrency(), secs));
  summary.commit();
  std::cout << md;
  // Plots, when matplotlib is there: Debian's python3-matplotlib is installed
  // for Debian's interpreter, not for a pyenv python3 first on PATH.
  const std::string py = fs::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
  // Absolute paths: a folder named like an option (-c...) stays a path.
  const std::string script = fs::absolute(fs::path(o.plots_dir) / "plot_paper.py").string();
  if (!o.only.empty()) return 0;  // the plots need every part
  if (fs::exists(script) && io::run_program({py, "-c", "import matplotlib"}, true) == 0) {
    if (const int rc = io::run_program({py, script, fs::absolute(o.results_dir).string(), fs::absolute(o.plots_dir).string()}); rc != 0) {
      std::cerr << fmt::format("graspack: error: {} failed (exit {}); the results are written, the plots are not\n",
                               script, rc);
      return 1;
    }
    std::cout << fmt::format("plots written to {}/\n", o.plots_dir);
  } else {
    std::cout << "matplotlib not found: no plots (apt-get install python3-matplotlib)\n";
  }
  return 0;
}

}  // namespace

Runner add_paper(CLI::App& app) {
  auto f = std::make_shared<PaperFlags>();
  app.description(
      "Run the paper's experiments (experiments/paper/*.toml, in name order) and print graspack's figures beside\n"
      "the paper's (experiments/paper/reference.csv): delivery density per class and objective (validated\n"
      "exactly), grasp success per object, computation time over 6,000 runs, the tidy-up. Writes\n"
      "results/paper/*.csv, SUMMARY.md and plots. About six minutes on two cores. Every part is journalled:\n"
      "after a kill, --resume skips the finished parts and continues the interrupted one. A quick look at one\n"
      "part: --only paper_grasp_success --trials 5 --results my_paper (seconds; no plots).\n"
      "Example:\n"
      "  graspack paper --force");
  PaperOptions& o = f->o;
  app.add_option("--experiments", o.experiments_dir, "Folder with the parts (*.toml) and reference.csv")->capture_default_str();
  app.add_option("--instances", o.instances_dir, "Folder that receives streams/BR1..BR7.csv")->capture_default_str();
  app.add_option("--results", o.results_dir, "Folder for the CSVs and SUMMARY.md")->capture_default_str();
  app.add_option("--plots", o.plots_dir, "Folder with plot_paper.py, receives the PNGs and drawings")->capture_default_str();
  app.add_option("--only", f->only, "Run only these parts (comma list of experiment names or file stems); no plots");
  app.add_option("--trials", f->trials, "Grasp trials per object in every grasp part (a quick look; default: the files')")
      ->check(CLI::Range(1, 100000));
  app.add_option("--tables", f->tables, "Tidy tables per error level (default: the files')")->check(CLI::Range(1, 10000));
  app.add_option("--problems", f->problems, "Problems per class in every pack part, e.g. 1-10 (default: the files')");
  add_run_control(app, o.control);
  return [f](const Context& ctx) { return run_paper(*f, ctx.overwrite); };
}

}  // namespace graspack::app
