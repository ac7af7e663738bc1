#pragma once
// Line-oriented reading of the text formats graspack consumes. Published copies
// of data files come with CRLF line ends, tabs or runs of spaces and a missing
// final newline; these helpers absorb all of that and keep line numbers for
// error messages.
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace graspack::io {

/// One physical line of a file, split into whitespace-separated fields.
struct Line {
  long number = 0;                       ///< 1-based line number in the file
  std::vector<std::string_view> fields;  ///< views into the owning TextFile
};

/// A whole file held in memory with its non-blank lines split into fields.
class TextFile {
 public:
  /// Reads `path` ("-" is standard input) with read_input() (read.hpp): an
  /// InputError when unreadable, a folder, binary (NUL bytes), larger than
  /// `max_bytes` or a FIFO that stays silent.
  static TextFile read(const std::string& path, std::size_t max_bytes = kDefaultMaxBytes);
  /// 256 MiB: fifty times the largest file graspack writes for the paper.
  static constexpr std::size_t kDefaultMaxBytes = std::size_t{256} << 20;
  /// Wraps text already in memory; `name` is used in error messages.
  static TextFile from_string(std::string name, std::string text);

  [[nodiscard]] const std::string& name() const noexcept { return name_; }
  [[nodiscard]] const std::string& text() const noexcept { return *text_; }
  /// Non-blank lines split on spaces and tabs (CR is stripped).
  [[nodiscard]] const std::vector<Line>& lines() const noexcept { return lines_; }
  /// Line number just past the last line, for "unexpected end of file".
  [[nodiscard]] long end_line() const noexcept { return end_line_; }

  /// Non-blank lines split on commas instead (for CSV); fields keep inner spaces.
  [[nodiscard]] std::vector<Line> csv_lines() const;

 private:
  TextFile(std::string name, std::string text);
  std::string name_;
  std::unique_ptr<std::string> text_;  // heap-held so the views survive moves
  std::vector<Line> lines_;
  long end_line_ = 1;
};

/// Parses a whole field as a base-10 integer in [lo, hi]; throws InputError
/// naming `what`, the file and line otherwise.
std::int64_t parse_int(std::string_view field, std::int64_t lo, std::int64_t hi, const std::string& file,
                       long line, std::string_view what);
/// Parses a whole field as a finite double in [lo, hi] (NaN and infinities are rejected).
double parse_double(std::string_view field, double lo, double hi, const std::string& file, long line,
                    std::string_view what);

}  // namespace graspack::io
