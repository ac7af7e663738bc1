#pragma once
// A pack sweep: streams x margin settings x policies x algorithms x split rules, each
// cell packed independently (in parallel with oneTBB) and reported in a
// fixed order, so the CSV does not depend on the thread count.
#include <optional>
#include <ostream>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "graspack/runner/cells.hpp"
#include "graspack/runner/keys.hpp"
#include "graspack/runner/schema.hpp"
#include "graspack/instances/stream.hpp"
#include "graspack/io/csv.hpp"
#include "graspack/packing/knapsack_bound.hpp"
#include "graspack/packing/lookahead.hpp"
#include "graspack/packing/online_packer.hpp"

namespace graspack::experiment {

struct PackSweep {
  static constexpr std::string_view kind = "pack";  ///< the experiment file's kind and section
  static constexpr std::string_view about = "Pack item streams online into the tray: density, the offline references and bounds";
  std::vector<instances::ItemStream> streams;
  std::vector<packing::Algorithm> algorithms;
  std::vector<packing::SplitRule> splits = {packing::SplitRule::maximal};
  std::vector<packing::Margins> margins = {packing::Margins::none()};
  /// Each margin setting under each policy and jaw-axis rule. Combinations
  /// that cannot differ (no margins but a policy other than paper) and those
  /// an algorithm does not support (the baselines take `paper` with a fixed
  /// jaw axis only; the policies need the maximal split rule) are left out.
  std::vector<packing::MarginPolicy> policies = {packing::MarginPolicy::paper};
  std::vector<bool> free_jaw_axis = {false};
  /// Each online cell once per tie seed (PackParameters::tie_seed; 0: list
  /// order). With more than one, the summary adds the tie-sensitivity table.
  std::vector<std::uint64_t> tie_seeds = {0};
  /// Each online cell once per window K and rule (packing/lookahead.hpp;
  /// K = 1 is the online planner). Beyond {1} x {greedy} the rows gain the
  /// columns lookahead and lookahead_rule, and K > 1 needs the paper's objectives.
  std::vector<std::size_t> lookaheads = {1};
  std::vector<packing::LookaheadRule> lookahead_rules = {packing::LookaheadRule::greedy};
  [[nodiscard]] bool lookahead_columns() const noexcept {
    return lookaheads != std::vector<std::size_t>{1} || lookahead_rules != std::vector{packing::LookaheadRule::greedy};
  }
  /// Objects already in the tray before every stream (graspack pack --tray-state):
  /// taken by every online algorithm; the reference rows ignore them.
  std::vector<packing::TrayItem> tray_state;
  std::string tray_state_file;  ///< where they came from, for messages
  std::vector<long> tray_state_lines;
  std::pair<packing::Length, packing::Length> tray_state_size{0, 0};  ///< the tray the state was packed in
  bool reference = false;  ///< add offline_maxrects, offline_global, area_bound and lp_bound rows (and exact on small streams)
  /// Add a knapsack_bound row per stream and margin setting under the paper's
  /// policy (packing::knapsack_bound: GLPK, seconds per stream on the large
  /// classes), with the columns bound_lp, bound_status, bound_nodes.
  bool knapsack_bound = false;
  packing::BoundParameters bound;
  bool stop_at_first_reject = false;
  bool timing = true;
  bool keep_layouts = false;  ///< for --trace, --regions, --svg
  bool validate = false;      ///< check every layout exactly (CGAL) and report it
  bool trace = false;         ///< as cells: also OUT_trace.csv (placements) and OUT_regions.csv (final free regions)
  std::string trace_path, regions_path, svg_path;  ///< or these: the placements, the final free regions, the first layout drawn
  /// The layouts are kept past their rows (a trace, regions or drawing asked for).
  [[nodiscard]] bool layouts_wanted() const noexcept {
    return keep_layouts || trace || !trace_path.empty() || !regions_path.empty() || !svg_path.empty();
  }
  int jobs = 0;               ///< 0: all cores
};

struct PackRow {
  std::size_t stream = 0;  ///< index into PackSweep::streams (not read back from a CSV)
  std::string label;       ///< the stream's class label, problem and seed
  int problem = 0;
  std::uint64_t stream_seed = 0;
  std::string algorithm, split;
  packing::Margins margins;
  std::optional<std::uint64_t> tie_seed;  ///< online rows; the reference rows take none
  std::optional<std::size_t> lookahead;   ///< online rows of a sweep with lookahead columns: the window K
  std::string lookahead_rule;             ///< and its rule (greedy, rollout)
  std::size_t items = 0;
  std::optional<std::size_t> placed, rejected, free_regions_max;
  double density = 0;
  std::optional<double> enlarged_density, plan_us_mean, plan_us_max;
  // knapsack_bound rows (PackSweep::knapsack_bound): density is the bound.
  std::optional<double> bound_lp;
  std::string bound_status;
  std::optional<std::int64_t> bound_nodes;
  std::optional<packing::Layout> layout;
  // With PackSweep::validate (reference bound rows have no layout to check):
  std::optional<bool> valid;
  std::string exact_density;
  std::size_t violations = 0;
  std::string first_violation;
};

struct ValidationCount {
  std::size_t checked = 0, failed = 0, placements = 0;
};
/// Counts the validated rows (their valid and placed values).
ValidationCount count_validation(const std::vector<PackRow>& rows);
/// Prints "validated N layouts (P placements): F failed" and the first failures; true when none failed.
bool report_validation(const std::vector<PackRow>& rows, std::ostream& out);

/// Reads the tray state of `graspack pack --tray-state`: the trace CSV of one
/// layout (its footprints and jaw axes, in placement order). Throws
/// io::InputError naming the file (and line) otherwise.
std::vector<packing::TrayItem> read_tray_state(const std::string& path, packing::Length* tray_w, packing::Length* tray_h,
                                               std::vector<long>* lines);

/// Checks that every item fits the empty tray bare; throws io::InputError
/// naming the stream, item and file line otherwise.
void check_items_fit_tray(const std::vector<instances::ItemStream>& streams);

std::vector<PackRow> run_pack_sweep(const PackSweep& sweep);
/// Throws std::invalid_argument when a tie seed repeats, or when layouts are
/// kept for a trace (keyed without the tie seed) under more than one.
void check_tie_seeds(const PackSweep& sweep);

/// The sweep as cells for run_cells (one CSV row each, in the order of
/// run_pack_sweep). `sweep` must outlive the plan.
runner::CellPlan pack_plan(const PackSweep& sweep, const std::string& experiment, const std::string& out,
                   const std::string& identity);

/// The layout files a one-shot run asks for (`graspack pack --trace --regions
/// --svg`): the trace and free regions of every row that kept its layout,
/// and the first one's drawing.
void add_layout_outputs(io::OutputSet& outputs, const PackSweep& sweep, const std::vector<PackRow>& rows);

/// Runs the sweep as cells into `out`; the summary is the density table (and
/// the exact validation's report, which sets `ok`).
runner::ExperimentRun run_sweep(const PackSweep& sweep, const runner::RunTarget& target);
struct SweepReader;
/// Reads the [instances] and [pack] sections of an experiment file.
PackSweep read_sweep(std::type_identity<PackSweep>, const SweepReader& in);
/// The first layout drawn as SVG (graspack pack --svg).
std::string svg_of(const PackSweep& sweep, const PackRow& row);
/// Its keys: the files' [instances] and [pack], graspack pack's flags.
const std::vector<runner::Key>& sweep_keys(std::type_identity<PackSweep>);
/// The command's help: what a run does, and examples (graspack pack --help).
std::string_view sweep_help(std::type_identity<PackSweep>);
/// What a run writes into `out` and beside it, by role ("rows", "trace", "summary", "drawing", ...).
std::vector<io::OutputSpec> sweep_outputs(const PackSweep& sweep, const std::string& out);

/// The `graspack pack` CSV; with `experiment` non-empty an experiment column leads.
std::string pack_csv_header(const PackSweep& sweep, const std::string& experiment = {});
std::string pack_csv(const PackSweep& sweep, const std::vector<PackRow>& rows, const std::string& experiment = {});

/// Mean density (%) per class and algorithm over pack rows, one table per margin setting.
std::string density_table(const std::vector<PackRow>& rows);
/// With offline reference rows: per margin setting and online algorithm (list
/// order, the references' margin policy), the distribution over trays of online density / the denser offline
/// reference on the same stream, and the mean of online density / lp_bound
/// (the fraction of what was possible at most). Empty otherwise.
std::string ratio_table(const std::vector<PackRow>& rows);
/// With exact rows (streams of up to packing::kExactMaxItems items under
/// --reference): per margin setting and algorithm, reference and bound, the
/// ratio of its density to the exact optimum on the same stream (mean, min,
/// max) and the share of streams where it is the optimum. Empty otherwise.
std::string exact_table(const std::vector<PackRow>& rows);
/// Per margin setting and class: the mean knapsack_bound, its LP, the gap
/// to the denser offline layout and the count of each status (empty without
/// knapsack_bound rows).
std::string bound_table(const std::vector<PackRow>& rows);
/// With rows of more than one tie seed: per margin setting, algorithm and
/// class the mean under list order (seed 0) and the range of the means over
/// the tie seeds, i.e. how far exact ties alone move each number. Empty otherwise.
std::string tie_table(const std::vector<PackRow>& rows);
/// The five tables one after the other: what a pack run prints.
std::string pack_summary(const std::vector<PackRow>& rows);

/// The columns of a pack CSV (with the validation columns when `validate`,
/// the knapsack bound's with `bounds`, lookahead and lookahead_rule after
/// tie_seed with `lookahead`).
runner::Schema<PackRow> pack_schema(bool validate, bool bounds = false, bool lookahead = false);
/// pack_schema for what `sweep` writes.
runner::Schema<PackRow> pack_schema(const PackSweep& sweep);
/// The rows of a pack CSV text graspack wrote (failed cells left out).
std::vector<PackRow> read_pack_rows(const std::string& csv_text, const std::string& what);

std::vector<packing::ItemBox> item_boxes(const instances::ItemStream& s);

}  // namespace graspack::experiment
