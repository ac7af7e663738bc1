#pragma once
// Loading plugins (graspack/plugin/plugin.hpp) and telling which
// algorithms came from outside graspack: every sidecar lists them.
#include <string>
#include <vector>

namespace graspack::runner {

/// Loads the plugin at `path` and registers what it brings. Throws
/// io::InputError("PATH: ...") when it is not readable, not a shared
/// library, has no entry point, was built against another graspack (its ABI
/// stamp), or registers a name that is taken. Loading the same file twice
/// is a no-op.
void load_plugin(const std::string& path);

/// One algorithm, objective or planner registered at run time.
struct External {
  std::string kind;     ///< "objective", "algorithm", "planner"
  std::string name, version, origin;
};
/// Everything registered from outside graspack (plugins, a program of one's own), in order.
std::vector<External> registered_externals();

}  // namespace graspack::runner
