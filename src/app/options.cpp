#include "options.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <set>
#include <stdexcept>
#include <string_view>

namespace graspack::app {
namespace {
int to_int(std::string_view s, const std::string& whole) {
  int v = 0;
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || ec != std::errc() || p != s.data() + s.size())
    throw std::invalid_argument(fmt::format("bad range list '{}': '{}' is not an integer", whole, s));
  return v;
}
}  // namespace

std::vector<int> parse_ranges(const std::string& text, int lo, int hi) {
  std::set<int> out;
  std::string_view rest(text);
  if (rest.empty()) throw std::invalid_argument("empty range list");
  while (true) {
    const auto comma = rest.find(',');
    const std::string_view part = rest.substr(0, comma);
    const auto dash = part.find('-');
    const int a = to_int(part.substr(0, dash), text);
    const int b = dash == std::string_view::npos ? a : to_int(part.substr(dash + 1), text);
    if (a > b) throw std::invalid_argument(fmt::format("bad range '{}' in '{}': start after end", part, text));
    if (a < lo || b > hi)
      throw std::invalid_argument(fmt::format("range '{}' in '{}' is outside {}..{}", part, text, lo, hi));
    for (int v = a; v <= b; ++v) out.insert(v);
    if (comma == std::string_view::npos) break;
    rest.remove_prefix(comma + 1);
  }
  return {out.begin(), out.end()};
}

}  // namespace graspack::app
