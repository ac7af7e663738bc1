#pragma once
// Small parsers for command-line values that CLI11 does not know.
#include <string>
#include <vector>

namespace graspack::app {

/// Parses "1-100", "3", "1-5,7,9-10" into a sorted list without duplicates,
/// each within [lo, hi]. Throws std::invalid_argument naming the bad part.
std::vector<int> parse_ranges(const std::string& text, int lo, int hi);

}  // namespace graspack::app
