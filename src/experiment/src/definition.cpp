#include "graspack/experiment/definition.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <set>
#include <toml++/toml.h>
#include <tuple>
#include <utility>
#include <variant>

#include "graspack/core/prng.hpp"
#include "graspack/grasp/grasp_planner.hpp"
#include "graspack/instances/br_generator.hpp"
#include "graspack/io/error.hpp"
#include "graspack/io/text.hpp"
#include "graspack/runner/cells.hpp"
#include "graspack/runner/options.hpp"
#include "graspack/runner/plugins.hpp"
#include "sweep_reader.hpp"

namespace graspack::experiment {
using namespace graspack::runner;  // the kinds run on the runner
namespace {

/// The reader of the kind named `kind`: the Sweep alternative whose `kind`
/// matches, read by its read_sweep(); so a new kind is a new alternative.
template <std::size_t I = 0>
void read_kind(const std::string& kind, const SweepReader& in, Sweep& out) {
  if constexpr (I < std::variant_size_v<Sweep>) {
    using T = std::variant_alternative_t<I, Sweep>;
    if (kind == T::kind) {
      out = read_sweep(std::type_identity<T>{}, in);
      return;
    }
    read_kind<I + 1>(kind, in, out);
  } else {
    constexpr std::size_t n = std::variant_size_v<Sweep>;
    std::string known;  // "pack, grasp or tidy"
    [&]<std::size_t... K>(std::index_sequence<K...>) {
      ((known += (K == 0 ? "" : K + 1 == n ? " or " : ", ") + std::string(std::variant_alternative_t<K, Sweep>::kind)), ...);
    }(std::make_index_sequence<n>{});
    in.r.fail(in.root.get("kind"), fmt::format("unknown kind '{}': expected {}", kind, known));
  }
}

}  // namespace

const std::vector<KindInfo>& experiment_kind_infos() {
  static const std::vector<KindInfo> kinds = []<std::size_t... K>(std::index_sequence<K...>) {
    return std::vector<KindInfo>{KindInfo{std::variant_alternative_t<K, Sweep>::kind, std::variant_alternative_t<K, Sweep>::about,
                                          sweep_help(std::type_identity<std::variant_alternative_t<K, Sweep>>{}),
                                          []() -> const std::vector<Key>& {
                                            return sweep_keys(std::type_identity<std::variant_alternative_t<K, Sweep>>{});
                                          }}...};
  }(std::make_index_sequence<std::variant_size_v<Sweep>>{});
  return kinds;
}

std::vector<std::string> experiment_kinds() {
  std::vector<std::string> out;
  for (const KindInfo& k : experiment_kind_infos()) out.emplace_back(k.name);
  return out;
}

const std::vector<Key>& common_keys() {
  using T = KeyType;
  static const std::vector<Key> keys = {
      {"", "name", "", T::text, "", "", "The experiment's name: letters, digits, '_', '-', '.'; the CSV's first column"},
      {"", "description", "", T::text, "", "", "One line on what it measures"},
      {"", "kind", "", T::text, "", "", "pack, grasp, tidy or model: which section it reads and how it runs"},
      {"", "output", "--out", T::path, "", "", "The CSV it writes (relative to the working folder); NAME.meta.json goes beside it"},
      {"", "plugins", "--plugin", T::list, "", "", "Shared libraries of one's own algorithms it loads first (relative to the file)"},
  };
  return keys;
}

Experiment experiment_from_flags(const std::string& kind, const FlagValues& given) {
  const auto& kinds = experiment_kind_infos();
  const auto it = std::find_if(kinds.begin(), kinds.end(), [&](const KindInfo& k) { return k.name == kind; });
  if (it == kinds.end()) throw std::logic_error("experiment_from_flags: no kind " + kind);
  std::map<long, FlagOfLine> flags;
  const std::string text = definition_from_flags(kind, it->keys(), given, &flags);
  return parse_experiment(text, "", true, &flags);
}

ExperimentRun run_experiment_file(const std::string& file, const std::string& out, RunControl control, std::string* path) {
  const std::string text = io::TextFile::read(file, std::size_t{1} << 20).text();
  const Experiment x = parse_experiment(text, file);
  control.config = file;
  // What is computed is the definition itself; the output, the threads and the shard do not change a row.
  *path = shard_path(out.empty() ? x.output : out, control.shard);
  // Code from outside graspack computes too: its names and versions are part of what is computed.
  std::string what = text;
  for (const External& e : registered_externals()) what += fmt::format("\n{}:{}:{}", e.kind, e.name, e.version);
  return run_experiment(x, *path, control, fmt::format("{}:{:016x}", x.name, core::fnv1a64(what)));
}

Experiment read_experiment(const std::string& path) {
  return parse_experiment(io::TextFile::read(path, std::size_t{1} << 20).text(), path);
}

Experiment parse_experiment(const std::string& text, const std::string& path, bool make_streams,
                            const std::map<long, FlagOfLine>* flags) {
  toml::table root;
  try {
    root = toml::parse(text, path);
  } catch (const toml::parse_error& e) {
    throw io::InputError(path, static_cast<long>(e.source().begin.line), std::string(e.description()));
  }
  const TomlReader r(path, flags);
  Experiment x;
  x.file = path;
  std::set<std::string> keys = {"name", "description", "kind", "output", "instances", "plugins"};
  std::apply([&](auto... kinds) { (keys.insert(std::string(kinds)), ...); },
             []<std::size_t... K>(std::index_sequence<K...>) {
               return std::tuple{std::variant_alternative_t<K, Sweep>::kind...};
             }(std::make_index_sequence<std::variant_size_v<Sweep>>{}));
  r.only(root, keys, "the experiment");
  x.name = r.str(root, "name");
  if (!instances::is_valid_label(x.name)) r.fail(root.get("name"), "'name' may hold only letters, digits, '_', '-', '.'");
  x.description = r.str(root, "description", "");
  x.kind = r.str(root, "kind");
  x.output = r.str(root, "output");
  // Refused when the file is read, not after the run: the output is a file path.
  if (x.output.empty() || x.output.back() == '/' || std::filesystem::path(x.output).filename() == "." ||
      std::filesystem::path(x.output).filename() == "..")
    r.fail(root.get("output"), fmt::format("'output' must name a CSV file, got '{}'", x.output));
  // Plugins first: the sweep may name what they bring.
  if (const toml::node* n = root.get("plugins")) {
    if (!n->is_array()) r.fail(n, "'plugins' must be an array of shared library paths");
    for (const auto& e : *n->as_array()) {
      if (!e.is_string() || e.as_string()->get().empty()) r.fail(&e, "'plugins' must be an array of shared library paths");
      const std::filesystem::path lib(e.as_string()->get());
      x.plugins.push_back(lib.is_absolute() ? lib.string() : (std::filesystem::path(path).parent_path() / lib).string());
      if (make_streams) {
        try {
          load_plugin(x.plugins.back());
        } catch (const io::InputError& err) {
          r.fail(&e, fmt::format("'plugins': {}", err.what()));
        }
      }
    }
  }
  read_kind(x.kind, SweepReader{r, root, x, make_streams}, x.sweep);
  return x;
}

}  // namespace graspack::experiment
