#pragma once
// Parsers for the values that flags and experiment files share (ranges,
// classes, trays, algorithm and margin lists, grippers): one meaning of
// "BR1-BR7" or "587x233" wherever it is written.
#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "graspack/instances/stream.hpp"
#include "graspack/packing/online_packer.hpp"

namespace graspack::runner {

/// Runs `f`, prefixing the message of its std::invalid_argument with `what`
/// (the flag or key the text came from): "--class: unknown instance class ...".
template <typename F>
auto naming(const std::string& what, F f) {
  try {
    return f();
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(what + ": " + e.what());
  }
}

/// Parses "1-100", "3", "1-5,7,9-10" into a sorted list without duplicates,
/// each within [lo, hi]. Throws std::invalid_argument naming the bad part.
std::vector<int> parse_ranges(const std::string& text, int lo, int hi);
/// The same, with errors prefixed by the flag or key they came from.
std::vector<int> parse_ranges(const std::string& text, int lo, int hi, const std::string& what);

/// "a, b,,c" -> {"a", "b", "c"}: comma list, spaces and empty entries dropped.
std::vector<std::string> parse_name_list(const std::string& text);
/// "1,2,4" -> numbers in [lo, hi]; throws std::invalid_argument naming `flag`.
std::vector<double> parse_number_list(const std::string& s, double lo, double hi, const char* flag);

/// "BR1-BR7", "BR3", "BR1,BR5" -> class numbers.
std::vector<int> parse_classes(const std::string& text);
/// The same, with errors prefixed by the flag or key they came from.
std::vector<int> parse_classes(const std::string& text, const std::string& what);
/// Streams of the given classes and problems.
std::vector<instances::ItemStream> br_streams(const std::vector<int>& classes, const std::vector<int>& problems,
                                              instances::StreamOrder order, std::uint64_t seed);
/// Throws std::invalid_argument (naming `prefix` + the field) unless the
/// gripper is physical: jaws and opening positive, clearance >= 0, friction in 0..2.
void check_gripper(const packing::Gripper& g, const std::string& prefix);
/// The gripper's fields in one token, for run identities.
std::string gripper_key(const packing::Gripper& g);
/// "LxW" in millimetres (decimals allowed) as micrometres; errors name `what`.
std::pair<std::int64_t, std::int64_t> parse_tray(const std::string& text, const std::string& what = "--tray");
/// Comma list of names, or all / paper / baselines (from the packing registry).
std::vector<packing::Algorithm> parse_algorithms(const std::string& text);
std::vector<packing::SplitRule> parse_splits(const std::string& text);
/// Comma list of none / gripper / J/C/S.
std::vector<packing::Margins> parse_margins(const std::string& text);
/// "paper,shared,jaws" (graspack/packing/online_packer.hpp, MarginPolicy).
std::vector<packing::MarginPolicy> parse_policies(const std::string& text);
/// "fixed" (jaws across the shorter side), "free" (per placement, either pair of sides that fits the gripper).
std::vector<bool> parse_jaw_axes(const std::string& text);
packing::Margins parse_margin_values(double jaw, double clearance, double safety);

}  // namespace graspack::runner
