#pragma once
// The object modeller's accuracy (Baumgartl & Henrich, section 3, "object
// model": contour pixels and the minimum bounding box): each trial renders
// one library object at a seeded pose and compares the modelled box with the
// exact one. `graspack model` and experiment files of kind "model" run it.
//
// Piles (beyond the paper, which shows one overlap, Figure 5c): with
// `pile_max` > 1 each trial renders a random pile of pile_min..pile_max
// objects (vision::random_pile) and judges the model a tidy-up would grasp,
// the first one: right when it shows an object nothing lies on.
#include <cstdint>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "graspack/runner/cells.hpp"
#include "graspack/runner/keys.hpp"

namespace graspack::experiment {

struct ModelSweep {
  static constexpr std::string_view kind = "model";  ///< the experiment file's kind and section
  static constexpr std::string_view about = "Measure the object modeller's box against exact ground truth (single objects or piles)";
  int trials = 1200;                   ///< scenes; objects and noise levels cycle
  std::vector<double> noises = {1, 2, 4};  ///< sensor noise, grey levels (standard deviation)
  std::string objects = "all";         ///< all, paper, or one shape name
  double illumination = 0.25;          ///< uneven lighting strength, 0..0.6
  bool shadow = true;
  std::uint64_t seed = 1;              ///< trial t's scene seed mixes it with t
  int jobs = 0;                        ///< the definition's thread count; --jobs overrides
  bool timing = true;                  ///< false: model_ms empty (byte-identical CSV across runs)
  int pile_min = 1, pile_max = 1;      ///< objects per scene; above 1 the scenes are random piles (sizes cycle)
  [[nodiscard]] bool piles() const { return pile_max > 1; }
};

/// One cell per trial into target.out; the summary is the error table per object and noise.
runner::ExperimentRun run_sweep(const ModelSweep& sweep, const runner::RunTarget& target);
/// The shapes an `objects` value names: all, paper, families or a comma
/// list; throws std::invalid_argument on an unknown name.
std::vector<std::string> model_object_names(const std::string& objects);
struct SweepReader;
/// Reads the [model] section of an experiment file.
ModelSweep read_sweep(std::type_identity<ModelSweep>, const SweepReader& in);
/// Its keys: the files' [model], graspack model's flags.
const std::vector<runner::Key>& sweep_keys(std::type_identity<ModelSweep>);
/// The command's help: what a run does, and examples (graspack model --help).
std::string_view sweep_help(std::type_identity<ModelSweep>);
/// What a run writes into `out` and beside it, by role ("rows", "trace", "summary", "drawing", ...).
std::vector<io::OutputSpec> sweep_outputs(const ModelSweep& sweep, const std::string& out);

}  // namespace graspack::experiment
