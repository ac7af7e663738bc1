#pragma once
// The registry of packing algorithms: every online placement rule graspack
// knows, built in (src/packing/src/registry.cpp) or registered at run time by
// a program or plugin of one's own (register_algorithm, register_objective in
// objective.hpp), with its name, family and capabilities. Everything else —
// the CLI's --algorithm, experiment files, the density tables, tests, the
// benchmark, `graspack list` — takes its list from here.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "graspack/packing/free_region_packer.hpp"  // SplitRule

namespace graspack::packing {

class PackingEngine;

/// Families (a name, so a new family needs no edit here): "paper_objective"
/// (Baumgartl & Henrich's free-region planner, section 3, under one
/// objective or another), "maxrects", "skyline", "guillotine" (Jylänki
/// 2010), "shelf", or a family of one's own.
inline constexpr std::string_view kPaperObjective = "paper_objective";

struct AlgorithmInfo {
  std::string_view name = {};         ///< as in CSV, experiment files and on the command line
  std::string_view family = {};       ///< e.g. "maxrects"; the offline reference takes the best of that family
  bool keeps_free_regions = false;    ///< keeps a free-rectangle list (--regions, free_regions_max count rectangles)
  bool takes_split_rule = false;      ///< the sweep's split rules apply; otherwise `split_label` is what it always does
  std::string_view split_label = {};  ///< the split column for algorithms that do not take a split rule
  std::string_view summary = {};      ///< one line for --help and graspack list
  // Capabilities, which the tests and the sweeps read (never names):
  bool can_occupy = false;        ///< starts from a partly filled tray (--tray-state, the tidy-up's observations)
  bool breaks_ties = false;       ///< a tie seed changes which of equal candidates wins
  bool takes_policies = false;    ///< packs under every margin policy and with a free jaw axis
  bool builtin = true;            ///< compiled into graspack (false: registered at run time)
  std::string_view version = {};  ///< of a registered algorithm: its author's version string
  std::string_view origin = {};   ///< of a registered algorithm: the plugin's path, or "program"
};

/// A registered algorithm: a small value, compared and copied freely.
class Algorithm {
 public:
  /// bestfitDist, the paper's best objective.
  Algorithm();
  /// The registered algorithm of that name; throws std::invalid_argument listing the names otherwise.
  static Algorithm named(std::string_view name);
  static std::optional<Algorithm> find(std::string_view name);
  [[nodiscard]] const AlgorithmInfo& info() const;
  [[nodiscard]] std::string_view name() const { return info().name; }
  /// Position in all_algorithms() (stable within one run).
  [[nodiscard]] std::size_t index() const noexcept { return index_; }
  static Algorithm at(std::size_t index);
  friend bool operator==(Algorithm, Algorithm) = default;

 private:
  explicit Algorithm(std::size_t index) : index_(static_cast<std::uint16_t>(index)) {}
  std::uint16_t index_;
};

/// Every registered algorithm: the built-ins (the paper's objectives first),
/// then those registered at run time, in their order.
const std::vector<Algorithm>& all_algorithms();
/// The built-in algorithms only: what graspack's own results and regression set hold.
std::vector<Algorithm> builtin_algorithms();
/// "firstfit, bestfitVol, ..." for help texts and errors.
std::string algorithm_names(std::string_view separator = ", ");

/// What a packing algorithm of one's own declares.
struct AlgorithmSpec {
  std::string name;                  ///< a label: letters, digits, '_', '-', '.'
  std::string family;                ///< its own family unless it is a variant of one ("maxrects")
  std::string summary;               ///< one line for `graspack list` and --help
  std::string version;               ///< recorded in every sidecar
  std::string split_label = "own";   ///< the CSV's split column
  bool keeps_free_regions = false;   ///< free_regions() lists free rectangles
  bool can_occupy = false;           ///< occupy() works (--tray-state)
  bool breaks_ties = false;          ///< the factory uses its tie seed
  std::string origin = "program";    ///< where it came from (a plugin's path)
};
/// Makes the engine of one tray: w x h micrometres, the sweep's split rule
/// (ignored unless the algorithm takes it) and tie seed (0: list order).
using EngineFactory = std::function<std::unique_ptr<PackingEngine>(Length w, Length h, SplitRule split, std::uint64_t tie_seed)>;
/// Registers a packing algorithm (an engine, engine.hpp) under spec.name.
/// Throws std::invalid_argument when the name is taken or not a label.
/// Register before packing starts (not synchronised with running packers).
Algorithm register_algorithm(const AlgorithmSpec& spec, EngineFactory make);
/// Records where a registered algorithm came from (the plugin loader's path).
void set_origin(Algorithm a, const std::string& origin);

// Short forms used throughout graspack.
inline std::string_view name(Algorithm a) { return a.name(); }
inline std::optional<Algorithm> parse_algorithm(std::string_view s) { return Algorithm::find(s); }
[[nodiscard]] inline bool is_paper_objective(Algorithm a) { return a.info().family == kPaperObjective; }
std::string_view name(SplitRule s);
std::optional<SplitRule> parse_split(std::string_view s);
/// The split rule an algorithm actually uses ("skyline" for Skyline).
std::string_view split_label(Algorithm a, SplitRule s);

/// The registered algorithm's engine for a w x h tray.
std::unique_ptr<PackingEngine> make_engine(Algorithm a, Length w, Length h, SplitRule split, std::uint64_t tie_seed);

}  // namespace graspack::packing
