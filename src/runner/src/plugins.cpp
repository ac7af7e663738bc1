#include "graspack/runner/plugins.hpp"

#include <dlfcn.h>
#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <set>
#include <stdexcept>

#include "graspack/grasp/grasp_planner.hpp"
#include "graspack/plugin/plugin.hpp"
#include "graspack/io/error.hpp"

namespace graspack::runner {
namespace {

// The host side of PluginHost: the registries of this process, each entry
// marked with the plugin it came from.
class Host final : public plugin::PluginHost {
 public:
  explicit Host(std::string origin) : origin_(std::move(origin)) {}
  void objective(const std::string& name, packing::ObjectivePtr objective, const std::string& summary,
                 const std::string& version) override {
    packing::set_origin(packing::register_objective(name, std::move(objective), summary, version), origin_);
  }
  void algorithm(const packing::AlgorithmSpec& spec, packing::EngineFactory make) override {
    packing::AlgorithmSpec s = spec;
    s.origin = origin_;
    (void)packing::register_algorithm(s, std::move(make));
  }
  void planner(const std::string& name, std::function<std::unique_ptr<grasp::GraspPlanner>()> make, const std::string& summary,
               const std::string& version) override {
    grasp::register_planner(name, std::move(make), summary, version, origin_);
  }

 private:
  std::string origin_;
};

using AbiFn = const char* (*)();
using RegisterFn = void (*)(plugin::PluginHost&);

std::string dl_error() {
  const char* e = ::dlerror();
  return e ? e : "unknown error";
}


}  // namespace

void load_plugin(const std::string& path) {
  static std::mutex mutex;
  static std::set<std::string> loaded;
  const std::lock_guard lock(mutex);
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) throw io::InputError(path, 0, fmt::format("cannot read the plugin: {}", std::strerror(errno)));
  if (!S_ISREG(st.st_mode)) throw io::InputError(path, 0, "a plugin must be a shared library file");
  if (::access(path.c_str(), R_OK) != 0) throw io::InputError(path, 0, fmt::format("cannot read the plugin: {}", std::strerror(errno)));
  std::error_code ec;
  const std::string canonical = std::filesystem::canonical(path, ec).string();
  if (loaded.count(canonical)) return;
  // A path without a slash would make dlopen search the library path.
  const std::string where = path.find('/') == std::string::npos ? "./" + path : path;
  void* handle = ::dlopen(where.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) throw io::InputError(path, 0, fmt::format("not a shared library graspack can load ({})", io::one_line(dl_error())));
  const auto abi = reinterpret_cast<AbiFn>(::dlsym(handle, "graspack_plugin_abi"));
  const auto reg = reinterpret_cast<RegisterFn>(::dlsym(handle, "graspack_plugin_register"));
  if (!abi || !reg) {
    ::dlclose(handle);
    throw io::InputError(path, 0, "no graspack entry point (define one with GRASPACK_PLUGIN, graspack/plugin/plugin.hpp)");
  }
  const std::string stamp = abi() ? abi() : "";
  if (stamp != GRASPACK_PLUGIN_ABI) {
    ::dlclose(handle);
    throw io::InputError(path, 0, fmt::format("built against '{}', this is '{}': rebuild the plugin against this graspack",
                                              stamp.substr(0, 80), GRASPACK_PLUGIN_ABI));
  }
  Host host(canonical.empty() ? path : canonical);
  try {
    reg(host);
  } catch (const std::exception& e) {
    // What it registered before the failure stays: the command stops here anyway.
    throw io::InputError(path, 0, fmt::format("the plugin's registration failed: {}", io::one_line(e.what())));
  }
  loaded.insert(canonical);  // never closed: its code runs until the process ends
}

std::vector<External> registered_externals() {
  std::vector<External> out;
  for (const packing::Algorithm a : packing::all_algorithms()) {
    const auto& i = a.info();
    if (i.builtin) continue;
    out.push_back({i.takes_policies ? "objective" : "algorithm", std::string(i.name), std::string(i.version), std::string(i.origin)});
  }
  for (const grasp::PlannerInfo& p : grasp::grasp_planners())
    if (!p.builtin) out.push_back({"planner", std::string(p.name), std::string(p.version), std::string(p.origin)});
  return out;
}

}  // namespace graspack::runner
