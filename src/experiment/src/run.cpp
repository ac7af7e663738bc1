// One entry point for every kind of experiment: the definition's sweep
// decides which runner computes its cells.
#include <fmt/format.h>

#include <sstream>
#include <variant>

#include "graspack/experiment/definition.hpp"
#include "graspack/io/csv.hpp"
#include "graspack/io/text.hpp"

namespace graspack::experiment {

ExperimentRun run_pack_experiment(const PackSweep& sweep, const std::string& experiment, const std::string& out,
                                  const RunControl& control, const std::string& identity) {
  ExperimentRun result;
  RunControl ctl = control;
  if (ctl.jobs == 0) ctl.jobs = sweep.jobs;  // the definition's thread count unless --jobs says otherwise
  result.cells = run_cells(pack_plan(sweep, experiment, out, identity), ctl);
  const CellRun& run = result.cells;
  const io::CsvTable csv = io::CsvTable::parse(io::TextFile::from_string(out, run.csv.front()), {});
  result.summary = fmt::format("{}: cells {}-{} of {} ({} resumed) in {:.1f} s on {} threads -> {}\n\n{}", experiment,
                               run.first, run.end, run.total, run.resumed, run.seconds, run.threads, out, density_table(csv));
  if (sweep.validate) {
    std::ostringstream report;
    result.ok = report_validation(csv, report);
    result.summary += report.str();
  }
  result.summary += failure_note(run, out, result.ok);
  return result;
}

ExperimentRun run_experiment(const Experiment& x, const std::string& out, const RunControl& control,
                             const std::string& identity) {
  struct Runner {
    const Experiment& x;
    const std::string& out;
    const RunControl& control;
    const std::string& identity;
    ExperimentRun operator()(const PackSweep& s) const { return run_pack_experiment(s, x.name, out, control, identity); }
    ExperimentRun operator()(GraspOptions g) const {
      g.out = out;
      return run_grasp_experiment(g, x.name, control, identity);
    }
    ExperimentRun operator()(TidyOptions t) const {
      t.out = out;
      return run_tidy_experiment(t, x.name, control, identity);
    }
  };
  return std::visit(Runner{x, out, control, identity}, x.sweep);
}

}  // namespace graspack::experiment
