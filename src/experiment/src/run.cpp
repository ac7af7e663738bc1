// One entry point for every kind of experiment: the definition's sweep
// decides, by overload, which run_sweep computes its cells.
#include <variant>

#include "graspack/experiment/definition.hpp"

namespace graspack::experiment {
using namespace graspack::runner;  // the kinds run on the runner

ExperimentRun run_experiment(const Experiment& x, const std::string& out, const RunControl& control,
                             const std::string& identity) {
  const RunTarget target{x.name, out, identity, control};
  return std::visit([&](const auto& sweep) { return run_sweep(sweep, target); }, x.sweep);
}

}  // namespace graspack::experiment
