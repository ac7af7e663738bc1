#pragma once
// `graspack paper`: the paper's results as a list of experiment files
// (experiments/paper/*.toml, run in name order by the same journalled runner
// as `graspack run`), then a report that sets graspack's figures beside the
// paper's, whose numbers live in one table (experiments/paper/reference.csv).
// Each part can be run alone (`graspack run experiments/paper/4_grasp_success.toml`
// or `graspack paper --only paper_grasp_success`); `--resume` skips finished
// parts and continues an interrupted one from its journal.
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "graspack/runner/cells.hpp"
#include "graspack/experiment/definition.hpp"
#include "graspack/io/atomic_file.hpp"

namespace graspack::experiment {

struct PaperOptions {
  std::string experiments_dir = "experiments/paper";  ///< the parts (*.toml) and reference.csv
  std::string instances_dir = "instances";            ///< receives streams/BR1..BR7.csv
  std::string results_dir = "results/paper";          ///< every part's outputs go here (their file names kept)
  std::string plots_dir = "plots";                    ///< plot_paper.py; drawings and PNGs go here
  std::vector<std::string> only;                      ///< part names (experiment name or file stem); empty: all
  /// Smaller runs for a quick look (each changes what is computed): grasp
  /// trials per object, tidy tables per error level, pack problems per class.
  std::optional<int> trials, tables;
  std::optional<std::string> problems;
  runner::RunControl control;
};

/// One part as it will run: its definition with outputs moved into the results folder.
struct PaperPart {
  std::string file;
  Experiment experiment;
  std::string out;
  std::string identity;
};

/// The parts of the paper in order, read, overridden and checked; throws
/// io::InputError naming the file on a bad definition.
std::vector<PaperPart> paper_parts(const PaperOptions& o);

/// What each part writes (for checking before any work).
std::vector<io::OutputSpec> part_outputs(const PaperPart& part);

/// Whether a part's outputs are complete: its sidecar records this identity
/// for a whole (unsharded) run and every output it lists exists.
bool part_done(const PaperPart& part);

/// What a run writes before its report, checked before any work: the
/// instance streams and every part's outputs (with --resume, the streams and
/// the finished parts an earlier start wrote are kept, so not listed).
std::vector<io::OutputSpec> paper_run_outputs(const std::vector<PaperPart>& parts, const PaperOptions& o);
/// The report's files: SUMMARY.md, paper.meta.json and the plots
/// plots/plot_paper.py draws.
std::vector<io::OutputSpec> paper_report_outputs(const PaperOptions& o);
/// The instance streams BR1..BR7 (every problem, the default stream seed);
/// with --resume those an earlier start wrote are kept (they depend on
/// nothing but the generator).
void write_paper_streams(const PaperOptions& o, io::Overwrite overwrite);

/// Runs the parts (skipping finished ones with --resume) and prints progress
/// to `log`; returns how many ran.
int run_paper_parts(const std::vector<PaperPart>& parts, const PaperOptions& o, std::ostream& log);

/// The SUMMARY.md text from whatever results the folder holds, the paper's
/// numbers from `reference_csv`.
std::string paper_summary(const std::string& results_dir, const std::string& reference_csv);
/// Writes SUMMARY.md (the summary and this run's wall time: `parts` parts,
/// `ran` of them run now) and paper.meta.json together; returns the summary.
std::string write_paper_report(const PaperOptions& o, std::size_t parts, int ran, double seconds, io::Overwrite overwrite);

}  // namespace graspack::experiment
