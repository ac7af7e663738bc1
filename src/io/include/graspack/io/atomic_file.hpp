#pragma once
// A command's outputs appear whole and together, or not at all. Each output is
// held in memory until commit, then written to a fresh temporary file beside
// its target (a random name created exclusively, never through a symbolic
// link), synced, and renamed over the target only when every output of the
// command has been written: a full disk, /dev/full, a crash, SIGKILL or
// Ctrl-C never leaves a half-written result, nor one output of a run whose
// other output failed. An existing file is only replaced when the caller says
// so (Overwrite::replace, the CLI's --force), so a good result is never lost
// to a mistyped path. The policy travels with each call, never as process
// state.
//
// Only regular files are ever replaced: a character device or a pipe
// (/dev/null, /dev/stdout, a FIFO) is written in place, after every regular
// output is safely written and before any is renamed; a folder or block
// device is refused; a symbolic link is followed (its target is replaced, the
// link stays).
#include <mutex>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

namespace graspack::io {

/// May an output replace an existing regular file?
enum class Overwrite { refuse, replace };
[[nodiscard]] inline Overwrite overwrite_if(bool force) noexcept { return force ? Overwrite::replace : Overwrite::refuse; }

/// The outputs of one command, committed together.
class OutputSet {
 public:
  explicit OutputSet(Overwrite overwrite) : overwrite_(overwrite) {}
  OutputSet(const OutputSet&) = delete;
  OutputSet& operator=(const OutputSet&) = delete;
  /// Queues `content` for `path` ("-": standard output). An empty path is
  /// skipped (an output that was not asked for). Safe from several threads.
  void add(std::string path, std::string content);
  /// Moves `other`'s queued outputs into this set.
  void take(OutputSet& other);
  /// Writes every queued output. Throws InputError, leaving every regular
  /// target as it was, when any cannot be written.
  void commit();

 private:
  struct Pending {
    std::string path, content;
  };
  Overwrite overwrite_;
  std::mutex mutex_;
  std::vector<Pending> pending_;
};

/// One output written through a stream: OutputSet of one.
class AtomicFile {
 public:
  /// `path` "-" writes to standard output. Throws InputError when `path`
  /// exists and `overwrite` is refuse.
  AtomicFile(std::string path, Overwrite overwrite);
  [[nodiscard]] std::ostream& stream() noexcept { return buffer_; }
  /// Writes the file (OutputSet::commit). Without it nothing is written.
  void commit();
  /// Hands the content to `set` instead, to be committed with other outputs.
  void commit_with(OutputSet& set);
  [[nodiscard]] const std::string& path() const noexcept { return path_; }

 private:
  std::string path_;
  Overwrite overwrite_;
  std::ostringstream buffer_;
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

/// A new, empty file at `path`, created exclusively (O_EXCL, O_NOFOLLOW, mode
/// 0600): an open descriptor, or -1 with errno set (EEXIST when anything,
/// a symbolic link included, is already there).
[[nodiscard]] int create_exclusive(const std::string& path) noexcept;

}  // namespace graspack::io
