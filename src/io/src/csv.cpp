#include "graspack/io/csv.hpp"

#include "graspack/io/error.hpp"

namespace graspack::io {

std::string csv_line(const std::vector<std::string>& cells) {
  std::string line;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    CsvWriter::check_field(cells[i]);
    if (i) line += ',';
    line += cells[i];
  }
  return line;
}

CsvWriter::CsvWriter(std::ostream& out, std::vector<std::string> header) : out_(out), columns_(header.size()) {
  out_ << csv_line(header) << '\n';
}

void CsvWriter::row_cells(const std::vector<std::string>& cells) {
  if (cells.size() != columns_) throw_arity(cells.size());
  out_ << csv_line(cells) << '\n';
}

void CsvWriter::check_field(std::string_view s) {
  for (char c : s)
    if (c == ',' || c == '"' || c == '\n' || c == '\r')
      throw std::invalid_argument(fmt::format("CSV field '{}' contains a comma, quote or line break", s));
}

void CsvWriter::throw_arity(std::size_t got) const {
  throw std::logic_error(fmt::format("CSV row has {} values for {} columns", got, columns_));
}

CsvTable CsvTable::read(const std::string& path, const std::vector<std::string>& required) {
  return parse(TextFile::read(path), required);
}

CsvTable CsvTable::parse(TextFile file, const std::vector<std::string>& required) {
  CsvTable t(std::move(file));
  std::vector<Line> lines = t.source_.csv_lines();
  if (lines.empty()) throw InputError(t.file_, 1, "empty CSV file: expected a header line");
  const Line& header = lines.front();
  for (std::size_t i = 0; i < header.fields.size(); ++i) {
    std::string name(header.fields[i]);
    if (!t.columns_.emplace(name, i).second)
      throw InputError(t.file_, header.number, fmt::format("duplicate column '{}' in the header", name));
  }
  for (const auto& r : required)
    if (!t.columns_.count(r))
      throw InputError(t.file_, header.number, fmt::format("missing column '{}' in the header", r));
  const std::size_t width = header.fields.size();
  for (std::size_t i = 1; i < lines.size(); ++i) {
    if (lines[i].fields.size() != width)
      throw InputError(t.file_, lines[i].number,
                       fmt::format("expected {} comma-separated fields as in the header, got {}", width,
                                   lines[i].fields.size()));
    t.rows_.push_back(std::move(lines[i]));
  }
  return t;
}

bool CsvTable::has(std::string_view column) const { return columns_.count(std::string(column)) > 0; }

std::size_t CsvTable::index(std::string_view column) const {
  const auto it = columns_.find(std::string(column));
  if (it == columns_.end()) throw InputError(file_, 0, fmt::format("missing column '{}'", column));
  return it->second;
}

std::string_view CsvTable::text(std::size_t row, std::string_view column) const {
  return rows_.at(row).fields[index(column)];
}

std::int64_t CsvTable::integer(std::size_t row, std::string_view column, std::int64_t lo, std::int64_t hi) const {
  return parse_int(text(row, column), lo, hi, file_, rows_.at(row).number, fmt::format("column '{}'", column));
}

double CsvTable::number(std::size_t row, std::string_view column, double lo, double hi) const {
  return parse_double(text(row, column), lo, hi, file_, rows_.at(row).number, fmt::format("column '{}'", column));
}

}  // namespace graspack::io
