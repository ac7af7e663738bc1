#pragma once
// What is registered, as a table: `graspack list`, the docs' generated lists
// and Python read the registries through this one place.
#include <string>
#include <vector>

namespace graspack::experiment {

struct Listing {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
};

/// The registered `what`: "algorithms", "objectives" (the algorithms of the
/// paper's family), "planners" or "kinds" (of experiment), built in and
/// loaded, in registry order. Throws std::invalid_argument for another `what`.
Listing list_registered(const std::string& what);

/// The listing as aligned text columns, CSV or JSON (an array of objects).
std::string format_listing(const Listing& l, const std::string& format);

}  // namespace graspack::experiment
