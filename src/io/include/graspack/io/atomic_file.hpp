#pragma once
// Output files appear whole or not at all: everything is written to a
// temporary file beside the target, synced, and renamed over it on commit(),
// so a crash, an exception, SIGKILL or Ctrl-C never leaves a half-written
// result. An existing file is only replaced when the caller says so
// (Overwrite::replace, the CLI's --force), so a good result is never lost to a
// mistyped path. The policy travels with each call, never as process state.
// Only regular files are ever replaced: a character device or a pipe
// (/dev/null, /dev/stdout, a FIFO) is written in place, a folder or block
// device is refused, and a symbolic link is followed (its target is replaced,
// the link stays).
#include <fstream>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

namespace graspack::io {

/// May an output replace an existing regular file?
enum class Overwrite { refuse, replace };
[[nodiscard]] inline Overwrite overwrite_if(bool force) noexcept { return force ? Overwrite::replace : Overwrite::refuse; }

class AtomicFile {
 public:
  /// `path` "-" writes to standard output (not atomic, flushed on commit).
  /// Missing parent folders are created. Throws InputError when `path`
  /// exists and `overwrite` is refuse.
  AtomicFile(std::string path, Overwrite overwrite);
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
  std::string target_;  // where the rename lands: path_ with symbolic links resolved
  std::string tmp_path_;
  std::unique_ptr<std::ofstream> file_;
  std::ostream* out_ = nullptr;
  bool committed_ = false;
};

/// Throws InputError("PATH: exists; pass --force to overwrite it") when `path`
/// exists and `overwrite` is refuse. Commands call it for every output
/// before they start working, so a long run is not refused at its end.
void check_writable(const std::string& path, Overwrite overwrite);

/// One output of a command: the flag (or key) that named it and its path.
struct OutputSpec {
  std::string flag;
  std::string path;  ///< empty: not requested
};
/// check_writable() for every requested output, and refuses two outputs that
/// name the same file (the same path, a link to it, or standard output twice)
/// with "FLAG1 and FLAG2 both name 'PATH'". Character devices such as
/// /dev/null may be shared: they are sinks. Call before any work.
void check_outputs(const std::vector<OutputSpec>& outputs, Overwrite overwrite);

/// Flushes standard output and reports whether everything written to it
/// arrived (false on a full disk, a closed pipe, /dev/full).
[[nodiscard]] bool flush_stdout() noexcept;

/// Writes `content` to `path` atomically.
void write_file_atomically(const std::string& path, const std::string& content, Overwrite overwrite);

}  // namespace graspack::io
