// The metadata sidecar written beside every result CSV.
#include <tbb/task_arena.h>

#include <ctime>
#include <fstream>
#include <nlohmann/json.hpp>

#include <sys/stat.h>

#include "graspack/runner/buildinfo.hpp"
#include "graspack/io/atomic_file.hpp"
#include "graspack/runner/metadata.hpp"
#include "graspack/runner/plugins.hpp"

namespace graspack::runner {

std::string metadata_path(const std::string& csv_path) {
  const auto dot = csv_path.rfind(".csv");
  return (dot != std::string::npos && dot + 4 == csv_path.size() ? csv_path.substr(0, dot) : csv_path) + ".meta.json";
}

namespace {
std::vector<std::string>& command_line_store() {
  static std::vector<std::string> argv;
  return argv;
}

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      if (colon != std::string::npos) return line.substr(line.find_first_not_of(' ', colon + 1));
    }
  return "unknown";
}
}  // namespace

std::string sidecar_for(const std::string& csv_path) {
  if (csv_path.empty() || csv_path == "-") return "";
  struct stat st {};
  if (::stat(csv_path.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) return "";
  return metadata_path(csv_path);
}

void add_sidecar(io::OutputSet& outputs, const std::string& csv_path, const std::string& what, double wall_seconds) {
  outputs.add(sidecar_for(csv_path), metadata_json(what, "command line", 1, wall_seconds));
}

void set_command_line(std::vector<std::string> argv) { command_line_store() = std::move(argv); }
const std::vector<std::string>& command_line() { return command_line_store(); }

std::string metadata_json(const std::string& experiment, const std::string& config_file, int threads,
                          double wall_seconds) {
  const BuildInfo b = build_info();
  nlohmann::ordered_json j;
  j["experiment"] = experiment;
  j["config"] = config_file;
  j["command_line"] = command_line();
  j["graspack_version"] = b.version;
  j["git_commit"] = b.git_commit;
  j["build_type"] = b.build_type;
  j["compiler"] = b.compiler;
  nlohmann::ordered_json libs;
  for (const auto& [n, v] : b.libraries) libs[n] = v;
  j["libraries"] = libs;
  j["host_cpu"] = cpu_model();
  j["hardware_threads"] = tbb::this_task_arena::max_concurrency();
  j["threads"] = threads;
  const std::time_t now = std::time(nullptr);
  char date[32];
  std::strftime(date, sizeof date, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  j["date_utc"] = date;
  j["wall_seconds"] = wall_seconds;
  // What came from outside graspack, so a result names the code that made it.
  if (const auto ext = registered_externals(); !ext.empty()) {
    nlohmann::ordered_json list = nlohmann::ordered_json::array();
    for (const External& e : ext) list.push_back({{"kind", e.kind}, {"name", e.name}, {"version", e.version}, {"origin", e.origin}});
    j["external"] = list;
  }
  return j.dump(2) + "\n";
}

}  // namespace graspack::runner
