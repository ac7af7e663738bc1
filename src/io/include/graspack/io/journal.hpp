#pragma once
// An append-only journal of finished work, so that a run killed at any
// instant (SIGKILL, power cut, a cluster's time limit) can resume without
// redoing what it finished. Each record holds one unit of work ("cell") and
// the CSV lines it produced, written with a single write(2) and closed by an
// end line; a record torn by a kill is simply not there on reading.
//
// Format (text, one item per line):
//   graspack-journal 1 IDENTITY        the run it belongs to
//   R CELL NLINES                      a record: cell index, line count
//   CHANNEL LINE                       NLINES lines: output index, CSV line
//   E CELL                             end of the record
#include <cstddef>
#include <cstdint>
#include <map>
#include <mutex>
#include <string>
#include <vector>

namespace graspack::io {

/// The lines one cell produced, per output file (channel).
using CellLines = std::vector<std::vector<std::string>>;

struct JournalContents {
  std::string identity;
  std::map<std::size_t, CellLines> cells;  ///< complete records only
  std::uint64_t valid_bytes = 0;           ///< length up to the last complete record
  bool torn_tail = false;                  ///< a partial record followed (the kill)
};

/// Reads a journal with `channels` outputs per cell. A torn final record is
/// dropped; anything else malformed throws InputError naming file and line.
JournalContents read_journal(const std::string& path, std::size_t channels);

class JournalWriter {
 public:
  /// Starts a new journal at `path` (replacing any) for the run `identity`.
  static JournalWriter create(const std::string& path, const std::string& identity);
  /// Continues an existing journal, first cutting it back to `valid_bytes`
  /// so that new records do not follow a torn one.
  static JournalWriter resume(const std::string& path, std::uint64_t valid_bytes);

  JournalWriter(JournalWriter&& o) noexcept;
  JournalWriter& operator=(JournalWriter&&) = delete;
  JournalWriter(const JournalWriter&) = delete;
  ~JournalWriter();

  /// Appends one cell's record; safe to call from several threads.
  void write(std::size_t cell, const CellLines& lines);
  /// Closes and deletes the journal (the run's outputs are in place).
  void finish();

 private:
  JournalWriter(std::string path, int fd) : path_(std::move(path)), fd_(fd) {}
  void write_all(const std::string& bytes);
  std::string path_;
  int fd_ = -1;
  std::mutex mutex_;
};

}  // namespace graspack::io
