#include "graspack/io/text.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cmath>

#include "graspack/io/error.hpp"
#include "graspack/io/read.hpp"

namespace graspack::io {
namespace {

std::vector<Line> split_lines(const std::string& text, bool csv) {
  std::vector<Line> out;
  long number = 0;
  std::size_t pos = 0;
  const std::string_view all(text);
  while (pos < all.size()) {
    std::size_t end = all.find('\n', pos);
    if (end == std::string_view::npos) end = all.size();
    std::string_view raw = all.substr(pos, end - pos);
    ++number;
    pos = end + 1;
    if (!raw.empty() && raw.back() == '\r') raw.remove_suffix(1);
    Line line{number, {}};
    if (csv) {
      std::string_view trimmed = raw;
      while (!trimmed.empty() && (trimmed.back() == ' ' || trimmed.back() == '\t')) trimmed.remove_suffix(1);
      if (trimmed.find_first_not_of(" \t") == std::string_view::npos) continue;
      std::size_t start = 0;
      while (true) {
        std::size_t comma = trimmed.find(',', start);
        std::string_view f = trimmed.substr(start, comma == std::string_view::npos ? comma : comma - start);
        while (!f.empty() && (f.front() == ' ' || f.front() == '\t')) f.remove_prefix(1);
        while (!f.empty() && (f.back() == ' ' || f.back() == '\t')) f.remove_suffix(1);
        line.fields.push_back(f);
        if (comma == std::string_view::npos) break;
        start = comma + 1;
      }
    } else {
      std::size_t i = 0;
      while (i < raw.size()) {
        while (i < raw.size() && (raw[i] == ' ' || raw[i] == '\t' || raw[i] == '\v' || raw[i] == '\f')) ++i;
        std::size_t j = i;
        while (j < raw.size() && !(raw[j] == ' ' || raw[j] == '\t' || raw[j] == '\v' || raw[j] == '\f')) ++j;
        if (j > i) line.fields.push_back(raw.substr(i, j - i));
        i = j;
      }
      if (line.fields.empty()) continue;
    }
    out.push_back(std::move(line));
  }
  return out;
}

std::string printable(std::string_view field) {
  std::string out;
  for (char c : field.substr(0, 40)) {
    if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7f)
      out += fmt::format("\\x{:02x}", static_cast<unsigned char>(c));
    else
      out += c;
  }
  if (field.size() > 40) out += "...";
  return out;
}

}  // namespace

TextFile::TextFile(std::string name, std::string text)
    : name_(std::move(name)), text_(std::make_unique<std::string>(std::move(text))) {
  lines_ = split_lines(*text_, false);
  end_line_ = 1;
  for (char c : *text_) end_line_ += (c == '\n');
  if (!text_->empty() && text_->back() != '\n') ++end_line_;  // a last line without newline
}

TextFile TextFile::read(const std::string& path, std::size_t max_bytes) {
  std::string text = read_input(path, ReadLimits{max_bytes, true});
  return TextFile(path == "-" ? std::string("<stdin>") : path, std::move(text));
}

TextFile TextFile::from_string(std::string name, std::string text) { return TextFile(std::move(name), std::move(text)); }

std::vector<Line> TextFile::csv_lines() const { return split_lines(*text_, true); }

std::int64_t parse_int(std::string_view field, std::int64_t lo, std::int64_t hi, const std::string& file, long line,
                       std::string_view what) {
  std::int64_t value = 0;
  std::string_view f = field;
  if (!f.empty() && f.front() == '+') f.remove_prefix(1);
  const auto [ptr, ec] = std::from_chars(f.data(), f.data() + f.size(), value);
  if (f.empty() || ec == std::errc::invalid_argument || ptr != f.data() + f.size())
    throw InputError(file, line, fmt::format("{}: expected an integer, got '{}'", what, printable(field)));
  if (ec == std::errc::result_out_of_range || value < lo || value > hi)
    throw InputError(file, line, fmt::format("{}: {} is out of range [{}, {}]", what, printable(field), lo, hi));
  return value;
}

double parse_double(std::string_view field, double lo, double hi, const std::string& file, long line,
                    std::string_view what) {
  double value = 0;
  std::string_view f = field;
  if (!f.empty() && f.front() == '+') f.remove_prefix(1);
  const auto [ptr, ec] = std::from_chars(f.data(), f.data() + f.size(), value);
  if (f.empty() || ec == std::errc::invalid_argument || ptr != f.data() + f.size())
    throw InputError(file, line, fmt::format("{}: expected a number, got '{}'", what, printable(field)));
  if (ec == std::errc::result_out_of_range || !std::isfinite(value))
    throw InputError(file, line, fmt::format("{}: '{}' is not a finite number", what, printable(field)));
  if (value < lo || value > hi)
    throw InputError(file, line, fmt::format("{}: {} is out of range [{}, {}]", what, printable(field), lo, hi));
  return value;
}

}  // namespace graspack::io
