#include "graspack/runner/buildinfo.hpp"

#include <fmt/format.h>

#include <Eigen/Core>
#include <opencv2/core/utility.hpp>

#include "graspack/grasp/planner.hpp"
#include "graspack/validation/validator.hpp"
#include "graspack_buildinfo.hpp"

namespace graspack::runner {

BuildInfo build_info() {
  BuildInfo b{GRASPACK_VERSION, GRASPACK_GIT_COMMIT, GRASPACK_BUILD_TYPE, GRASPACK_COMPILER, {}};
  b.libraries = {
      {"Eigen", fmt::format("{}.{}.{}", EIGEN_WORLD_VERSION, EIGEN_MAJOR_VERSION, EIGEN_MINOR_VERSION)},
      {"CGAL", std::string(validation::cgal_version())},
      {"Ceres", std::string(grasp::ceres_version())},
      {"OpenCV", cv::getVersionString()},
      {"fmt", fmt::format("{}.{}.{}", FMT_VERSION / 10000, FMT_VERSION / 100 % 100, FMT_VERSION % 100)},
  };
  return b;
}

std::string version_text() {
  const BuildInfo b = build_info();
  std::string s = fmt::format("graspack {} (commit {}, {} build, {})\n", b.version, b.git_commit, b.build_type, b.compiler);
  for (const auto& [name, ver] : b.libraries) s += fmt::format("  {} {}\n", name, ver);
  return s;
}

}  // namespace graspack::runner
