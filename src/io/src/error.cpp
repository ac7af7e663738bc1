#include "graspack/io/error.hpp"

#include <fmt/format.h>

namespace graspack::io {
namespace {
// fmt rather than operator+ : GCC 12 at -O3 raises a false -Wrestrict on the latter.
std::string compose(const std::string& file, long line, const std::string& message) {
  if (!file.empty() && line > 0) return fmt::format("{}:{}: {}", file, line, message);
  if (!file.empty()) return fmt::format("{}: {}", file, message);
  if (line > 0) return fmt::format("line {}: {}", line, message);
  return message;
}
}  // namespace

InputError::InputError(std::string file, long line, std::string message)
    : std::runtime_error(compose(file, line, message)),
      file_(std::move(file)), line_(line), message_(std::move(message)) {}

std::string one_line(std::string_view text) {
  std::string out;
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '\n') out += "\\n";
    else if (c == '\r') out += "\\r";
    else if (c == '\t') out += ' ';
    else if (u < 0x20 || u == 0x7f) out += fmt::format("\\x{:02x}", u);
    else out += c;
  }
  return out;
}

}  // namespace graspack::io
