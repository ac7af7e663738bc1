// The one table of packing algorithms. To add one: write its file pair
// (a class with insert(w, h) -> optional<Fit>, see engine.hpp), add a row
// here and its .cpp to src/CMakeLists.txt.
#include <fmt/format.h>

#include <stdexcept>

#include "engine.hpp"
#include "graspack/packing/algorithm.hpp"
#include "graspack/packing/free_region_packer.hpp"
#include "graspack/packing/guillotine.hpp"
#include "graspack/packing/maxrects.hpp"
#include "graspack/packing/shelf.hpp"
#include "graspack/packing/skyline.hpp"

namespace graspack::packing {
namespace {

using detail::Engine;
using detail::EngineOf;
using Factory = std::unique_ptr<Engine> (*)(Length w, Length h, SplitRule split, std::uint64_t tie_seed);

template <class Packer>
std::unique_ptr<Engine> engine(Packer p) {
  return std::make_unique<EngineOf<Packer>>(std::move(p));
}

struct Entry {
  AlgorithmInfo info;
  Factory make;
};

// Order: the paper's objectives first, then the baselines; it is the order of
// "all" in experiments and of the rows in every table.
const Entry kRegistry[] = {
    {{"firstfit", kPaperObjective, true, true, "",
      "paper: the first free region (list sorted by corner distance to a tray corner) that holds the box"},
     [](Length w, Length h, SplitRule s, std::uint64_t t) { return engine(FreeRegionPacker(w, h, Objective::firstfit, s, t)); }},
    {{"bestfitVol", kPaperObjective, true, true, "", "paper: the free region of least area that holds the box"},
     [](Length w, Length h, SplitRule s, std::uint64_t t) { return engine(FreeRegionPacker(w, h, Objective::bestfitVol, s, t)); }},
    {{"bestfitDist", kPaperObjective, true, true, "",
      "paper: the free region whose nearest corner is closest to a tray corner"},
     [](Length w, Length h, SplitRule s, std::uint64_t t) { return engine(FreeRegionPacker(w, h, Objective::bestfitDist, s, t)); }},
    {{"maxrects_bssf", "maxrects", true, false, "maximal", "MaxRects, best short side fit"},
     [](Length w, Length h, SplitRule, std::uint64_t t) { return engine(MaxRectsPacker(w, h, MaxRectsHeuristic::BSSF, t)); }},
    {{"maxrects_blsf", "maxrects", true, false, "maximal", "MaxRects, best long side fit"},
     [](Length w, Length h, SplitRule, std::uint64_t t) { return engine(MaxRectsPacker(w, h, MaxRectsHeuristic::BLSF, t)); }},
    {{"maxrects_baf", "maxrects", true, false, "maximal", "MaxRects, best area fit"},
     [](Length w, Length h, SplitRule, std::uint64_t t) { return engine(MaxRectsPacker(w, h, MaxRectsHeuristic::BAF, t)); }},
    {{"maxrects_bl", "maxrects", true, false, "maximal", "MaxRects, bottom-left"},
     [](Length w, Length h, SplitRule, std::uint64_t t) { return engine(MaxRectsPacker(w, h, MaxRectsHeuristic::BL, t)); }},
    {{"maxrects_cp", "maxrects", true, false, "maximal", "MaxRects, contact point"},
     [](Length w, Length h, SplitRule, std::uint64_t t) { return engine(MaxRectsPacker(w, h, MaxRectsHeuristic::CP, t)); }},
    {{"skyline_bl", "skyline", false, false, "skyline", "Skyline, bottom-left (no waste map)"},
     [](Length w, Length h, SplitRule, std::uint64_t t) { return engine(SkylinePacker(w, h, t)); }},
    {{"guillotine_baf", "guillotine", true, false, "guillotine_sas",
      "Guillotine, best area fit, shorter-axis split"},
     [](Length w, Length h, SplitRule, std::uint64_t t) { return engine(GuillotinePacker(w, h, t)); }},
    {{"shelf_ff", "shelf", false, false, "shelf", "Shelf first fit: the first shelf that holds the box, else a new shelf"},
     // First fit is a total order (lowest shelf, then the taller orientation): no ties to break.
     [](Length w, Length h, SplitRule, std::uint64_t) { return engine(ShelfPacker(w, h)); }},
};
constexpr std::size_t kCount = std::size(kRegistry);

}  // namespace

Algorithm::Algorithm() : Algorithm(named("bestfitDist")) {}

std::optional<Algorithm> Algorithm::find(std::string_view n) {
  for (std::size_t i = 0; i < kCount; ++i)
    if (kRegistry[i].info.name == n) return Algorithm(i);
  return std::nullopt;
}

Algorithm Algorithm::named(std::string_view n) {
  if (auto a = find(n)) return *a;
  throw std::invalid_argument(fmt::format("unknown algorithm '{}' (known: {})", n, algorithm_names()));
}

Algorithm Algorithm::at(std::size_t index) {
  if (index >= kCount) throw std::out_of_range("algorithm index");
  return Algorithm(index);
}

const AlgorithmInfo& Algorithm::info() const { return kRegistry[index_].info; }

const std::vector<Algorithm>& all_algorithms() {
  static const std::vector<Algorithm> all = [] {
    std::vector<Algorithm> v;
    for (std::size_t i = 0; i < kCount; ++i) v.push_back(Algorithm::at(i));
    return v;
  }();
  return all;
}

std::string algorithm_names(std::string_view separator) {
  std::string out;
  for (const Entry& e : kRegistry) (out += out.empty() ? "" : std::string(separator)) += e.info.name;
  return out;
}

std::string_view name(SplitRule s) { return s == SplitRule::maximal ? "maximal" : "guillotine"; }

std::optional<SplitRule> parse_split(std::string_view s) {
  if (s == "maximal") return SplitRule::maximal;
  if (s == "guillotine") return SplitRule::guillotine;
  return std::nullopt;
}

std::string_view split_label(Algorithm a, SplitRule s) {
  return a.info().takes_split_rule ? name(s) : a.info().split_label;
}

namespace detail {
std::unique_ptr<Engine> make_engine(Algorithm a, Length w, Length h, SplitRule split, std::uint64_t tie_seed) {
  return kRegistry[a.index()].make(w, h, split, tie_seed);
}
}  // namespace detail

}  // namespace graspack::packing
