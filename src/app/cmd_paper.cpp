// graspack paper: the main job. Regenerates the instance streams, runs the
// paper's experiment files (graspack/experiment/paper.hpp), writes
// SUMMARY.md beside their CSVs and, with matplotlib, the plots.
#include <fmt/format.h>

#include <chrono>
#include <filesystem>
#include <iostream>

#include "commands.hpp"
#include "graspack/runner/metadata.hpp"
#include "graspack/runner/options.hpp"
#include "graspack/experiment/paper.hpp"
#include "graspack/io/process.hpp"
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

int run_paper(PaperFlags& f, io::Overwrite overwrite) {
  PaperOptions& o = f.o;
  o.control.overwrite = overwrite;
  if (!f.only.empty()) o.only = parse_name_list(f.only);
  if (f.trials) o.trials = f.trials;
  if (f.tables) o.tables = f.tables;
  if (!f.problems.empty()) o.problems = f.problems;
  const auto t_start = std::chrono::steady_clock::now();
  const std::vector<PaperPart> parts = paper_parts(o);
  // Everything this run writes is checked before any work; the report is
  // derived from the results alone, so a resumed run rewrites it.
  io::check_outputs(paper_run_outputs(parts, o), overwrite);
  const io::Overwrite report = o.control.resume ? io::Overwrite::replace : overwrite;
  io::check_outputs(paper_report_outputs(o), report);
  write_paper_streams(o, overwrite);
  const int ran = run_paper_parts(parts, o, std::cerr);
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  const std::string md = write_paper_report(o, parts.size(), ran, secs, report);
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
