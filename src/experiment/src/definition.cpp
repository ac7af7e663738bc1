#include "graspack/experiment/definition.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <set>
#include <toml++/toml.h>

#include "graspack/grasp/grasp_planner.hpp"
#include "graspack/instances/br_generator.hpp"
#include "graspack/io/error.hpp"
#include "graspack/io/text.hpp"
#include "graspack/experiment/cells.hpp"
#include "graspack/experiment/options.hpp"

namespace graspack::experiment {
namespace {

// 100 seeds x 700 BR streams is 70,000 streams, some 7 million items in memory.
constexpr std::size_t kMaxStreamSeeds = 100;

class TomlReader {
 public:
  explicit TomlReader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const toml::node* n, const std::string& msg) const {
    throw io::InputError(file_, n ? static_cast<long>(n->source().begin.line) : 0, msg);
  }
  void only(const toml::table& t, const std::set<std::string>& allowed, const std::string& where) const {
    for (const auto& [k, v] : t)
      if (!allowed.count(std::string(k.str())))
        fail(&v, fmt::format("unknown key '{}' in {}", k.str(), where));
  }
  const toml::table& table(const toml::table& t, const char* key) const {
    const toml::node* n = t.get(key);
    if (!n || !n->is_table()) fail(n ? n : &t, fmt::format("expected a table [{}]", key));
    return *n->as_table();
  }
  std::string str(const toml::table& t, const char* key, std::optional<std::string> fallback = {}) const {
    const toml::node* n = t.get(key);
    if (!n) {
      if (fallback) return *fallback;
      fail(&t, fmt::format("missing key '{}'", key));
    }
    if (!n->is_string()) fail(n, fmt::format("'{}' must be a string", key));
    return std::string(n->as_string()->get());
  }
  bool boolean(const toml::table& t, const char* key, bool fallback) const {
    const toml::node* n = t.get(key);
    if (!n) return fallback;
    if (!n->is_boolean()) fail(n, fmt::format("'{}' must be true or false", key));
    return n->as_boolean()->get();
  }
  /// An integer in [lo, hi], or `fallback` when the key is absent.
  std::int64_t integer(const toml::table& t, const char* key, std::int64_t fallback, std::int64_t lo,
                       std::int64_t hi) const {
    const toml::node* n = t.get(key);
    if (!n) return fallback;
    if (!n->is_integer() || n->as_integer()->get() < lo || n->as_integer()->get() > hi)
      fail(n, fmt::format("'{}' must be an integer in {}..{}", key, lo, hi));
    return n->as_integer()->get();
  }
  /// A number in [lo, hi], or `fallback` when the key is absent.
  double number(const toml::table& t, const char* key, double fallback, double lo, double hi) const {
    const toml::node* n = t.get(key);
    if (!n) return fallback;
    const auto v = n->value<double>();
    if (!v || !(*v >= lo && *v <= hi)) fail(n, fmt::format("'{}' must be a number in {}..{}", key, lo, hi));
    return *v;
  }
  /// The gripper keys of [grasp] and [tidy], the paper's gripper where absent.
  packing::Gripper gripper(const toml::table& t) const {
    packing::Gripper g;
    g.jaw_length_mm = number(t, "jaw_length_mm", g.jaw_length_mm, 0.001, 1000);
    g.jaw_thickness_mm = number(t, "jaw_mm", g.jaw_thickness_mm, 0.001, 1000);
    g.jaw_clearance_mm = number(t, "clearance_mm", g.jaw_clearance_mm, 0, 1000);
    g.max_opening_mm = number(t, "max_opening_mm", g.max_opening_mm, 0.001, 10000);
    g.friction = number(t, "friction", g.friction, 0, 2);
    return g;
  }
  /// A registered grasp planner's name ("hough" when absent).
  std::string planner(const toml::table& t) const {
    const std::string p = str(t, "planner", "hough");
    try {
      (void)grasp::make_grasp_planner(p);
    } catch (const std::invalid_argument& e) {
      fail(t.get("planner"), std::string("'planner': ") + e.what());
    }
    return p;
  }
  /// A string, or an array of strings joined by commas.
  std::string list(const toml::table& t, const char* key, std::optional<std::string> fallback = {}) const {
    const toml::node* n = t.get(key);
    if (!n) {
      if (fallback) return *fallback;
      fail(&t, fmt::format("missing key '{}'", key));
    }
    if (n->is_string()) return std::string(n->as_string()->get());
    if (!n->is_array()) fail(n, fmt::format("'{}' must be a string or an array of strings", key));
    std::string out;
    for (const auto& e : *n->as_array()) {
      if (!e.is_string()) fail(&e, fmt::format("'{}' must hold strings only", key));
      if (!out.empty()) out += ',';
      out += std::string(e.as_string()->get());
    }
    if (out.empty()) fail(n, fmt::format("'{}' is empty", key));
    return out;
  }
  std::vector<std::uint64_t> seeds(const toml::table& t, const char* key) const {
    const toml::node* n = t.get(key);
    if (!n) return {instances::kDefaultStreamSeed};
    if (!n->is_array() || n->as_array()->empty()) fail(n, fmt::format("'{}' must be a non-empty array of integers", key));
    if (n->as_array()->size() > kMaxStreamSeeds)
      fail(n, fmt::format("'{}' holds {} seeds; at most {} (each multiplies the streams)", key, n->as_array()->size(),
                          kMaxStreamSeeds));
    std::vector<std::uint64_t> out;
    for (const auto& e : *n->as_array()) {
      if (!e.is_integer() || e.as_integer()->get() < 0) fail(&e, fmt::format("'{}' must hold non-negative integers", key));
      out.push_back(static_cast<std::uint64_t>(e.as_integer()->get()));
    }
    return out;
  }
  /// Runs `f` and turns its std::invalid_argument into an error at `key`.
  template <typename F>
  auto at(const toml::table& t, const char* key, F f) const {
    try {
      return f();
    } catch (const std::invalid_argument& e) {
      const toml::node* n = t.get(key);
      fail(n ? n : &t, fmt::format("'{}': {}", key, e.what()));
    }
  }

 private:
  std::string file_;
};

// A file an experiment names lies beside the experiment file unless the
// path is absolute; inline JSON ('{...}') and "" are kept as they are.
std::string beside(const std::string& experiment_file, const std::string& ref) {
  if (ref.empty() || ref.front() == '{' || std::filesystem::path(ref).is_absolute()) return ref;
  return (std::filesystem::path(experiment_file).parent_path() / ref).string();
}

}  // namespace

Experiment read_experiment(const std::string& path) {
  return parse_experiment(io::TextFile::read(path, std::size_t{1} << 20).text(), path);
}

Experiment parse_experiment(const std::string& text, const std::string& path, bool make_streams) {
  toml::table root;
  try {
    root = toml::parse(text, path);
  } catch (const toml::parse_error& e) {
    throw io::InputError(path, static_cast<long>(e.source().begin.line), std::string(e.description()));
  }
  const TomlReader r(path);
  Experiment x;
  x.file = path;
  r.only(root, {"name", "description", "kind", "output", "instances", "pack", "grasp", "tidy"}, "the experiment");
  x.name = r.str(root, "name");
  if (!instances::is_valid_label(x.name)) r.fail(root.get("name"), "'name' may hold only letters, digits, '_', '-', '.'");
  x.description = r.str(root, "description", "");
  x.kind = r.str(root, "kind");
  x.output = r.str(root, "output");
  // Refused when the file is read, not after the run: the output is a file path.
  if (x.output.empty() || x.output.back() == '/' || std::filesystem::path(x.output).filename() == "." ||
      std::filesystem::path(x.output).filename() == "..")
    r.fail(root.get("output"), fmt::format("'output' must name a CSV file, got '{}'", x.output));
  // The cell limit is checked from the definition, before any stream is generated.
  const auto check_cells = [&](const toml::node* where, std::size_t cells) {
    if (cells > kMaxCells)
      r.fail(where, fmt::format("experiment {} has {} cells, more than the {} one run may hold; split it into several "
                                "experiments",
                                x.name, cells, kMaxCells));
  };
  if (x.kind != "pack" && x.kind != "grasp" && x.kind != "tidy")
    r.fail(root.get("kind"), fmt::format("unknown kind '{}': expected pack, grasp or tidy", x.kind));
  if (x.kind == "tidy") {
    TidyOptions& tidy = x.sweep.emplace<TidyOptions>();
    const toml::table& t = r.table(root, "tidy");
    r.only(t, {"objects", "scenes", "errors", "seed", "tray", "regrasp", "timing", "jobs", "scene", "planner", "draw", "jaw_length_mm", "jaw_mm",
               "clearance_mm", "max_opening_mm", "friction"},
           "[tidy]");
    tidy.gripper = r.gripper(t);
    if (t.get("scene")) {
      tidy.scene = beside(path, r.str(t, "scene"));  // a table of the user's
    }
    tidy.objects = r.str(t, "objects", "10");
    r.at(t, "objects", [&] { return parse_ranges(tidy.objects, 1, 60); });
    tidy.scenes = static_cast<int>(r.integer(t, "scenes", 1, 1, 100000));
    tidy.seed = static_cast<std::uint64_t>(r.integer(t, "seed", 1, 0, INT64_MAX));
    tidy.jobs = static_cast<int>(r.integer(t, "jobs", 0, 0, 1024));
    tidy.errors = parse_name_list(r.list(t, "errors", "none"));
    tidy.tray = r.str(t, "tray", "380x280");
    r.at(t, "tray", [&] { return parse_tray(tidy.tray, "tray"); });
    tidy.regrasp = r.boolean(t, "regrasp", true);
    tidy.planner = r.planner(t);
    tidy.draw = r.str(t, "draw", "");  // a folder, relative to the working folder like 'output'
    tidy.timing = r.boolean(t, "timing", true);
    tidy.out = x.output;
    check_cells(&t, static_cast<std::size_t>(tidy.scenes) * tidy.errors.size());
    return x;
  }
  if (x.kind == "grasp") {
    GraspOptions& grasp = x.sweep.emplace<GraspOptions>();
    const toml::table& g = r.table(root, "grasp");
    r.only(g, {"objects", "scene", "trials", "noise", "illumination", "shadow", "seed", "timing", "jobs", "planner", "draw", "jaw_length_mm", "jaw_mm",
               "clearance_mm", "max_opening_mm", "friction"},
           "[grasp]");
    grasp.gripper = r.gripper(g);
    grasp.objects = r.list(g, "objects", "paper");
    if (g.get("scene")) {
      if (g.get("objects")) r.fail(g.get("scene"), "give 'objects' or 'scene', not both");
      grasp.scene = beside(path, r.str(g, "scene"));
    }
    grasp.trials = static_cast<int>(r.integer(g, "trials", 100, 1, 1'000'000));
    grasp.seed = static_cast<std::uint64_t>(r.integer(g, "seed", 1, 0, INT64_MAX));
    grasp.jobs = static_cast<int>(r.integer(g, "jobs", 0, 0, 1024));
    grasp.noises.clear();
    if (const toml::node* n = g.get("noise")) {
      if (!n->is_array() || n->as_array()->empty()) r.fail(n, "'noise' must be a non-empty array of numbers");
      for (const auto& e : *n->as_array()) {
        const auto v = e.value<double>();
        if (!v || !(*v >= 0 && *v <= 50)) r.fail(&e, "'noise' values must be numbers in 0..50");
        grasp.noises.push_back(*v);
      }
    } else {
      grasp.noises = {2.0};
    }
    if (const toml::node* n = g.get("illumination")) {
      const auto v = n->value<double>();
      if (!v || !(*v >= 0 && *v <= 0.6)) r.fail(n, "'illumination' must be a number in 0..0.6");
      grasp.illumination = *v;
    }
    grasp.shadow = r.boolean(g, "shadow", true);
    grasp.planner = r.planner(g);
    grasp.draw = r.str(g, "draw", "");  // a PNG of the first trial
    grasp.timing = r.boolean(g, "timing", true);
    grasp.out = x.output;
    const std::size_t objects = grasp.objects == "paper" ? 6 : grasp.objects == "all" ? 32 : 1;  // upper bound
    check_cells(&g, objects * static_cast<std::size_t>(grasp.trials) * grasp.noises.size());
    return x;
  }

  const toml::table& inst = r.table(root, "instances");
  r.only(inst, {"classes", "problems", "stream_seeds", "order", "stream", "tray"}, "[instances]");
  // Either generated Bischoff-Ratcliff streams or the user's own stream file
  // (a path relative to the experiment file's folder, or absolute).
  const bool from_file = inst.get("stream") != nullptr;
  if (from_file) {
    for (const char* k : {"classes", "stream_seeds", "order"})
      if (inst.get(k)) r.fail(inst.get(k), fmt::format("'{}' applies to generated classes, not to a 'stream' file", k));
  } else if (inst.get("tray")) {
    r.fail(inst.get("tray"), "'tray' applies to a 'stream' file; generated classes use their container floor");
  }
  const auto classes = from_file ? std::vector<int>{} : r.at(inst, "classes", [&] { return parse_classes(r.list(inst, "classes")); });
  const std::string problem_list = r.str(inst, "problems", from_file ? "" : "1-100");
  const auto problems = problem_list.empty() ? std::vector<int>{}
                                             : r.at(inst, "problems", [&] { return parse_ranges(problem_list, 1, from_file ? 100000 : 100); });
  const std::string order = r.str(inst, "order", "shuffled");
  if (order != "shuffled" && order != "file") r.fail(inst.get("order"), "'order' must be shuffled or file");
  const std::vector<std::uint64_t> seeds = r.seeds(inst, "stream_seeds");
  for (int c : classes) x.classes.push_back(instances::BrClass::name(c));

  PackSweep& pack = x.sweep.emplace<PackSweep>();
  const toml::table& pk = r.table(root, "pack");
  r.only(pk, {"algorithms", "splits", "margins", "reference", "stop_at_first_reject", "timing", "validate", "trace", "jobs"},
         "[pack]");
  pack.algorithms = r.at(pk, "algorithms", [&] { return parse_algorithms(r.list(pk, "algorithms")); });
  pack.splits = r.at(pk, "splits", [&] { return parse_splits(r.list(pk, "splits", "maximal")); });
  pack.margins = r.at(pk, "margins", [&] { return parse_margins(r.list(pk, "margins", "none")); });
  pack.reference = r.boolean(pk, "reference", false);
  pack.stop_at_first_reject = r.boolean(pk, "stop_at_first_reject", false);
  pack.timing = r.boolean(pk, "timing", false);
  pack.validate = r.boolean(pk, "validate", false);
  pack.trace = r.boolean(pk, "trace", false);
  pack.jobs = static_cast<int>(r.integer(pk, "jobs", 0, 0, 1024));
  const std::size_t variants = pack.margins.size() * (pack.algorithms.size() * pack.splits.size() + (pack.reference ? 2 : 0));
  if (!from_file) check_cells(&pk, classes.size() * problems.size() * seeds.size() * variants);
  if (!make_streams) return x;
  if (from_file) {
    const std::string resolved = beside(path, r.str(inst, "stream"));
    const auto [tl, tw] = r.at(inst, "tray", [&] { return parse_tray(r.str(inst, "tray", "587x233"), "tray"); });
    auto all = instances::read_stream_csv_file(resolved, tl, tw);
    for (auto& s : all)
      if (problems.empty() || std::binary_search(problems.begin(), problems.end(), s.problem)) pack.streams.push_back(std::move(s));
    if (pack.streams.empty()) r.fail(inst.get("problems"), "'problems' selects no stream of " + resolved);
    check_cells(&pk, pack.streams.size() * variants);
    for (const auto& s : pack.streams)
      if (std::find(x.classes.begin(), x.classes.end(), s.label) == x.classes.end()) x.classes.push_back(s.label);
    return x;
  }
  for (std::uint64_t seed : seeds) {
    auto s = br_streams(classes, problems, order == "file" ? instances::StreamOrder::file : instances::StreamOrder::shuffled, seed);
    pack.streams.insert(pack.streams.end(), s.begin(), s.end());
  }
  return x;
}

}  // namespace graspack::experiment
