#include "graspack/io/atomic_file.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <system_error>

#include "graspack/io/error.hpp"

namespace graspack::io {
namespace fs = std::filesystem;

namespace {
// The data must be on disk before the rename makes it visible, or a power
// loss could leave an empty file under the good name.
void sync_file(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY);
  if (fd < 0) return;
  (void)::fsync(fd);
  ::close(fd);
}
}  // namespace

namespace {

enum class Existing { none, regular, in_place };

// What is at `path` now, following symbolic links; refuses what graspack must
// never write over.
Existing inspect(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    if (errno != ENOENT) throw InputError(path, 0, fmt::format("cannot write here: {}", std::strerror(errno)));
    struct stat lst {};
    if (::lstat(path.c_str(), &lst) == 0 && S_ISLNK(lst.st_mode))
      throw InputError(path, 0, "is a symbolic link to nothing; not written through");
    return Existing::none;
  }
  if (S_ISREG(st.st_mode)) return Existing::regular;
  if (S_ISDIR(st.st_mode)) throw InputError(path, 0, "is a folder, not a file");
  if (S_ISCHR(st.st_mode) || S_ISFIFO(st.st_mode) || S_ISSOCK(st.st_mode)) return Existing::in_place;
  throw InputError(path, 0, "is a block device or another special file; graspack writes only files, character devices and pipes");
}

}  // namespace

void check_writable(const std::string& path, Overwrite overwrite) {
  if (path == "-") return;
  if (path.empty()) throw InputError("", 0, "an output path is empty");
  if (inspect(path) == Existing::regular && overwrite == Overwrite::refuse)
    throw InputError(path, 0, "exists; pass --force to overwrite it");
  const fs::path parent = fs::path(path).parent_path();
  std::error_code ec;
  if (!parent.empty() && fs::exists(parent, ec) && !fs::is_directory(parent, ec))
    throw InputError(path, 0, fmt::format("cannot create it: {} is not a folder", parent.string()));
}

void check_outputs(const std::vector<OutputSpec>& outputs, Overwrite overwrite) {
  struct Seen {
    const OutputSpec* spec;
    std::string key;
  };
  std::vector<Seen> seen;
  for (const OutputSpec& o : outputs) {
    if (o.path.empty()) continue;
    check_writable(o.path, overwrite);
    std::string key;
    struct stat st {};
    if (o.path == "-") {
      key = "stdout";
    } else if (::stat(o.path.c_str(), &st) == 0) {
      if (S_ISCHR(st.st_mode)) continue;  // /dev/null and terminals take any number of writers
      key = fmt::format("inode {}:{}", static_cast<unsigned long long>(st.st_dev), static_cast<unsigned long long>(st.st_ino));
    } else {
      std::error_code ec;
      key = fs::weakly_canonical(fs::absolute(o.path), ec).lexically_normal().string();
      if (ec) key = fs::absolute(o.path).lexically_normal().string();
    }
    for (const Seen& s : seen)
      if (s.key == key)
        throw InputError("", 0, fmt::format("{} and {} both name '{}': give each output its own file", s.spec->flag, o.flag,
                                            o.path));
    seen.push_back({&o, key});
  }
}

bool flush_stdout() noexcept {
  std::cout.flush();
  const bool ok = !std::cout.fail() && std::fflush(stdout) == 0 && !std::ferror(stdout);
  return ok;
}

AtomicFile::AtomicFile(std::string path, Overwrite overwrite) : path_(std::move(path)) {
  if (path_ == "-") {
    out_ = &std::cout;
    return;
  }
  check_writable(path_, overwrite);
  if (inspect(path_) == Existing::in_place) {
    // A device or pipe: written where it is, never replaced by a file.
    file_ = std::make_unique<std::ofstream>(path_, std::ios::binary | std::ios::out);
    if (!*file_) throw InputError(path_, 0, "cannot open for writing");
    out_ = file_.get();
    return;
  }
  std::error_code ec;
  // A symbolic link keeps pointing where it did: its target is replaced.
  target_ = fs::exists(path_, ec) ? fs::canonical(path_, ec).string() : path_;
  if (ec) target_ = path_;
  const fs::path target(target_);
  if (target.has_parent_path()) fs::create_directories(target.parent_path(), ec);
  if (ec) throw InputError(path_, 0, "cannot create folder " + target.parent_path().string() + ": " + ec.message());
  static std::atomic<unsigned> counter{0};
  tmp_path_ = target_ + ".tmp." + std::to_string(::getpid()) + "." + std::to_string(counter++);
  file_ = std::make_unique<std::ofstream>(tmp_path_, std::ios::binary | std::ios::trunc);
  if (!*file_) throw InputError(path_, 0, "cannot open for writing");
  out_ = file_.get();
}

AtomicFile::~AtomicFile() {
  if (!committed_ && file_ && !tmp_path_.empty()) {
    file_->close();
    std::error_code ec;
    fs::remove(tmp_path_, ec);
  }
}

void AtomicFile::commit() {
  if (committed_) return;
  if (!file_) {
    if (!flush_stdout()) throw InputError("standard output", 0, "write failed (disk full or closed pipe?)");
    committed_ = true;
    return;
  }
  file_->flush();
  const bool ok = static_cast<bool>(*file_);
  file_->close();
  if (!ok || file_->fail()) throw InputError(path_, 0, "write failed (disk full?)");
  if (tmp_path_.empty()) {  // written in place
    committed_ = true;
    return;
  }
  sync_file(tmp_path_);
  std::error_code ec;
  fs::rename(tmp_path_, target_, ec);
  if (ec) throw InputError(path_, 0, "cannot move the finished file into place: " + ec.message());
  committed_ = true;
}

void write_file_atomically(const std::string& path, const std::string& content, Overwrite overwrite) {
  AtomicFile f(path, overwrite);
  f.stream() << content;
  f.commit();
}

}  // namespace graspack::io
