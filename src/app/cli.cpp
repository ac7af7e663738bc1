// graspack: one command, one subcommand per job. Errors in the input are
// reported as one line on stderr ("graspack: error: FILE:LINE: ...") with
// exit code 2; a failed internal check exits 1.
#include "graspack/app/cli.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <iostream>
#include <functional>
#include <map>
#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include "commands.hpp"
#include "graspack/runner/buildinfo.hpp"
#include "graspack/experiment/definition.hpp"
#include "graspack/runner/metadata.hpp"
#include "graspack/runner/plugins.hpp"
#include "graspack/io/atomic_file.hpp"
#include "graspack/io/error.hpp"

namespace graspack::app {
namespace {

struct Commands {
  std::map<CLI::App*, Runner> runners;
  bool force = false;
  std::vector<std::string> plugins;  // --plugin, loaded before the app is built
};

void add_commands(CLI::App& app, Commands& c) {
  auto reg = [&](std::string_view name, std::string_view help, const std::function<Runner(CLI::App&)>& add) {
    CLI::App* sub = app.add_subcommand(std::string(name));
    c.runners[sub] = add(*sub);
    // The command's own text (what a run does, examples) after its options;
    // graspack --help lists the commands by their one line.
    sub->footer("\n" + sub->get_description());
    sub->description(std::string(help));
  };
  reg("generate", "Generate Bischoff-Ratcliff instances or item streams, or convert a thpack file", add_generate);
  // The experiment kinds, from their registry; pack has a one-shot runner of
  // its own (the CSV may go to standard output, with trace, regions and SVG).
  for (const KindInfo& kind : experiment_kind_infos())
    reg(kind.name, kind.summary, [&](CLI::App& sub) { return kind.name == "pack" ? add_pack(sub) : add_kind(sub, kind); });
  reg("validate", "Check saved layouts exactly (CGAL): containment, overlaps, jaw zones, free regions", add_validate);
  reg("render", "Render a synthetic camera scene and write its ground truth", add_render);
  reg("calibrate", "Calibrate the camera from chessboard photos: the camera JSON that --camera reads", add_calibrate);
  reg("regress", "Compare the stored regression instances with their expected results", add_regress);
  reg("run", "Run one experiment defined in a TOML file under experiments/", add_run);
  reg("merge", "Join the shard CSVs of one experiment into the CSV of an unsharded run", add_merge);
  reg("compare", "Paired statistics of one factor's levels in a results CSV (CI, Wilcoxon, Holm, wins/ties/losses)",
      add_compare);
  reg("paper", "Run the paper's experiments (experiments/paper/*.toml) and print graspack beside the paper", add_paper);
  reg("list", "List the registered algorithms, objectives, grasp planners and experiment kinds", add_list);
  // Outputs are never replaced unless asked: every command takes --force.
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; }))
    sub->add_flag("--force", c.force, "Overwrite existing output files (default: refuse and leave them intact)");
  app.add_option("--plugin", c.plugins,
                 "Load a shared library of one's own algorithms before the subcommand (built against this graspack; "
                 "graspack/plugin/plugin.hpp); may be given several times, before the subcommand");
}

// --plugin before the subcommand is loaded before the command line is
// built, so that help texts and flag checks know what it registers.
void load_plugins(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    const std::string_view a(argv[i]);
    if (a == "--plugin" && i + 1 < argc) {
      runner::load_plugin(argv[++i]);
    } else if (a.starts_with("--plugin=")) {
      runner::load_plugin(std::string(a.substr(9)));
    } else if (!a.starts_with("-")) {
      return;  // the subcommand
    }
  }
}

// Help and version must arrive too: `graspack --help > /dev/full` fails.
int printed(int rc) {
  if (io::flush_stdout()) return rc;
  std::cerr << "graspack: error: standard output: write failed (disk full or closed pipe?)\n";
  return 2;
}

// One line and exit 2 for what the user can fix, 1 for a failed internal check.
template <typename F>
int reporting_errors(F run) {
  try {
    return run();
  } catch (const io::InputError& e) {
    std::cerr << "graspack: error: " << io::one_line(e.what()) << "\n";
    return 2;
  } catch (const std::invalid_argument& e) {
    std::cerr << "graspack: error: " << io::one_line(e.what()) << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "graspack: internal error: " << io::one_line(e.what()) << "\n";
    return 1;
  }
}

int parse_and_run(int argc, char** argv) {
  CLI::App app{
      "graspack: offline reproduction of Baumgartl & Henrich, \"Fast Vision-based Grasp and Delivery\n"
      "Planning for unknown Objects\": Bischoff-Ratcliff instances, online delivery planning,\n"
      "exact validation. Lengths are millimetres, angles radians unless a flag says otherwise.",
      "graspack"};
  app.require_subcommand(0, 1);
  app.set_version_flag("--version", version_text());
  Commands commands;
  add_commands(app, commands);
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {  // --help, --help-all, --version
    return printed(app.exit(e));
  } catch (const CLI::ParseError& e) {
    std::cerr << "graspack: error: " << io::one_line(e.what()) << " (see --help)\n";
    return 2;
  }
  if (app.get_subcommands().empty()) {
    std::cout << app.help();
    return printed(0);
  }
  set_command_line(std::vector<std::string>(argv, argv + argc));
  const int rc = commands.runners.at(app.get_subcommands().front())(Context{io::overwrite_if(commands.force)});
  // What a command printed must have arrived: `graspack pack > /dev/full` fails.
  if (!io::flush_stdout()) throw io::InputError("standard output", 0, "write failed (disk full or closed pipe?)");
  return rc;
}

}  // namespace

int run_cli(int argc, char** argv) {
#if defined(__GLIBC__)
  // Every trial renders and models multi-megabyte images. glibc would map
  // and unmap each such buffer (and trim the main heap) per trial, and the
  // page faults cost a sixth of a one-thread grasp run; keep them instead.
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
#endif
  return reporting_errors([&] {
    load_plugins(argc, argv);
    return parse_and_run(argc, argv);
  });
}

}  // namespace graspack::app
