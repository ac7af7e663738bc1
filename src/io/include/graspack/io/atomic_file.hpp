#pragma once
// Output files appear whole or not at all: everything is written to a
// temporary file beside the target and renamed over it on commit(), so a
// crash, an exception or Ctrl-C never leaves a half-written result.
#include <fstream>
#include <memory>
#include <ostream>
#include <string>

namespace graspack::io {

class AtomicFile {
 public:
  /// `path` "-" writes to standard output (not atomic, flushed on commit).
  /// Missing parent folders are created.
  explicit AtomicFile(std::string path);
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  /// Removes the temporary file unless commit() succeeded.
  ~AtomicFile();

  [[nodiscard]] std::ostream& stream() noexcept { return *out_; }
  /// Flushes, closes and renames into place. Throws InputError on I/O failure.
  void commit();
  [[nodiscard]] const std::string& path() const noexcept { return path_; }

 private:
  std::string path_;
  std::string tmp_path_;
  std::unique_ptr<std::ofstream> file_;
  std::ostream* out_ = nullptr;
  bool committed_ = false;
};

/// Writes `content` to `path` atomically.
void write_file_atomically(const std::string& path, const std::string& content);

}  // namespace graspack::io
