#include "graspack/runner/keys.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <stdexcept>

#include "graspack/runner/options.hpp"

namespace graspack::runner {
namespace {

std::string quoted(std::string_view s) {
  std::string out(1, '"');
  for (const char c : s) {
    if (c == '"' || c == '\\') out += '\\', out += c;
    else if (c == '\n') out += "\\n";
    else if (c == '\r') out += "\\r";
    else if (c == '\t') out += "\\t";
    else if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) out += fmt::format("\\u{:04x}", static_cast<unsigned char>(c));
    else out += c;
  }
  out += '"';
  return out;
}

std::string integer_literal(std::string_view flag, std::string_view v) {
  std::int64_t x = 0;
  const std::string_view s = !v.empty() && v.front() == '+' ? v.substr(1) : v;
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), x);
  if (s.empty() || ec != std::errc() || p != s.data() + s.size())
    throw std::invalid_argument(fmt::format("{}: '{}' is not an integer", flag, v.substr(0, 40)));
  return std::to_string(x);
}

std::string number_literal(std::string_view flag, std::string_view v) {
  double x = 0;
  const std::string_view s = !v.empty() && v.front() == '+' ? v.substr(1) : v;
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), x);
  if (s.empty() || ec != std::errc() || p != s.data() + s.size() || !std::isfinite(x))
    throw std::invalid_argument(fmt::format("{}: '{}' is not a finite number", flag, v.substr(0, 40)));
  const std::string t = fmt::format("{}", x);
  // TOML reads 1e+30 and 2.5, but wants a digit after a decimal point: "2" stays an integer, which reads as 2.0.
  return t;
}

std::string boolean_literal(std::string_view flag, std::string_view v) {
  if (v == "1" || v == "true") return "true";
  if (v == "0" || v == "false") return "false";
  throw std::invalid_argument(fmt::format("{}: '{}': expected 1 (on) or 0 (off)", flag, v.substr(0, 40)));
}

// A comma list of numbers, or of integers (with ranges "0-10"), as a TOML array.
std::string array_literal(std::string_view flag, const Key& k, const std::string& v) {
  std::string out = "[";
  if (k.type == KeyType::integers) {
    // Integers or ranges of them ("0-10"); the file's reader checks their bounds.
    for (const std::string& part : parse_name_list(v)) {
      const auto dash = part.find('-', 1);
      if (dash == std::string::npos) {
        out += fmt::format("{}{}", out.size() > 1 ? ", " : "", integer_literal(flag, part));
        continue;
      }
      const std::int64_t a = std::stoll(integer_literal(flag, part.substr(0, dash)));
      const std::int64_t b = std::stoll(integer_literal(flag, part.substr(dash + 1)));
      if (a > b || b - a > 100'000)
        throw std::invalid_argument(fmt::format("{}: bad range '{}': start after end, or more than 100,000 values", flag, part));
      for (std::int64_t x = a; x <= b; ++x) out += fmt::format("{}{}", out.size() > 1 ? ", " : "", x);
    }
  } else {
    for (const std::string& part : parse_name_list(v)) out += fmt::format("{}{}", out.size() > 1 ? ", " : "", number_literal(flag, part));
  }
  if (out.size() == 1) throw std::invalid_argument(fmt::format("{}: give at least one value", flag));
  out += ']';
  return out;
}

std::string literal(const Key& k, const std::string& v) {
  const std::string_view flag = primary_flag(k);
  switch (k.type) {
    case KeyType::integer: return integer_literal(flag, v);
    case KeyType::number: return number_literal(flag, v);
    case KeyType::boolean: return boolean_literal(flag, v);
    case KeyType::numbers:
    case KeyType::integers: return array_literal(flag, k, v);
    case KeyType::list:
      if (parse_name_list(v).empty()) throw std::invalid_argument(fmt::format("{}: give at least one name", flag));
      return quoted(v);
    case KeyType::text:
    case KeyType::path:
    case KeyType::ranges: return quoted(v);
  }
  return quoted(v);
}

}  // namespace

std::string_view name(KeyType t) {
  switch (t) {
    case KeyType::text: return "text";
    case KeyType::path: return "path";
    case KeyType::list: return "list";
    case KeyType::ranges: return "ranges";
    case KeyType::integer: return "integer";
    case KeyType::number: return "number";
    case KeyType::boolean: return "boolean";
    case KeyType::numbers: return "numbers";
    case KeyType::integers: return "integers";
  }
  return "text";
}

std::string_view metavar(KeyType t) {
  switch (t) {
    case KeyType::integer: return "INT";
    case KeyType::number: return "NUMBER";
    case KeyType::boolean: return "0|1";
    case KeyType::list: return "NAME[,NAME...]";
    case KeyType::ranges: return "RANGES";
    case KeyType::numbers: return "NUMBER[,NUMBER...]";
    case KeyType::integers: return "INT[,INT|A-B...]";
    case KeyType::path: return "PATH";
    case KeyType::text: return "TEXT";
  }
  return "TEXT";
}

std::string_view primary_flag(const Key& k) { return k.flag.substr(0, k.flag.find(',')); }

std::string help_line(const Key& k) {
  std::string h(k.doc);
  if (!k.unit.empty()) h += fmt::format(" ({})", k.unit);
  return h;
}

std::string definition_from_flags(const std::string& kind, const std::vector<Key>& keys, const FlagValues& given,
                                  std::map<long, FlagOfLine>* flag_of_line) {
  // The top-level keys first, then each section once (TOML opens a table
  // once), every section of the kind even when empty.
  std::string text = fmt::format("name = \"{}\"\nkind = \"{}\"\n", kind, kind);
  long line = 3;
  std::vector<std::string_view> sections = {""};
  for (const Key& k : keys)
    if (std::find(sections.begin(), sections.end(), k.section) == sections.end()) sections.push_back(k.section);
  for (const std::string_view section : sections) {
    if (!section.empty()) {
      text += fmt::format("[{}]\n", section);
      ++line;
    }
    for (const Key& k : keys) {
      if (k.section != section) continue;
      const auto it = given.find(std::string(k.name));
      if (it == given.end() && k.flag_fallback.empty()) continue;
      const std::string value = it != given.end() ? it->second : std::string(k.flag_fallback);
      text += fmt::format("{} = {}\n", k.name, literal(k, value));
      if (flag_of_line) (*flag_of_line)[line] = FlagOfLine{std::string(primary_flag(k)), std::string(k.name)};
      ++line;
    }
  }
  return text;
}

}  // namespace graspack::runner
