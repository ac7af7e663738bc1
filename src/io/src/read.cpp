#include "graspack/io/read.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <poll.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cstdint>
#include <cstdlib>
#include <algorithm>
#include <cstring>
#include <list>
#include <string_view>

#include "graspack/io/error.hpp"

namespace graspack::io {
namespace {

constexpr std::size_t kChunk = std::size_t{1} << 20;

class Fd {
 public:
  Fd(int fd, bool own) : fd_(fd), own_(own) {}
  Fd(Fd&& o) noexcept : fd_(o.fd_), own_(o.own_) { o.own_ = false; }
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  Fd& operator=(Fd&&) = delete;
  ~Fd() {
    if (own_ && fd_ >= 0) ::close(fd_);
  }
  [[nodiscard]] int get() const noexcept { return fd_; }

 private:
  int fd_;
  bool own_;
};

std::string too_large(std::size_t limit) { return fmt::format("input is more than the limit of {} bytes", limit); }

// Opens `path` for reading without blocking (a FIFO with no writer would
// block open(2) itself) and tells whether it is a regular file.
Fd open_input(const std::string& path, const ReadLimits& limits, bool& regular, std::uint64_t& size) {
  if (path == "-") {
    struct stat st {};
    regular = ::fstat(STDIN_FILENO, &st) == 0 && S_ISREG(st.st_mode);
    size = regular ? static_cast<std::uint64_t>(st.st_size) : 0;
    return Fd(STDIN_FILENO, false);
  }
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0)
    throw InputError(path, 0, fmt::format("cannot open file for reading: {}", std::strerror(errno)));
  if (S_ISDIR(st.st_mode)) throw InputError(path, 0, "is a folder, not a file");
  if (S_ISBLK(st.st_mode) || S_ISSOCK(st.st_mode))
    throw InputError(path, 0, "is a block device or socket; graspack reads files, pipes and FIFOs");
  regular = S_ISREG(st.st_mode);
  size = static_cast<std::uint64_t>(st.st_size);
  if (regular && size > limits.max_bytes)
    throw InputError(path, 0, fmt::format("file is {} bytes, more than the limit of {} bytes", size, limits.max_bytes));
  Fd fd(::open(path.c_str(), O_RDONLY | O_CLOEXEC | (regular ? 0 : O_NONBLOCK)), true);
  if (fd.get() < 0) throw InputError(path, 0, fmt::format("cannot open file for reading: {}", std::strerror(errno)));
  return fd;
}

// Waits until `fd` has data or its writer is gone; false after the timeout.
bool wait_readable(int fd, int timeout_s) {
  pollfd p{fd, POLLIN, 0};
  while (true) {
    const int r = ::poll(&p, 1, timeout_s * 1000);
    if (r > 0) return true;
    if (r == 0) return false;
    if (errno != EINTR) return true;  // let read(2) report it
  }
}

void check_chunk(const char* data, std::size_t n, const std::string& name, const ReadLimits& limits) {
  if (limits.text && std::memchr(data, '\0', n) != nullptr)
    throw InputError(name, 0, "file contains NUL bytes (binary file?)");
}

}  // namespace

int input_timeout_seconds() {
  const char* env = std::getenv("GRASPACK_INPUT_TIMEOUT");
  if (env == nullptr || *env == '\0') return 30;
  int v = 0;
  const std::string_view s(env);
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || p != s.data() + s.size() || v < 1 || v > 86'400)
    throw InputError("GRASPACK_INPUT_TIMEOUT", 0, fmt::format("'{}' is not a number of seconds in 1..86400", s.substr(0, 20)));
  return v;
}

std::string read_input(const std::string& path, const ReadLimits& limits) {
  const std::string name = path == "-" ? std::string("<stdin>") : path;
  bool regular = false;
  std::uint64_t size = 0;
  const Fd fd = open_input(path, limits, regular, size);
  const int timeout_s = regular ? 0 : input_timeout_seconds();
  // Chunks as they arrive, joined at the end: memory never holds more than
  // the limit while reading, and the join frees each chunk as it goes. A
  // regular file's size is known: one chunk holds it.
  const std::size_t chunk = regular ? static_cast<std::size_t>(std::min<std::uint64_t>(size, limits.max_bytes)) + 1 : kChunk;
  std::list<std::string> chunks;
  std::size_t total = 0;
  char buf[1 << 16];
  while (true) {
    if (!regular && !wait_readable(fd.get(), timeout_s))
      throw InputError(name, 0, fmt::format("no data for {} s (a FIFO or pipe without a writer?); set "
                                            "GRASPACK_INPUT_TIMEOUT to wait longer", timeout_s));
    const ssize_t n = ::read(fd.get(), buf, sizeof buf);
    if (n < 0) {
      if (errno == EINTR || errno == EAGAIN) continue;
      throw InputError(name, 0, fmt::format("read error: {}", std::strerror(errno)));
    }
    if (n == 0) break;
    const auto k = static_cast<std::size_t>(n);
    check_chunk(buf, k, name, limits);
    total += k;
    if (total > limits.max_bytes) throw InputError(name, 0, too_large(limits.max_bytes));
    if (chunks.empty() || chunks.back().size() + k > chunk) {
      chunks.emplace_back();
      chunks.back().reserve(std::max(chunk, k));
    }
    chunks.back().append(buf, k);
  }
  if (chunks.empty()) return {};
  if (chunks.size() == 1) return std::move(chunks.front());
  std::string out;
  out.reserve(total);
  while (!chunks.empty()) {
    out += chunks.front();
    chunks.pop_front();
  }
  return out;
}

}  // namespace graspack::io
