#pragma once
// Tidy CSV: one header line, one observation per row, no quoting (graspack's
// fields never hold commas; labels are checked by the writer). Numbers are
// written with fmt's shortest round-trip form, so the same values give the
// same bytes on every platform.
#include <fmt/format.h>

#include <cstdint>
#include <ostream>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "graspack/io/text.hpp"

namespace graspack::io {

/// One CSV line (no newline) of already formatted cells; a cell holding a
/// comma, quote or line break is quoted with its quotes doubled (RFC 4180),
/// as the reader below expects.
std::string csv_line(const std::vector<std::string>& cells);
/// Appends one field to a line, quoted when it must be.
void append_csv_field(std::string& line, std::string_view field);

class CsvWriter {
 public:
  CsvWriter(std::ostream& out, std::vector<std::string> header);

  /// Writes one row; the number of values must match the header.
  template <typename... Ts>
  void row(const Ts&... values) {
    static_assert(sizeof...(Ts) > 0);
    if (sizeof...(Ts) != columns_) throw_arity(sizeof...(Ts));
    line_.clear();
    bool first = true;
    ((append(values, first)), ...);
    line_ += '\n';
    out_ << line_;
  }

  /// Writes one row of already formatted cells.
  void row_cells(const std::vector<std::string>& cells);

  /// Formats a value as row() would (bool as 0/1, numbers shortest round-trip).
  template <typename T>
  static std::string cell(const T& v) {
    if constexpr (std::is_convertible_v<T, std::string_view>) return std::string(std::string_view(v));
    else if constexpr (std::is_same_v<T, bool>) return v ? "1" : "0";
    else return fmt::format("{}", v);
  }

  [[nodiscard]] std::size_t columns() const noexcept { return columns_; }

 private:
  template <typename T>
  void append(const T& v, bool& first) {
    if (!first) line_ += ',';
    first = false;
    if constexpr (std::is_convertible_v<T, std::string_view>) {
      append_csv_field(line_, std::string_view(v));
    } else if constexpr (std::is_same_v<T, bool>) {
      line_ += v ? "1" : "0";
    } else {
      fmt::format_to(std::back_inserter(line_), "{}", v);
    }
  }
  [[noreturn]] void throw_arity(std::size_t got) const;

  std::ostream& out_;
  std::size_t columns_;
  std::string line_;
};

/// A CSV file read whole: the header names the columns, rows keep line numbers.
/// Parsed by libcsv (RFC 4180: quoted fields with commas, doubled quotes and
/// line breaks), with a leading UTF-8 byte-order mark dropped, CRLF line ends,
/// blank lines skipped and spaces around unquoted fields trimmed, so files
/// written by spreadsheets and pandas read as they are.
class CsvTable {
 public:
  /// Throws InputError when the file is unreadable, empty, lacks one of
  /// `required` columns, or has a row with the wrong number of fields.
  static CsvTable read(const std::string& path, const std::vector<std::string>& required);
  static CsvTable parse(TextFile file, const std::vector<std::string>& required);

  [[nodiscard]] std::size_t size() const noexcept { return rows_.size(); }
  [[nodiscard]] const std::string& file() const noexcept { return file_; }
  [[nodiscard]] long line_of(std::size_t row) const { return rows_[row].number; }
  [[nodiscard]] bool has(std::string_view column) const;
  /// The header's column names, in order.
  [[nodiscard]] const std::vector<std::string>& header() const noexcept { return header_; }

  [[nodiscard]] std::string_view text(std::size_t row, std::string_view column) const;
  [[nodiscard]] std::int64_t integer(std::size_t row, std::string_view column, std::int64_t lo,
                                     std::int64_t hi) const;
  [[nodiscard]] double number(std::size_t row, std::string_view column, double lo, double hi) const;

 private:
  std::size_t index(std::string_view column) const;
  explicit CsvTable(std::string file) : file_(std::move(file)) {}
  struct Row {
    long number = 0;  ///< line the record starts on
    std::vector<std::string> fields;
  };
  std::string file_;
  std::unordered_map<std::string, std::size_t> columns_;
  std::vector<std::string> header_;
  std::vector<Row> rows_;
};

/// Whether row `r` of a results CSV records a failed cell (cell_status
/// failed): graspack's runs write such rows, summaries and comparisons skip them.
[[nodiscard]] bool failed_cell(const CsvTable& t, std::size_t r);

}  // namespace graspack::io
