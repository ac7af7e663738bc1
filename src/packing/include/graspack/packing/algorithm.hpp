#pragma once
// The registry of packing algorithms: every online placement rule graspack
// knows, in one table (src/packing/src/registry.cpp) with its name, family and
// what it keeps. Everything else — the CLI's --algorithms, experiment files,
// the density tables, tests, the benchmark, the plot script (through the
// CSV) — takes its list from here, so a new algorithm is one file pair plus
// one row (README, "Extending graspack").
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "graspack/packing/free_region_packer.hpp"  // SplitRule

namespace graspack::packing {

/// Families (a name, so a new family needs no edit here): "paper_objective"
/// (Baumgartl & Henrich's free-region planner, section 3; sweeps SplitRule),
/// "maxrects", "skyline", "guillotine" (Jylänki 2010), "shelf".
inline constexpr std::string_view kPaperObjective = "paper_objective";

struct AlgorithmInfo {
  std::string_view name;          ///< as in CSV, experiment files and on the command line
  std::string_view family;        ///< e.g. "maxrects"; the offline reference takes the best of that family
  bool keeps_free_regions;        ///< keeps a free-rectangle list (--regions, free_regions_max count rectangles)
  bool takes_split_rule;          ///< the sweep's split rules apply; otherwise `split_label` is what it always does
  std::string_view split_label;   ///< the split column for algorithms that do not take a split rule
  std::string_view summary;       ///< one line for --help and the README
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
  /// Position in all_algorithms() (stable within one build).
  [[nodiscard]] std::size_t index() const noexcept { return index_; }
  static Algorithm at(std::size_t index);
  friend bool operator==(Algorithm, Algorithm) = default;

 private:
  explicit Algorithm(std::size_t index) : index_(static_cast<std::uint16_t>(index)) {}
  std::uint16_t index_;
};

/// Every registered algorithm, the paper's objectives first.
const std::vector<Algorithm>& all_algorithms();
/// "firstfit, bestfitVol, ..." for help texts and errors.
std::string algorithm_names(std::string_view separator = ", ");

// Short forms used throughout graspack.
inline std::string_view name(Algorithm a) { return a.name(); }
inline std::optional<Algorithm> parse_algorithm(std::string_view s) { return Algorithm::find(s); }
[[nodiscard]] inline bool is_paper_objective(Algorithm a) { return a.info().family == kPaperObjective; }
std::string_view name(SplitRule s);
std::optional<SplitRule> parse_split(std::string_view s);
/// The split rule an algorithm actually uses ("skyline" for Skyline).
std::string_view split_label(Algorithm a, SplitRule s);

}  // namespace graspack::packing
