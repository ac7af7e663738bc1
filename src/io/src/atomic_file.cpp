#include "graspack/io/atomic_file.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <stdio.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <random>
#include <system_error>

#include "graspack/io/error.hpp"

namespace graspack::io {
namespace fs = std::filesystem;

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
  if (S_ISCHR(st.st_mode) || S_ISFIFO(st.st_mode)) return Existing::in_place;
  throw InputError(path, 0, "is a block device, socket or another special file; graspack writes only files, character "
                            "devices and pipes");
}

// The mode a new file gets from open(2): 0666 less the umask (read without
// changing it, which umask(2) cannot do).
mode_t new_file_mode() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
    if (line.rfind("Umask:", 0) == 0) return static_cast<mode_t>(0666 & ~std::stoul(line.substr(6), nullptr, 8));
  return 0644;
}

std::string random_name() {
  static thread_local std::mt19937_64 gen{std::random_device{}()};
  return fmt::format("{:016x}", gen());
}

bool write_all(int fd, const std::string& bytes) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t k = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (k < 0 && errno == EINTR) continue;
    if (k <= 0) return false;
    done += static_cast<std::size_t>(k);
  }
  return true;
}

// One regular output on its way: written to `tmp`, renamed to `target`.
struct Staged {
  std::string path, target, tmp;
  int fd = -1;
  bool existed = false;
};

// Everything commit() made before it failed, undone in reverse.
struct Undo {
  std::vector<Staged> staged;
  std::vector<fs::path> made_dirs;
  bool armed = true;
  ~Undo() {
    if (!armed) return;
    for (Staged& s : staged) {
      if (s.fd >= 0) ::close(s.fd);
      if (!s.tmp.empty()) ::unlink(s.tmp.c_str());
    }
    for (auto d = made_dirs.rbegin(); d != made_dirs.rend(); ++d) ::rmdir(d->c_str());
  }
};

// Creates the missing folders above `target`, remembering them so a failed
// commit removes them again.
void make_parents(const fs::path& target, const std::string& path, Undo& undo) {
  std::vector<fs::path> missing;
  std::error_code ec;
  for (fs::path p = target.parent_path(); !p.empty() && !fs::exists(p, ec); p = p.parent_path()) missing.push_back(p);
  for (auto p = missing.rbegin(); p != missing.rend(); ++p) {
    if (::mkdir(p->c_str(), 0777) != 0 && errno != EEXIST)
      throw InputError(path, 0, fmt::format("cannot create folder {}: {}", p->string(), std::strerror(errno)));
    undo.made_dirs.push_back(*p);
  }
}

// Writes one regular output into a fresh temporary file beside its target.
void stage(const std::string& path, const std::string& content, Overwrite overwrite, Undo& undo) {
  Staged s;
  s.path = path;
  s.existed = inspect(path) == Existing::regular;
  if (s.existed && overwrite == Overwrite::refuse) throw InputError(path, 0, "exists; pass --force to overwrite it");
  std::error_code ec;
  s.target = s.existed ? fs::canonical(path, ec).string() : path;  // a link keeps pointing where it did
  if (ec) s.target = path;
  const fs::path target(s.target);
  make_parents(target, path, undo);
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  for (int attempt = 0; attempt < 100 && s.fd < 0; ++attempt) {
    s.tmp = (dir / fmt::format(".{}.{}.tmp", target.filename().string(), random_name())).string();
    s.fd = create_exclusive(s.tmp);
    if (s.fd < 0 && errno != EEXIST) {
      s.tmp.clear();
      throw InputError(path, 0, fmt::format("cannot open for writing: {}", std::strerror(errno)));
    }
  }
  if (s.fd < 0) throw InputError(path, 0, "cannot create a temporary file beside it");
  undo.staged.push_back(s);
  if (!write_all(s.fd, content) || ::fsync(s.fd) != 0)
    throw InputError(path, 0, fmt::format("write failed: {}", std::strerror(errno)));
}

void write_in_place(const std::string& path, const std::string& content) {
  // O_NONBLOCK: a FIFO without a reader is an error, not a hang.
  const int fd = ::open(path.c_str(), O_WRONLY | O_NOCTTY | O_CLOEXEC | O_NONBLOCK);
  if (fd < 0)
    throw InputError(path, 0, errno == ENXIO ? std::string("is a FIFO nobody reads")
                                             : fmt::format("cannot open for writing: {}", std::strerror(errno)));
  const int flags = ::fcntl(fd, F_GETFL);
  if (flags >= 0) (void)::fcntl(fd, F_SETFL, flags & ~O_NONBLOCK);
  const bool ok = write_all(fd, content);
  const int err = errno;
  ::close(fd);
  if (!ok) throw InputError(path, 0, fmt::format("write failed: {}", std::strerror(err)));
}

// Moves a staged file into place; with `refuse`, never over a file that
// appeared since the check.
bool publish(Staged& s, Overwrite overwrite, mode_t mode) {
  (void)::fchmod(s.fd, mode);
  ::close(s.fd);
  s.fd = -1;
  if (!s.existed || overwrite == Overwrite::refuse) {
    if (::renameat2(AT_FDCWD, s.tmp.c_str(), AT_FDCWD, s.target.c_str(), RENAME_NOREPLACE) == 0) return true;
    if (errno != EINVAL && errno != ENOSYS) return false;
  }
  return ::rename(s.tmp.c_str(), s.target.c_str()) == 0;
}

}  // namespace

int create_exclusive(const std::string& path) noexcept {
  return ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0600);
}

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

void OutputSet::add(std::string path, std::string content) {
  if (path.empty()) return;
  const std::lock_guard lock(mutex_);
  pending_.push_back({std::move(path), std::move(content)});
}

void OutputSet::take(OutputSet& other) {
  const std::scoped_lock lock(mutex_, other.mutex_);
  for (Pending& p : other.pending_) pending_.push_back(std::move(p));
  other.pending_.clear();
}

void OutputSet::commit() {
  Undo undo;
  std::vector<const Pending*> in_place;
  // 1. Every regular output whole and synced in its temporary file.
  for (const Pending& p : pending_) {
    if (p.path == "-" || inspect(p.path) == Existing::in_place) in_place.push_back(&p);
    else stage(p.path, p.content, overwrite_, undo);
  }
  // 2. Devices, pipes and standard output, which cannot be taken back.
  for (const Pending* p : in_place) {
    if (p->path != "-") {
      write_in_place(p->path, p->content);
      continue;
    }
    std::cout << p->content;
    if (!flush_stdout()) throw InputError("standard output", 0, "write failed (disk full or closed pipe?)");
  }
  // 3. Into place.
  const mode_t mode = new_file_mode();
  for (std::size_t i = 0; i < undo.staged.size(); ++i) {
    Staged& s = undo.staged[i];
    if (publish(s, overwrite_, mode)) {
      s.tmp.clear();
      continue;
    }
    const int err = errno;
    std::string done;
    for (std::size_t j = 0; j < i; ++j) done += (j ? ", " : "") + undo.staged[j].path;
    throw InputError(s.path, 0, fmt::format("{}{}", err == EEXIST ? std::string("appeared while graspack ran; pass --force "
                                                                                  "to overwrite it")
                                                                   : fmt::format("cannot move the finished file into place: {}",
                                                                                 std::strerror(err)),
                                            done.empty() ? "" : " (already in place: " + done + ")"));
  }
  undo.armed = false;
  pending_.clear();
}

AtomicFile::AtomicFile(std::string path, Overwrite overwrite) : path_(std::move(path)), overwrite_(overwrite) {
  check_writable(path_, overwrite_);
}

void AtomicFile::commit() {
  OutputSet set(overwrite_);
  commit_with(set);
  set.commit();
}

void AtomicFile::commit_with(OutputSet& set) {
  if (committed_) return;
  set.add(path_, std::move(buffer_).str());
  committed_ = true;
}

void write_file_atomically(const std::string& path, const std::string& content, Overwrite overwrite) {
  check_writable(path, overwrite);
  OutputSet set(overwrite);
  set.add(path, content);
  set.commit();
}

}  // namespace graspack::io
