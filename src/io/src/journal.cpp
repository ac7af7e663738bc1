#include "graspack/io/journal.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cstring>
#include <filesystem>

#include "graspack/io/error.hpp"
#include "graspack/io/read.hpp"

namespace graspack::io {
namespace {

constexpr std::string_view kMagic = "graspack-journal 1 ";

bool parse_size(std::string_view s, std::size_t& v) {
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  return r.ec == std::errc() && r.ptr == s.data() + s.size() && !s.empty();
}

}  // namespace

JournalContents read_journal(const std::string& path, std::size_t channels) {
  const std::string text = read_input(path, ReadLimits{std::size_t{4} << 30, true});
  JournalContents j;
  std::size_t pos = 0;
  long line_no = 0;
  // Returns false at a line without its newline: the torn end of the file.
  auto next_line = [&](std::string_view& line) {
    const std::size_t nl = text.find('\n', pos);
    if (nl == std::string::npos) return false;
    line = std::string_view(text).substr(pos, nl - pos);
    pos = nl + 1;
    ++line_no;
    return true;
  };
  std::string_view line;
  if (!next_line(line) || line.substr(0, kMagic.size()) != kMagic)
    throw InputError(path, 1, "not a graspack journal (delete it or pass --force)");
  j.identity = std::string(line.substr(kMagic.size()));
  j.valid_bytes = pos;
  const auto bad = [&](const std::string& what) {
    return InputError(path, line_no, "corrupt journal: " + what + " (delete it or pass --force)");
  };
  while (pos < text.size()) {
    std::size_t cell = 0, n = 0;
    if (!next_line(line)) break;
    const auto sp = line.find(' ', 2);
    if (line.substr(0, 2) != "R " || sp == std::string_view::npos || !parse_size(line.substr(2, sp - 2), cell) ||
        !parse_size(line.substr(sp + 1), n))
      throw bad("expected a record line 'R CELL NLINES'");
    CellLines lines(channels);
    bool complete = true;
    for (std::size_t i = 0; i < n && complete; ++i) {
      if (!next_line(line)) {
        complete = false;
        break;
      }
      const auto s = line.find(' ');
      std::size_t ch = 0;
      if (s == std::string_view::npos || !parse_size(line.substr(0, s), ch) || ch >= channels)
        throw bad("expected 'CHANNEL LINE' with a channel below " + std::to_string(channels));
      lines[ch].emplace_back(line.substr(s + 1));
    }
    if (!complete || !next_line(line)) break;
    std::size_t end_cell = 0;
    if (line.substr(0, 2) != "E " || !parse_size(line.substr(2), end_cell) || end_cell != cell)
      throw bad("expected 'E " + std::to_string(cell) + "'");
    j.cells[cell] = std::move(lines);
    j.valid_bytes = pos;
  }
  j.torn_tail = j.valid_bytes < text.size();
  return j;
}

JournalWriter JournalWriter::create(const std::string& path, const std::string& identity) {
  if (identity.find('\n') != std::string::npos) throw std::invalid_argument("journal identity holds a newline");
  std::error_code ec;
  const std::filesystem::path p(path);
  if (p.has_parent_path()) std::filesystem::create_directories(p.parent_path(), ec);
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_APPEND | O_CLOEXEC | O_NOFOLLOW, 0644);
  if (fd < 0) throw InputError(path, 0, std::string("cannot create the journal: ") + std::strerror(errno));
  JournalWriter w(path, fd);
  w.write_all(std::string(kMagic) + identity + "\n");
  return w;
}

JournalWriter JournalWriter::resume(const std::string& path, std::uint64_t valid_bytes) {
  std::error_code ec;
  std::filesystem::resize_file(path, valid_bytes, ec);
  if (ec) throw InputError(path, 0, "cannot cut the journal back to its last whole record: " + ec.message());
  const int fd = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC | O_NOFOLLOW);
  if (fd < 0) throw InputError(path, 0, std::string("cannot open the journal: ") + std::strerror(errno));
  return JournalWriter(path, fd);
}

JournalWriter::JournalWriter(JournalWriter&& o) noexcept : path_(std::move(o.path_)), fd_(o.fd_) { o.fd_ = -1; }

JournalWriter::~JournalWriter() {
  if (fd_ >= 0) ::close(fd_);
}

void JournalWriter::write_all(const std::string& bytes) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t k = ::write(fd_, bytes.data() + done, bytes.size() - done);
    if (k < 0 && errno == EINTR) continue;
    if (k <= 0) throw InputError(path_, 0, std::string("journal write failed: ") + std::strerror(errno));
    done += static_cast<std::size_t>(k);
  }
}

void JournalWriter::write(std::size_t cell, const CellLines& lines) {
  std::size_t n = 0;
  for (const auto& ch : lines) n += ch.size();
  std::string rec = "R " + std::to_string(cell) + " " + std::to_string(n) + "\n";
  for (std::size_t c = 0; c < lines.size(); ++c)
    for (const std::string& l : lines[c]) {
      if (l.find('\n') != std::string::npos) throw std::invalid_argument("journal line holds a newline");
      rec += std::to_string(c) + " " + l + "\n";
    }
  rec += "E " + std::to_string(cell) + "\n";
  const std::lock_guard lock(mutex_);
  write_all(rec);
}

void JournalWriter::finish() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  std::error_code ec;
  std::filesystem::remove(path_, ec);
}

}  // namespace graspack::io
