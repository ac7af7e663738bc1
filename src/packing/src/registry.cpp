// The one table of packing algorithms: the built-in rows below, then those
// registered at run time (register_algorithm, register_objective). To add a
// built-in: write its file pair (a class with insert(w, h) -> optional<Fit>,
// see engine.hpp), add a row here and its .cpp to src/CMakeLists.txt.
#include <fmt/format.h>

#include <cctype>
#include <deque>
#include <mutex>
#include <stdexcept>

#include "graspack/packing/algorithm.hpp"
#include "graspack/packing/engine.hpp"
#include "graspack/packing/free_region_packer.hpp"
#include "graspack/packing/guillotine.hpp"
#include "graspack/packing/maxrects.hpp"
#include "graspack/packing/objective.hpp"
#include "graspack/packing/shelf.hpp"
#include "graspack/packing/skyline.hpp"

namespace graspack::packing {
namespace {

struct Entry {
  AlgorithmInfo info;
  EngineFactory make;
  ObjectivePtr objective;  // the paper's family: what the planner minimises
  // A registered entry's strings, which `info` views.
  std::string name, family, split_label, summary, version, origin;
};

std::unique_ptr<PackingEngine> free_region(Length w, Length h, Objective o, SplitRule s, std::uint64_t t) {
  return engine_of(FreeRegionPacker(w, h, o, s, t));
}

AlgorithmInfo paper(std::string_view name, std::string_view summary) {
  return {.name = name, .family = kPaperObjective, .keeps_free_regions = true, .takes_split_rule = true, .split_label = "",
          .summary = summary, .can_occupy = true, .breaks_ties = true, .takes_policies = true};
}
AlgorithmInfo baseline(std::string_view name, std::string_view family, bool regions, std::string_view split,
                       std::string_view summary, bool occupy, bool ties) {
  return {.name = name, .family = family, .keeps_free_regions = regions, .takes_split_rule = false, .split_label = split,
          .summary = summary, .can_occupy = occupy, .breaks_ties = ties};
}

// Order: the paper's objectives first, then the baselines; it is the order of
// "all" in experiments and of the rows in every table.
std::deque<Entry> builtins() {
  std::deque<Entry> r;
  const auto add = [&](AlgorithmInfo info, EngineFactory make, ObjectivePtr objective = nullptr) {
    r.push_back(Entry{info, std::move(make), std::move(objective), {}, {}, {}, {}, {}, {}});
  };
  add(paper("firstfit", "paper: the first free region (list sorted by corner distance to a tray corner) that holds the box"),
      [](Length w, Length h, SplitRule s, std::uint64_t t) { return free_region(w, h, Objective::firstfit, s, t); },
      builtin_objective(Objective::firstfit));
  add(paper("bestfitVol", "paper: the free region of least area that holds the box"),
      [](Length w, Length h, SplitRule s, std::uint64_t t) { return free_region(w, h, Objective::bestfitVol, s, t); },
      builtin_objective(Objective::bestfitVol));
  add(paper("bestfitDist", "paper: the free region whose nearest corner is closest to a tray corner"),
      [](Length w, Length h, SplitRule s, std::uint64_t t) { return free_region(w, h, Objective::bestfitDist, s, t); },
      builtin_objective(Objective::bestfitDist));
  const auto maxrects = [&](std::string_view name, MaxRectsHeuristic heuristic, std::string_view summary) {
    add(baseline(name, "maxrects", true, "maximal", summary, true, true),
        [heuristic](Length w, Length h, SplitRule, std::uint64_t t) { return engine_of(MaxRectsPacker(w, h, heuristic, t)); });
  };
  maxrects("maxrects_bssf", MaxRectsHeuristic::BSSF, "MaxRects, best short side fit");
  maxrects("maxrects_blsf", MaxRectsHeuristic::BLSF, "MaxRects, best long side fit");
  maxrects("maxrects_baf", MaxRectsHeuristic::BAF, "MaxRects, best area fit");
  maxrects("maxrects_bl", MaxRectsHeuristic::BL, "MaxRects, bottom-left");
  maxrects("maxrects_cp", MaxRectsHeuristic::CP, "MaxRects, contact point");
  add(baseline("skyline_bl", "skyline", false, "skyline", "Skyline, bottom-left (no waste map)", false, true),
      [](Length w, Length h, SplitRule, std::uint64_t t) { return engine_of(SkylinePacker(w, h, t)); });
  add(baseline("guillotine_baf", "guillotine", true, "guillotine_sas", "Guillotine, best area fit, shorter-axis split", false, true),
      [](Length w, Length h, SplitRule, std::uint64_t t) { return engine_of(GuillotinePacker(w, h, t)); });
  // First fit is a total order (lowest shelf, then the taller orientation): no ties to break.
  add(baseline("shelf_ff", "shelf", false, "shelf", "Shelf first fit: the first shelf that holds the box, else a new shelf", false,
               false),
      [](Length w, Length h, SplitRule, std::uint64_t) { return engine_of(ShelfPacker(w, h)); });
  return r;
}

// A deque: registering appends without moving the entries `info` views.
struct Registry {
  std::mutex mutex;
  std::deque<Entry> entries = builtins();
  std::size_t builtin_count = entries.size();
  std::vector<Algorithm> all;
};
Registry& registry() {
  static Registry r;
  return r;
}

bool is_label(std::string_view s) {
  if (s.empty() || s.size() > 64) return false;
  for (const char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.')) return false;
  return true;
}

Algorithm add_entry(Entry e) {
  Registry& r = registry();
  const std::lock_guard lock(r.mutex);
  if (!is_label(e.name))
    throw std::invalid_argument(fmt::format("algorithm name '{}': letters, digits, '_', '-', '.' only (1-64)", e.name.substr(0, 64)));
  if (Algorithm::find(e.name))
    throw std::invalid_argument(fmt::format("algorithm '{}' is already registered ({})", e.name,
                                            Algorithm::named(e.name).info().builtin ? "built in" : "by another plugin or program"));
  if (r.entries.size() >= 60000) throw std::invalid_argument("too many registered algorithms");
  r.entries.push_back(std::move(e));
  Entry& added = r.entries.back();
  added.info.name = added.name, added.info.family = added.family, added.info.split_label = added.split_label;
  added.info.summary = added.summary, added.info.version = added.version, added.info.origin = added.origin;
  added.info.builtin = false;
  return Algorithm::at(r.entries.size() - 1);
}

}  // namespace

Algorithm::Algorithm() : Algorithm(named("bestfitDist")) {}

std::optional<Algorithm> Algorithm::find(std::string_view n) {
  const auto& entries = registry().entries;
  for (std::size_t i = 0; i < entries.size(); ++i)
    if (entries[i].info.name == n) return Algorithm(i);
  return std::nullopt;
}

Algorithm Algorithm::named(std::string_view n) {
  if (auto a = find(n)) return *a;
  throw std::invalid_argument(fmt::format("unknown algorithm '{}' (known: {})", n, algorithm_names()));
}

Algorithm Algorithm::at(std::size_t index) {
  if (index >= registry().entries.size()) throw std::out_of_range("algorithm index");
  return Algorithm(index);
}

const AlgorithmInfo& Algorithm::info() const { return registry().entries[index_].info; }

const std::vector<Algorithm>& all_algorithms() {
  Registry& r = registry();
  if (r.all.size() != r.entries.size()) {  // after a registration
    r.all.clear();
    for (std::size_t i = 0; i < r.entries.size(); ++i) r.all.push_back(Algorithm::at(i));
  }
  return r.all;
}

std::vector<Algorithm> builtin_algorithms() {
  std::vector<Algorithm> out;
  for (std::size_t i = 0; i < registry().builtin_count; ++i) out.push_back(Algorithm::at(i));
  return out;
}

std::string algorithm_names(std::string_view separator) {
  std::string out;
  for (const Algorithm a : all_algorithms()) (out += out.empty() ? "" : std::string(separator)) += a.name();
  return out;
}

Algorithm register_algorithm(const AlgorithmSpec& spec, EngineFactory make) {
  if (!make) throw std::invalid_argument(fmt::format("algorithm '{}': no engine factory", spec.name));
  if (spec.family == kPaperObjective)
    throw std::invalid_argument(fmt::format("algorithm '{}': the paper's family takes objectives (register_objective)", spec.name));
  Entry e{{}, std::move(make), nullptr, spec.name, spec.family.empty() ? spec.name : spec.family, spec.split_label,
          spec.summary, spec.version, spec.origin};
  e.info.keeps_free_regions = spec.keeps_free_regions;
  e.info.takes_split_rule = false;
  e.info.can_occupy = spec.can_occupy;
  e.info.breaks_ties = spec.breaks_ties;
  if (e.split_label.empty()) e.split_label = "own";
  return add_entry(std::move(e));
}

Algorithm register_objective(const std::string& name, ObjectivePtr objective, const std::string& summary,
                             const std::string& version) {
  if (!objective) throw std::invalid_argument(fmt::format("objective '{}': null", name));
  Entry e{paper("", ""), nullptr, objective, name, std::string(kPaperObjective), "", summary, version, "program"};
  e.make = [objective, name](Length w, Length h, SplitRule s, std::uint64_t t) {
    FreeRegionPacker p(w, h, Objective::firstfit, s, t);
    p.set_objective(objective, name);
    return engine_of(std::move(p));
  };
  return add_entry(std::move(e));
}

void set_origin(Algorithm a, const std::string& origin) {
  Registry& r = registry();
  const std::lock_guard lock(r.mutex);
  Entry& e = r.entries[a.index()];
  if (e.info.builtin) return;
  e.origin = origin;
  e.info.origin = e.origin;
}

ObjectivePtr objective_of(Algorithm a) { return registry().entries[a.index()].objective; }

std::string_view name(SplitRule s) { return s == SplitRule::maximal ? "maximal" : "guillotine"; }

std::optional<SplitRule> parse_split(std::string_view s) {
  if (s == "maximal") return SplitRule::maximal;
  if (s == "guillotine") return SplitRule::guillotine;
  return std::nullopt;
}

std::string_view split_label(Algorithm a, SplitRule s) {
  return a.info().takes_split_rule ? name(s) : a.info().split_label;
}

std::unique_ptr<PackingEngine> make_engine(Algorithm a, Length w, Length h, SplitRule split, std::uint64_t tie_seed) {
  return registry().entries[a.index()].make(w, h, split, tie_seed);
}

}  // namespace graspack::packing
