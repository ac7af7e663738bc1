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

}  // namespace graspack::io
