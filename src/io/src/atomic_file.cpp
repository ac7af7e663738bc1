#include "graspack/io/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <iostream>
#include <system_error>

#include "graspack/io/error.hpp"

namespace graspack::io {
namespace fs = std::filesystem;

namespace {
std::atomic<bool> g_overwrite{false};

// The data must be on disk before the rename makes it visible, or a power
// loss could leave an empty file under the good name.
void sync_file(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY);
  if (fd < 0) return;
  (void)::fsync(fd);
  ::close(fd);
}
}  // namespace

void allow_overwrite(bool allow) noexcept { g_overwrite = allow; }
bool overwrite_allowed() noexcept { return g_overwrite; }

void check_writable(const std::string& path) {
  if (path == "-" || g_overwrite) return;
  std::error_code ec;
  if (fs::exists(path, ec)) throw InputError(path, 0, "exists; pass --force to overwrite it");
}

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)) {
  if (path_ == "-") {
    out_ = &std::cout;
    return;
  }
  check_writable(path_);
  const fs::path target(path_);
  std::error_code ec;
  if (target.has_parent_path()) fs::create_directories(target.parent_path(), ec);
  if (ec) throw InputError(path_, 0, "cannot create folder " + target.parent_path().string() + ": " + ec.message());
  static std::atomic<unsigned> counter{0};
  tmp_path_ = path_ + ".tmp." + std::to_string(::getpid()) + "." + std::to_string(counter++);
  file_ = std::make_unique<std::ofstream>(tmp_path_, std::ios::binary | std::ios::trunc);
  if (!*file_) throw InputError(path_, 0, "cannot open for writing");
  out_ = file_.get();
}

AtomicFile::~AtomicFile() {
  if (!committed_ && file_) {
    file_->close();
    std::error_code ec;
    fs::remove(tmp_path_, ec);
  }
}

void AtomicFile::commit() {
  if (committed_) return;
  if (!file_) {
    out_->flush();
    committed_ = true;
    return;
  }
  file_->flush();
  const bool ok = static_cast<bool>(*file_);
  file_->close();
  if (!ok || file_->fail()) throw InputError(path_, 0, "write failed (disk full?)");
  sync_file(tmp_path_);
  std::error_code ec;
  fs::rename(tmp_path_, path_, ec);
  if (ec) throw InputError(path_, 0, "cannot move the finished file into place: " + ec.message());
  committed_ = true;
}

void write_file_atomically(const std::string& path, const std::string& content) {
  AtomicFile f(path);
  f.stream() << content;
  f.commit();
}

}  // namespace graspack::io
