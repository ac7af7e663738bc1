// graspack: one command, one subcommand per job. Errors in the input are
// reported as one line on stderr ("graspack: error: FILE:LINE: ...") with
// exit code 2; a failed internal check exits 1.
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <iostream>
#include <map>
#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include "graspack/experiment/buildinfo.hpp"
#include "commands.hpp"
#include "graspack/experiment/metadata.hpp"
#include "graspack/experiment/definition.hpp"
#include "graspack/io/atomic_file.hpp"
#include "graspack/io/error.hpp"

int main(int argc, char** argv) {
  using namespace graspack;
#if defined(__GLIBC__)
  // Every trial renders and models multi-megabyte images. glibc would map
  // and unmap each such buffer (and trim the main heap) per trial, and the
  // page faults cost a sixth of a one-thread grasp run; keep them instead.
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
#endif
  CLI::App app{
      "graspack: offline reproduction of Baumgartl & Henrich, \"Fast Vision-based Grasp and Delivery\n"
      "Planning for unknown Objects\": Bischoff-Ratcliff instances, online delivery planning,\n"
      "exact validation. Lengths are millimetres, angles radians unless a flag says otherwise.",
      "graspack"};
  app.require_subcommand(0, 1);
  app.set_version_flag("--version", app::version_text());
  std::map<CLI::App*, app::Runner> runners;
  auto reg = [&](const char* name, const char* help, app::Runner (*add)(CLI::App&)) {
    CLI::App* sub = app.add_subcommand(name, help);
    runners[sub] = add(*sub);
  };
  reg("generate", "Generate Bischoff-Ratcliff instances or item streams, or convert a thpack file", app::add_generate);
  reg("pack", "Pack item streams online into the tray (paper's objectives and baselines)", app::add_pack);
  reg("validate", "Check saved layouts exactly (CGAL): containment, overlaps, jaw zones, free regions", app::add_validate);
  reg("render", "Render a synthetic camera scene and write its ground truth", app::add_render);
  reg("model", "Measure the object modeller's accuracy on rendered scenes", app::add_model);
  reg("grasp", "Plan grasps on rendered scenes and check them against ground truth", app::add_grasp);
  reg("tidy", "Tidy a table into a tray end to end with the mock executor", app::add_tidy);
  reg("regress", "Compare the stored regression instances with their expected results", app::add_regress);
  reg("run", "Run one experiment defined in a TOML file under experiments/", app::add_run);
  reg("merge", "Join the shard CSVs of one experiment into the CSV of an unsharded run", app::add_merge);
  reg("compare", "Paired statistics of one factor's levels in a results CSV (CI, Wilcoxon, Holm, wins/ties/losses)",
      app::add_compare);
  reg("paper", "Run the paper's experiments (experiments/paper/*.toml) and print graspack beside the paper", app::add_paper);

  // Outputs are never replaced unless asked: every command takes --force.
  bool force = false;
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; }))
    sub->add_flag("--force", force, "Overwrite existing output files (default: refuse and leave them intact)");
  // Help and version must arrive too: `graspack --help > /dev/full` fails.
  const auto printed = [](int rc) {
    if (io::flush_stdout()) return rc;
    std::cerr << "graspack: error: standard output: write failed (disk full or closed pipe?)\n";
    return 2;
  };
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return printed(app.exit(e));
  } catch (const CLI::CallForAllHelp& e) {
    return printed(app.exit(e));
  } catch (const CLI::CallForVersion& e) {
    return printed(app.exit(e));
  } catch (const CLI::ParseError& e) {
    std::cerr << "graspack: error: " << app::one_line(e.what()) << " (see --help)\n";
    return 2;
  }
  if (app.get_subcommands().empty()) {
    std::cout << app.help();
    return printed(0);
  }
  app::set_command_line(std::vector<std::string>(argv, argv + argc));
  try {
    const int rc = runners.at(app.get_subcommands().front())(app::Context{io::overwrite_if(force)});
    // What a command printed must have arrived: `graspack pack > /dev/full` fails.
    if (!io::flush_stdout()) {
      std::cerr << "graspack: error: standard output: write failed (disk full or closed pipe?)\n";
      return 2;
    }
    return rc;
  } catch (const io::InputError& e) {
    std::cerr << "graspack: error: " << app::one_line(e.what()) << "\n";
    return 2;
  } catch (const std::invalid_argument& e) {
    std::cerr << "graspack: error: " << app::one_line(e.what()) << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "graspack: internal error: " << app::one_line(e.what()) << "\n";
    return 1;
  }
}
