#pragma once
// Output files appear whole or not at all: everything is written to a
// temporary file beside the target, synced, and renamed over it on commit(),
// so a crash, an exception, SIGKILL or Ctrl-C never leaves a half-written
// result. An existing file is only replaced when overwriting is allowed
// (the CLI's --force), so a good result is never lost to a mistyped path.
#include <fstream>
#include <memory>
#include <ostream>
#include <string>

namespace graspack::io {

class AtomicFile {
 public:
  /// `path` "-" writes to standard output (not atomic, flushed on commit).
  /// Missing parent folders are created. Throws InputError when `path`
  /// exists and overwriting is not allowed.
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

/// Process-wide: may outputs replace existing files? Default: no.
void allow_overwrite(bool allow) noexcept;
[[nodiscard]] bool overwrite_allowed() noexcept;
/// Throws InputError("PATH: exists; pass --force to overwrite it") when `path`
/// exists and overwriting is not allowed. Commands call it for every output
/// before they start working, so a long run is not refused at its end.
void check_writable(const std::string& path);

/// Writes `content` to `path` atomically.
void write_file_atomically(const std::string& path, const std::string& content);

}  // namespace graspack::io
