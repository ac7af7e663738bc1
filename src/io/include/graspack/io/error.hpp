#pragma once
// Errors about input that a user can fix: they name the file, the line and the
// problem, so `main` can print them as one line and exit non-zero.
#include <stdexcept>
#include <string>
#include <string_view>

namespace graspack::io {

/// Malformed or out-of-range input. `what()` reads "FILE:LINE: MESSAGE"
/// (LINE omitted when 0, FILE omitted when empty).
class InputError : public std::runtime_error {
 public:
  InputError(std::string file, long line, std::string message);
  [[nodiscard]] const std::string& file() const noexcept { return file_; }
  [[nodiscard]] long line() const noexcept { return line_; }
  [[nodiscard]] const std::string& message() const noexcept { return message_; }

 private:
  std::string file_;
  long line_;
  std::string message_;
};

/// A message as one line: line breaks and other control characters escaped,
/// so a user's string (a label with a newline) cannot split an error line.
[[nodiscard]] std::string one_line(std::string_view text);

}  // namespace graspack::io
