#pragma once
// Reading experiment files (TOML) — private to the experiment library. Each
// kind of experiment reads its own section with these helpers (its
// read_sweep() lives beside its runner); definition.cpp reads what all kinds
// share and picks the kind's reader from the Sweep variant.
#include <fmt/format.h>

#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <toml++/toml.h>
#include <vector>

#include "graspack/runner/cells.hpp"
#include "graspack/experiment/definition.hpp"
#include "graspack/runner/keys.hpp"
#include "graspack/grasp/grasp_planner.hpp"
#include "graspack/instances/stream.hpp"
#include "graspack/io/error.hpp"

namespace graspack::experiment {

// 100 seeds x 700 BR streams is 70,000 streams, some 7 million items in memory.
inline constexpr std::size_t kMaxStreamSeeds = 100;

class TomlReader {
 public:
  explicit TomlReader(std::string file) : file_(std::move(file)) {}
  /// A definition made from a command's flags (definition_from_flags): errors
  /// name the flag a line came from instead of the line.
  TomlReader(std::string file, const std::map<long, runner::FlagOfLine>* flags) : file_(std::move(file)), flags_(flags) {}

  [[noreturn]] void fail(const toml::node* n, const std::string& msg) const {
    const long line = n ? static_cast<long>(n->source().begin.line) : 0;
    if (!flags_) throw io::InputError(file_, line, msg);
    const auto it = flags_->find(line);
    if (it == flags_->end()) throw io::InputError("", 0, msg);
    // "'bound_nodes' must be ..." reads "--bound-nodes must be ...".
    const std::string key = "'" + it->second.key + "'";
    const auto at = msg.find(key);
    if (at == 0 && msg.compare(key.size(), 2, ": ") == 0) throw io::InputError("", 0, it->second.flag + msg.substr(key.size()));
    if (at != std::string::npos) throw io::InputError("", 0, msg.substr(0, at) + it->second.flag + msg.substr(at + key.size()));
    throw io::InputError("", 0, it->second.flag + ": " + msg);
  }
  void only(const toml::table& t, const std::set<std::string>& allowed, const std::string& where) const {
    for (const auto& [k, v] : t)
      if (!allowed.count(std::string(k.str())))
        fail(&v, fmt::format("unknown key '{}' in {}", k.str(), where));
  }
  /// Refuses keys of `t` that `keys` does not give `section`.
  void only_keys(const toml::table& t, const std::vector<runner::Key>& keys, std::string_view section) const {
    std::set<std::string> allowed;
    for (const runner::Key& k : keys)
      if (k.section == section) allowed.insert(std::string(k.name));
    only(t, allowed, section.empty() ? std::string("the experiment") : fmt::format("[{}]", section));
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
  /// One registered planner or several (a string or an array of names), as
  /// a comma list; "all" is every registered planner; "hough" when absent.
  std::string planner_list(const toml::table& t) const {
    const std::string text = list(t, "planner", "hough");
    if (text == "all") return grasp::grasp_planner_names(",");
    for (const std::string& p : runner::parse_name_list(text)) {
      try {
        (void)grasp::make_grasp_planner(p);
      } catch (const std::invalid_argument& e) {
        fail(t.get("planner"), std::string("'planner': ") + e.what());
      }
    }
    return text;
  }
  /// A non-empty array of numbers in [lo, hi], or `fallback` when the key is absent.
  std::vector<double> numbers(const toml::table& t, const char* key, std::vector<double> fallback, double lo,
                              double hi) const {
    const toml::node* n = t.get(key);
    if (!n) return fallback;
    if (!n->is_array() || n->as_array()->empty()) fail(n, fmt::format("'{}' must be a non-empty array of numbers", key));
    std::vector<double> out;
    for (const auto& e : *n->as_array()) {
      const auto v = e.value<double>();
      if (!v || !(*v >= lo && *v <= hi)) fail(&e, fmt::format("'{}' values must be numbers in {}..{}", key, lo, hi));
      out.push_back(*v);
    }
    return out;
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
  const std::map<long, runner::FlagOfLine>* flags_ = nullptr;
};

// A file an experiment names lies beside the experiment file unless the
// path is absolute; inline JSON ('{...}') and "" are kept as they are.
inline std::string beside(const std::string& experiment_file, const std::string& ref) {
  if (ref.empty() || ref.front() == '{' || std::filesystem::path(ref).is_absolute()) return ref;
  return (std::filesystem::path(experiment_file).parent_path() / ref).string();
}

/// What a kind's reader gets: the helpers, the file's root table, and the
/// experiment read so far (name, output, file; `classes` to fill).
struct SweepReader {
  const TomlReader& r;
  const toml::table& root;
  Experiment& x;
  bool make_streams = true;  ///< false: check the definition without generating streams (fuzzing)
  /// A path the file names, relative to the experiment file (see beside()).
  [[nodiscard]] std::string beside(const std::string& ref) const { return experiment::beside(x.file, ref); }
  /// Refuses more than kMaxCells cells, at `where`, before any work.
  void check_cells(const toml::node* where, std::size_t cells) const {
    if (cells > runner::kMaxCells)
      r.fail(where, fmt::format("experiment {} has {} cells, more than the {} one run may hold; split it into several "
                                "experiments",
                                x.name, cells, runner::kMaxCells));
  }
};

/// The gripper keys of [grasp] and [tidy] (SweepReader::gripper reads them),
/// in a kind's section: one list, so the two kinds cannot drift apart.
inline std::vector<runner::Key> gripper_keys(std::string_view section) {
  using T = runner::KeyType;
  return {
      {section, "jaw_length_mm", "--jaw-length-mm", T::number, "mm", "20", "Jaw length along the object's edge"},
      {section, "jaw_mm", "--jaw-mm", T::number, "mm", "8", "Jaw thickness, across the closing direction"},
      {section, "clearance_mm", "--clearance-mm", T::number, "mm", "2", "Room left beside each jaw for positioning error"},
      {section, "max_opening_mm", "--max-opening-mm", T::number, "mm", "110", "Largest distance between the open jaws"},
      {section, "friction", "--friction", T::number, "", "0.4", "Jaw-object Coulomb friction coefficient (0..2)"},
  };
}


}  // namespace graspack::experiment
