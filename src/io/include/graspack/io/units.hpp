#pragma once
// Millimetres as graspack reads and writes them: integer micrometres inside,
// decimal millimetres outside, so every length round-trips exactly.
#include <cstdint>
#include <string>
#include <string_view>

namespace graspack::io {

/// Micrometres as millimetres with at most three decimals and no trailing
/// zeros: 120000 -> "120", 120500 -> "120.5", -1 -> "-0.001".
std::string format_um_as_mm(std::int64_t um);

/// A decimal number of millimetres rounded to the nearest micrometre and
/// checked to lie in [lo_um, hi_um]; throws InputError naming `what`, file
/// and line (NaN, infinities and non-numbers included).
std::int64_t parse_mm_to_um(std::string_view field, std::int64_t lo_um, std::int64_t hi_um, const std::string& file,
                            long line, std::string_view what);

}  // namespace graspack::io
