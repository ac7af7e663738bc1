// The flag checks CLI11 lacks: ranges that refuse NaN (CLI::Range compares,
// and every comparison with NaN is false), seeds that do not wrap ("-1" and
// 2^64 are not seeds), switches that are 0 or 1.
#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <string>
#include <string_view>

#include "commands.hpp"

namespace graspack::app {

CLI::Validator finite_in(double lo, double hi) {
  return CLI::Validator(
      [lo, hi](std::string& v) {
        double x = 0;
        const auto [p, ec] = std::from_chars(v.data(), v.data() + v.size(), x);
        if (v.empty() || ec != std::errc() || p != v.data() + v.size() || !std::isfinite(x))
          return fmt::format("'{}' is not a finite number", v.substr(0, 40));
        if (x < lo || x > hi) return fmt::format("{} is outside {}..{}", v.substr(0, 40), lo, hi);
        return std::string();
      },
      fmt::format("NUMBER in [{} - {}]", lo, hi));
}

CLI::Validator seed_check() {
  return CLI::Validator(
      [](std::string& v) {
        std::uint64_t x = 0;
        const auto [p, ec] = std::from_chars(v.data(), v.data() + v.size(), x);
        if (v.empty() || v.front() == '-' || ec != std::errc() || p != v.data() + v.size())
          return fmt::format("'{}' is not a seed: an integer in 0..18446744073709551615", v.substr(0, 40));
        return std::string();
      },
      "SEED");
}

CLI::Validator zero_or_one() {
  return CLI::Validator(
      [](std::string& v) {
        if (v == "0" || v == "1" || v == "true" || v == "false") return std::string();
        return fmt::format("'{}': expected 1 (on) or 0 (off)", v.substr(0, 40));
      },
      "0|1");
}


}  // namespace graspack::app
