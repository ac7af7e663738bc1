#pragma once
// What was built, with what: printed by `graspack --version` and recorded
// beside every result file so a run can be reproduced.
#include <string>
#include <vector>
#include <utility>

namespace graspack::runner {

struct BuildInfo {
  std::string version, git_commit, build_type, compiler;
  std::vector<std::pair<std::string, std::string>> libraries;  ///< name, version
};

BuildInfo build_info();
std::string version_text();

}  // namespace graspack::runner
