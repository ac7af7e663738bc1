#pragma once
// One schema per kind of result row: the CSV header, every row, and the rows
// read back for the summary all come from one list of columns, so no column
// name is spelled twice. Summaries work on typed rows read back from what was
// written, not on the values in memory: a resumed run has only the journal's
// text for the cells it restores, and several values are rounded when
// written, so this is what makes a resumed run's summary equal an
// uninterrupted one's.
#include <functional>
#include <string>
#include <vector>

#include "graspack/runner/cells.hpp"
#include "graspack/io/csv.hpp"
#include "graspack/io/text.hpp"

namespace graspack::runner {

template <class Row>
struct Column {
  using Writer = std::function<std::string(const Row&)>;
  using Reader = std::function<void(Row&, std::string_view)>;
  Column(std::string column, Writer w, Reader r = nullptr) : name(std::move(column)), write(std::move(w)), read(std::move(r)) {}
  std::string name;
  Writer write;
  /// Reads the cell back (an empty cell included); empty for columns no summary needs.
  Reader read;
};

template <class Row>
class Schema {
 public:
  explicit Schema(std::vector<Column<Row>> columns) : columns_(std::move(columns)) {}

  /// The header line; a leading `experiment` column when `experiment` is not empty.
  [[nodiscard]] std::string header(const std::string& experiment) const {
    std::vector<std::string> names;
    if (!experiment.empty()) names.emplace_back("experiment");
    for (const auto& c : columns_) names.push_back(c.name);
    return io::csv_line(names);
  }
  [[nodiscard]] std::string line(const Row& r, const std::string& experiment) const {
    std::vector<std::string> cells;
    if (!experiment.empty()) cells.push_back(experiment);
    for (const auto& c : columns_) cells.push_back(c.write(r));
    return io::csv_line(cells);
  }
  /// The rows of an output `text` this schema wrote (failed cells left out).
  [[nodiscard]] std::vector<Row> read(const std::string& text, const std::string& what) const {
    const io::CsvTable t = io::CsvTable::parse(io::TextFile::from_string(what, text), {});
    std::vector<Row> rows;
    for (std::size_t r = 0; r < t.size(); ++r) {
      if (io::failed_cell(t, r)) continue;
      Row row;
      for (const auto& c : columns_)
        if (c.read) c.read(row, t.text(r, c.name));
      rows.push_back(std::move(row));
    }
    return rows;
  }

 private:
  std::vector<Column<Row>> columns_;
};

/// Cell parsers for Column::read.
double read_number(std::string_view cell);  ///< NaN for an empty cell
std::int64_t read_integer(std::string_view cell);

}  // namespace graspack::runner
