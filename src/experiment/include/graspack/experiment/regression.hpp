#pragma once
// The regression set (graspack regress): instances/regression/streams.csv
// packed by every registered algorithm with and without margins, and
// instances/regression/scenes/*.json grasped by every registered planner.
#include <map>
#include <string>
#include <tuple>
#include <vector>

#include "graspack/io/atomic_file.hpp"

namespace graspack::experiment {

/// (kind, case, variant, quantity): e.g. ("pack", "BR1-1-1", "bestfitDist/gripper", "exact_density").
using RegressionKey = std::tuple<std::string, std::string, std::string, std::string>;
using RegressionValues = std::map<RegressionKey, std::string>;

/// Every value of the stored instances in `dir`, computed now.
RegressionValues compute_regression(const std::string& dir);
/// The expected values (kind,case,variant,quantity,value CSV); throws io::InputError.
RegressionValues read_regression(const std::string& path);
/// The expected file's text for `values`.
std::string regression_csv(const RegressionValues& values);
/// One line per new, changed or missing value.
std::vector<std::string> regression_differences(const RegressionValues& expected, const RegressionValues& now);

}  // namespace graspack::experiment
