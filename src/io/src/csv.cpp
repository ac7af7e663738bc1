#include "graspack/io/csv.hpp"

#include <csv.h>

#include <new>

#include "graspack/io/error.hpp"

namespace graspack::io {

std::string csv_line(const std::vector<std::string>& cells) {
  std::string line;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (i) line += ',';
    append_csv_field(line, cells[i]);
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

void append_csv_field(std::string& line, std::string_view s) {
  if (s.find_first_of(",\"\n\r") == std::string_view::npos) {
    line += s;
    return;
  }
  line += '"';
  for (char c : s) {
    if (c == '"') line += '"';
    line += c;
  }
  line += '"';
}

void CsvWriter::throw_arity(std::size_t got) const {
  throw std::logic_error(fmt::format("CSV row has {} values for {} columns", got, columns_));
}

CsvTable CsvTable::read(const std::string& path, const std::vector<std::string>& required) {
  return parse(TextFile::read(path), required);
}

namespace {

// Collects libcsv's callbacks into records that remember the line they start on.
struct CsvCollector {
  std::vector<std::vector<std::string>> records;
  std::vector<long> lines;
  std::vector<std::string> current;
  long line = 1;          // line being fed to the parser
  long record_line = 0;   // line of the current record's first field (0: none yet)
};

void on_field(void* data, std::size_t len, void* user) {
  auto& c = *static_cast<CsvCollector*>(user);
  if (c.record_line == 0) c.record_line = c.line;
  c.current.emplace_back(static_cast<const char*>(data), len);
}

void on_record(int, void* user) {
  auto& c = *static_cast<CsvCollector*>(user);
  const long line = c.record_line ? c.record_line : c.line;
  c.record_line = 0;
  // A line of nothing but spaces is one empty field: blank, skipped.
  if (c.current.empty() || (c.current.size() == 1 && c.current.front().empty())) {
    c.current.clear();
    return;
  }
  c.records.push_back(std::move(c.current));
  c.lines.push_back(line);
  c.current.clear();
}

}  // namespace

CsvTable CsvTable::parse(TextFile file, const std::vector<std::string>& required) {
  CsvTable t(file.name());
  std::string_view text = file.text();
  if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);  // UTF-8 byte-order mark (Excel, pandas utf-8-sig)

  csv_parser parser;
  if (csv_init(&parser, CSV_STRICT | CSV_STRICT_FINI) != 0) throw std::bad_alloc();
  struct Free {
    csv_parser* p;
    ~Free() { csv_free(p); }
  } guard{&parser};
  CsvCollector c;
  // Fed line by line so every record knows the line it starts on.
  std::size_t pos = 0;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    end = end == std::string_view::npos ? text.size() : end + 1;
    if (csv_parse(&parser, text.data() + pos, end - pos, on_field, on_record, &c) != end - pos)
      throw InputError(t.file_, c.line,
                       fmt::format("malformed CSV: {} (a quote inside an unquoted field, or text after a closing quote)",
                                   csv_strerror(csv_error(&parser))));
    pos = end;
    ++c.line;
  }
  if (csv_fini(&parser, on_field, on_record, &c) != 0)
    throw InputError(t.file_, c.record_line ? c.record_line : c.line - 1, "malformed CSV: a quoted field is never closed");

  if (c.records.empty()) throw InputError(t.file_, 1, "empty CSV file: expected a header line");
  const std::vector<std::string>& header = c.records.front();
  const long header_line = c.lines.front();
  t.header_ = header;
  for (std::size_t i = 0; i < header.size(); ++i)
    if (!t.columns_.emplace(header[i], i).second)
      throw InputError(t.file_, header_line, fmt::format("duplicate column '{}' in the header", header[i]));
  for (const auto& r : required)
    if (!t.columns_.count(r)) throw InputError(t.file_, header_line, fmt::format("missing column '{}' in the header", r));
  const std::size_t width = header.size();
  t.rows_.reserve(c.records.size() - 1);
  for (std::size_t i = 1; i < c.records.size(); ++i) {
    if (c.records[i].size() != width)
      throw InputError(t.file_, c.lines[i],
                       fmt::format("expected {} comma-separated fields as in the header, got {}", width,
                                   c.records[i].size()));
    t.rows_.push_back(Row{c.lines[i], std::move(c.records[i])});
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

bool failed_cell(const CsvTable& t, std::size_t r) {
  return t.has("cell_status") && t.text(r, "cell_status") == "failed";
}

}  // namespace graspack::io
