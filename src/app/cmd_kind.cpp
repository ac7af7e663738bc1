// graspack grasp|tidy|model (and the flags of pack): an experiment kind as a
// command. Its flags are the kind's keys and its help the kind's own
// (graspack/experiment/definition.hpp), so every flag is an experiment key.
#include <fmt/format.h>

#include <variant>

#include "commands.hpp"
#include "graspack/experiment/definition.hpp"
#include "graspack/runner/cells.hpp"

namespace graspack::app {

int run_kind(const std::string& kind, const FlagValues& given, RunControl control, const Context& ctx) {
  const Experiment x = experiment_from_flags(kind, given);
  control.overwrite = ctx.overwrite;
  // A one-shot command: no experiment column, the run's identity from the sweep itself.
  const ExperimentRun run = std::visit([&](const auto& sweep) { return run_sweep(sweep, RunTarget{"", x.output, "", control}); }, x.sweep);
  fmt::print("{}", run.summary);
  return run.ok ? 0 : 1;
}

Runner add_kind(CLI::App& app, const KindInfo& kind) {
  app.description(std::string(kind.help));
  auto values = std::make_shared<FlagValues>();
  auto control = std::make_shared<RunControl>();
  add_key_options(app, kind.keys(), values);
  add_run_control(app, *control, false);
  return [values, control, name = std::string(kind.name)](const Context& ctx) { return run_kind(name, *values, *control, ctx); };
}

}  // namespace graspack::app
