#pragma once
// Experiments as independent cells: every experiment (a pack sweep, grasp
// trials, tidy tables) is a numbered list of cells, each producing CSV lines.
// run_cells executes one shard of that list in parallel (oneTBB), journals
// every finished cell so that a killed run resumes where it stopped, and
// writes the outputs in cell order, so the bytes do not depend on the thread
// count, the shard split or interruptions.
#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "graspack/io/atomic_file.hpp"
#include "graspack/io/csv.hpp"
#include "graspack/io/journal.hpp"

namespace graspack::runner {

/// The K-th (1-based) of N contiguous slices of an experiment's cells.
struct Shard {
  int k = 1, n = 1;
  [[nodiscard]] bool whole() const noexcept { return n == 1; }
};
/// "K/N" with 1 <= K <= N <= 100000; throws std::invalid_argument otherwise.
Shard parse_shard(const std::string& text);
/// Cells [first, end) of shard `s` out of `total`: sizes differ by at most one.
std::pair<std::size_t, std::size_t> shard_range(std::size_t total, Shard s);
/// "results/x.csv" -> "results/x.part-3-of-8.csv": the default output of a shard.
std::string shard_path(const std::string& path, Shard s);

/// How a run is executed (none of it changes the results).
struct RunControl {
  int jobs = 0;          ///< threads; 0: all cores
  Shard shard;           ///< which slice of the cells to run
  bool resume = false;   ///< continue from the journal of an interrupted run
  std::string config;    ///< the definition file, for the metadata sidecar
  io::Overwrite overwrite = io::Overwrite::refuse;  ///< may outputs (and a stale journal) be replaced
};

struct CellOutput {
  std::string role;    ///< "rows", "summary": how `graspack merge` names the merged file
  std::string path;
  std::string header;  ///< CSV header line, without newline
  /// The output with one row per cell: run_cells appends the cell_status
  /// (ok, failed) and error_message columns to its header and rows.
  bool per_cell = false;
};

struct CellPlan {
  std::string experiment;  ///< name, for the sidecar
  std::string identity;    ///< what is computed (a hash of the definition); guards resume and merge
  std::vector<CellOutput> outputs;
  std::size_t cells = 0;
  /// Computes one cell: its lines per output, in output order. Called from
  /// several threads at once, each cell exactly once per run.
  std::function<io::CellLines(std::size_t cell)> run;
  /// The lines of a cell whose run threw (its key columns, the rest empty),
  /// like OMPL's benchmark records a crashed run: the run goes on, the
  /// per-cell output says cell_status failed and the error_message.
  std::function<io::CellLines(std::size_t cell)> failed;
  /// Files the cells make besides their lines (drawings), queued here from
  /// any thread and written with the outputs: all of them or none.
  std::shared_ptr<io::OutputSet> files = std::make_shared<io::OutputSet>(io::Overwrite::refuse);
};

/// A failed cell's row: its key cells, then empty cells up to the header's
/// column count.
std::string failed_row(const std::string& header, std::vector<std::string> keys);

/// Cells per experiment: all results are held in memory until written.
inline constexpr std::size_t kMaxCells = 5'000'000;

struct CellRun {
  std::vector<std::string> csv;  ///< the text written to each output
  std::size_t total = 0, first = 0, end = 0, resumed = 0, ran = 0;
  std::size_t failed = 0;        ///< cells of this shard whose run threw (resumed ones included)
  std::string first_error;       ///< "cell N: message" of the first of them
  double seconds = 0;
  int threads = 1;
};

/// What a summary says about failed cells ("" when none), and `ok` false when any.
std::string failure_note(const CellRun& run, const std::string& out, bool& ok);

/// Where and how one experiment runs (none of it changes a row).
struct RunTarget {
  std::string experiment;  ///< its name: the CSV's leading column, or "" for a one-shot command (no such column)
  std::string out;         ///< the first output (a shard's path when sharded)
  std::string identity;    ///< what is computed, guarding resume and merge; "" derives it from the sweep
  RunControl control;
};

/// What an experiment run reports: the cells it ran and its summary table.
struct ExperimentRun {
  CellRun cells;
  std::string summary;
  bool ok = true;  ///< false when a check the experiment asked for failed (exit 1)
};

/// Runs the shard's cells (skipping those a resumed journal holds), writes
/// every output atomically plus OUT.meta.json with the shard's place, and
/// removes the journal. Throws io::InputError for more than kMaxCells. Refuses to replace existing outputs unless
/// control.overwrite says so, and to ignore a journal unless resuming or forced.
CellRun run_cells(const CellPlan& plan, const RunControl& control);

/// The journal beside an experiment's first output.
std::string journal_path(const std::string& first_output);

/// An output's name with a role suffix: ("r/x.csv", "summary") -> "r/x_summary.csv".
std::string role_path(const std::string& path, const std::string& role);

/// Joins shard CSVs (found through their sidecars) into what an unsharded run
/// writes: `out` for the first role, role_path(out, role) for the others.
/// Throws io::InputError naming the file when shards are missing, repeated,
/// of different experiments, or have different headers.
void merge_shards(const std::vector<std::string>& files, const std::string& out, io::Overwrite overwrite);

}  // namespace graspack::runner
