#include "graspack/io/units.hpp"

#include <fmt/format.h>

#include <cmath>

#include "graspack/io/error.hpp"
#include "graspack/io/text.hpp"

namespace graspack::io {

std::string format_um_as_mm(std::int64_t um) {
  const bool neg = um < 0;
  const std::uint64_t a = neg ? 0 - static_cast<std::uint64_t>(um) : static_cast<std::uint64_t>(um);
  std::string s = fmt::format("{}{}", neg ? "-" : "", a / 1000);
  if (const std::uint64_t frac = a % 1000; frac != 0) {
    std::string f = fmt::format("{:03}", frac);
    while (f.back() == '0') f.pop_back();
    s += "." + f;
  }
  return s;
}

std::int64_t parse_mm_to_um(std::string_view field, std::int64_t lo_um, std::int64_t hi_um, const std::string& file,
                            long line, std::string_view what) {
  // Doubles hold every micrometre up to 2^53 um exactly, far beyond the 1 km limit.
  const double mm = parse_double(field, -1e12, 1e12, file, line, what);
  const auto um = static_cast<std::int64_t>(std::llround(mm * 1000.0));
  if (um < lo_um || um > hi_um)
    throw InputError(file, line,
                     fmt::format("{}: {} mm is outside {}..{} mm", what, field, format_um_as_mm(lo_um), format_um_as_mm(hi_um)));
  return um;
}

}  // namespace graspack::io
