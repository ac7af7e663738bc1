// A kind's keys as a command's flags (graspack/runner/keys.hpp): the
// flags given are kept as typed, by key name, for experiment_from_flags.
#include <fmt/format.h>

#include <map>
#include <sstream>
#include <string>

#include "commands.hpp"

namespace graspack::app {
void add_key_options(CLI::App& app, const std::vector<Key>& keys, const std::shared_ptr<FlagValues>& values) {
  std::map<std::string, CLI::Option*> by_flag;
  for (const Key& k : keys) {
    if (k.flag.empty()) continue;
    const std::string key(k.name), flags(k.flag);
    const std::string shown(k.flag_fallback.empty() ? k.fallback : k.flag_fallback);
    CLI::Option* o = nullptr;
    const bool negated = primary_flag(k).starts_with("--no-");
    if (k.type == KeyType::boolean && (negated || shown == "false" || shown.empty())) {
      o = app.add_flag_callback(flags, [values, key, negated] { (*values)[key] = negated ? "false" : "true"; }, help_line(k));
    } else {
      o = app.add_option_function<std::string>(flags, [values, key](const std::string& v) { (*values)[key] = v; }, help_line(k))
              ->type_name(std::string(metavar(k.type)));
      if (!shown.empty()) o->default_str(shown);
    }
    by_flag[std::string(primary_flag(k))] = o;
  }
  for (const Key& k : keys) {
    if (k.flag.empty() || k.excludes.empty()) continue;
    CLI::Option* o = by_flag.at(std::string(primary_flag(k)));
    std::istringstream others{std::string(k.excludes)};
    for (std::string other; others >> other;)
      if (const auto it = by_flag.find(other); it != by_flag.end()) o->excludes(it->second);
  }
}

}  // namespace graspack::app
