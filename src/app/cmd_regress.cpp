// graspack regress: re-run the stored regression instances and compare with
// the expected outputs (graspack/experiment/regression.hpp). A change that
// alters a layout or a grasp fails until the expected file is updated on
// purpose with --update.
#include <fmt/format.h>

#include <chrono>
#include <filesystem>

#include "commands.hpp"
#include "graspack/runner/metadata.hpp"
#include "graspack/experiment/regression.hpp"
#include "graspack/io/atomic_file.hpp"
#include "graspack/io/error.hpp"

namespace graspack::app {
namespace {

struct RegressOptions {
  std::string dir = "instances/regression";
  std::string expected = "results/regression/expected.csv";
  bool update = false;
};

int run_regress(const RegressOptions& o, io::Overwrite overwrite) {
  if (o.update) io::check_outputs({{"--expected", o.expected}, {"--expected's sidecar", sidecar_for(o.expected)}}, overwrite);
  const auto t0 = std::chrono::steady_clock::now();
  const RegressionValues now = compute_regression(o.dir);
  const bool have = std::filesystem::exists(o.expected);
  const RegressionValues before = have ? read_regression(o.expected) : RegressionValues{};
  const std::vector<std::string> diffs = regression_differences(before, now);
  for (const auto& d : diffs) fmt::print("{}\n", d);
  if (o.update) {
    io::OutputSet outputs(overwrite);
    outputs.add(o.expected, regression_csv(now));
    add_sidecar(outputs, o.expected, "regress", std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    outputs.commit();
    fmt::print("{} values written to {} ({} changed)\n", now.size(), o.expected, diffs.size());
    return 0;
  }
  if (!have) throw io::InputError(o.expected, 0, "no expected results: create them with graspack regress --update");
  fmt::print("{} values checked: {} differ{}\n", now.size(), diffs.size(),
             diffs.empty() ? "" : " (if the change is intended: graspack regress --update --force)");
  return diffs.empty() ? 0 : 1;
}

}  // namespace

Runner add_regress(CLI::App& app) {
  auto o = std::make_shared<RegressOptions>();
  app.description(
      "Re-run the stored regression instances (21 Bischoff-Ratcliff streams x every algorithm x two margin\n"
      "settings, and the paper's objectives under every margin policy with a fixed and a free jaw axis; the camera\n"
      "scenes in scenes/) and compare placements, exact densities and grasp outcomes with the expected file.\n"
      "Exit 1 on any difference; --update rewrites the file and prints what changed.");
  app.add_option("--dir", o->dir, "Folder with streams.csv and scenes/*.json")->capture_default_str();
  app.add_option("--expected", o->expected, "Expected results CSV (kind,case,variant,quantity,value)")->capture_default_str();
  app.add_flag("--update", o->update,
               "Write the current results as the new expectation (with --force when the file exists)");
  return [o](const Context& ctx) { return run_regress(*o, ctx.overwrite); };
}

}  // namespace graspack::app
