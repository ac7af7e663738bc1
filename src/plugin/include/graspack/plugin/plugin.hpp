#pragma once
// Writing a plugin: a shared library that brings objectives, packing
// algorithms or grasp planners of one's own to graspack's command line and
// experiment files (`graspack --plugin lib.so ...`, `plugins = ["lib.so"]`).
// Build it against the installed graspack (find_package(graspack), link
// graspack::plugin and graspack::packing and/or graspack::grasp) and give it
// one entry point:
//
//   #include "graspack/plugin/plugin.hpp"
//   void register_mine(graspack::plugin::PluginHost& host) {
//     host.objective("contact", my_objective, "contact perimeter", "1.0");
//   }
//   GRASPACK_PLUGIN(register_mine)
//
// Register through `host`, never by calling the registries directly: the
// plugin holds its own copy of graspack's static libraries, and only the
// host's registries are the ones the command line reads.
#include <functional>
#include <memory>
#include <string>

#include "graspack/packing/algorithm.hpp"
#include "graspack/packing/objective.hpp"
#include "graspack/plugin/plugin_abi.hpp"

namespace graspack::grasp {
class GraspPlanner;  // graspack/grasp/grasp_planner.hpp: a planner plugin includes it
}

namespace graspack::plugin {

/// The host's registries, handed to a plugin's entry point. Each call throws
/// std::invalid_argument when the name is taken or not a label; the loader
/// then refuses the plugin.
class PluginHost {
 public:
  virtual ~PluginHost() = default;
  virtual void objective(const std::string& name, packing::ObjectivePtr objective, const std::string& summary,
                         const std::string& version) = 0;
  virtual void algorithm(const packing::AlgorithmSpec& spec, packing::EngineFactory make) = 0;
  virtual void planner(const std::string& name, std::function<std::unique_ptr<grasp::GraspPlanner>()> make,
                       const std::string& summary, const std::string& version) = 0;
};

}  // namespace graspack::plugin

/// Defines the plugin's two entry points: its ABI stamp and its registration.
#define GRASPACK_PLUGIN(register_function)                                                     \
  extern "C" const char* graspack_plugin_abi() { return GRASPACK_PLUGIN_ABI; }                 \
  extern "C" void graspack_plugin_register(graspack::plugin::PluginHost& host) { register_function(host); }
