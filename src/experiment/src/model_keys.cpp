// The model kind's keys, its outputs and its reader (an experiment file's [model]).
#include "graspack/experiment/model_sweep.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>

#include "graspack/core/prng.hpp"
#include "graspack/runner/metadata.hpp"
#include "graspack/runner/options.hpp"
#include "graspack/runner/schema.hpp"
#include "graspack/io/csv.hpp"
#include "graspack/io/text.hpp"
#include "graspack/vision/modeller.hpp"
#include "graspack/vision/scene.hpp"
#include "graspack/vision/shapes.hpp"
#include "sweep_reader.hpp"

namespace graspack::experiment {
using namespace graspack::runner;  // the kinds run on the runner
std::vector<io::OutputSpec> sweep_outputs(const ModelSweep&, const std::string& out) { return {{"rows", out}}; }

const std::vector<Key>& sweep_keys(std::type_identity<ModelSweep>) {
  using T = KeyType;
  static const std::vector<Key> keys = {
      {"", "output", "--out", T::path, "", "", "CSV output", "", "results/modeller.csv"},
      {"model", "trials", "--trials", T::integer, "", "1200", "Number of scenes (objects and noise levels cycle)"},
      {"model", "noise", "--noise", T::numbers, "grey levels", "1,2,4", "Sensor noise levels (standard deviation)"},
      {"model", "objects", "--objects", T::text, "", "all", "all, paper, or one shape name"},
      {"model", "pile", "--pile", T::ranges, "", "", "Random piles instead of single objects: N or MIN-MAX objects per scene "
       "(1..12), shapes drawn from objects; judges whether the first model shows an object nothing lies on"},
      {"model", "illumination", "--illumination", T::number, "", "0.25", "Uneven lighting strength (0..0.6)"},
      {"model", "shadow", "--shadow", T::boolean, "", "true", "Soft shadows on (1) or off (0)"},
      {"model", "seed", "--seed", T::integer, "", "1", "Base seed; trial t uses a seed mixed from it and t"},
      {"model", "timing", "--no-timing", T::boolean, "", "true", "Fill model_ms; off gives byte-identical CSVs"},
      {"model", "jobs", "--jobs", T::integer, "", "0", "Threads (0: all cores); results do not depend on it"},
  };
  return keys;
}

ModelSweep read_sweep(std::type_identity<ModelSweep>, const SweepReader& in) {
  const TomlReader& r = in.r;
  const toml::table& m = r.table(in.root, "model");
  r.only_keys(m, sweep_keys(std::type_identity<ModelSweep>{}), "model");
  ModelSweep s;
  s.trials = static_cast<int>(r.integer(m, "trials", s.trials, 1, 1'000'000));
  s.noises = r.numbers(m, "noise", s.noises, 0, 50);
  s.objects = r.list(m, "objects", s.objects);
  r.at(m, "objects", [&] { return model_object_names(s.objects); });
  s.illumination = r.number(m, "illumination", s.illumination, 0, 0.6);
  s.shadow = r.boolean(m, "shadow", s.shadow);
  s.seed = static_cast<std::uint64_t>(r.integer(m, "seed", 1, 0, INT64_MAX));
  s.jobs = static_cast<int>(r.integer(m, "jobs", 0, 0, 1024));
  s.timing = r.boolean(m, "timing", true);
  if (const toml::node* n = m.get("pile"); n && n->is_string()) {  // "N" or "MIN-MAX"
    const std::vector<int> sizes = r.at(m, "pile", [&] { return parse_ranges(r.str(m, "pile"), 1, 12); });
    s.pile_min = sizes.front();
    s.pile_max = sizes.back();
    if (s.pile_max - s.pile_min + 1 != static_cast<int>(sizes.size()))
      r.at(m, "pile", []() -> int { throw std::invalid_argument("expected N or MIN-MAX, e.g. 3-6"); });
  } else if (m.get("pile")) {
    const std::vector<double> pile = r.numbers(m, "pile", {}, 1, 12);
    if (pile.size() > 2 || pile.front() != std::floor(pile.front()) || pile.back() != std::floor(pile.back()) ||
        pile.front() > pile.back())
      r.at(m, "pile", []() -> int { throw std::invalid_argument("expected [min, max] whole numbers of objects, min <= max, in 1..12"); });
    s.pile_min = static_cast<int>(pile.front());
    s.pile_max = static_cast<int>(pile.back());
  }
  in.check_cells(&m, static_cast<std::size_t>(s.trials));
  return s;
}

std::string_view sweep_help(std::type_identity<ModelSweep>) {
  return
      "Measure the object modeller against exact ground truth: each trial renders one object of the library\n"
      "at a random pose (seeded), models it from the image alone and compares the minimum box (mm, degrees).\n"
      "Every flag is a key of an experiment file's [model] (graspack list keys).\n"
      "Example:\n"
      "  graspack model --trials 1200 --noise 1,2,4 --out results/modeller.csv --force\n"
      "  graspack model --pile 3-6 --trials 400 --noise 2 --out piles.csv";
}

}  // namespace graspack::experiment
