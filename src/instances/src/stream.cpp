#include "graspack/instances/stream.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <map>

#include "graspack/core/prng.hpp"
#include "graspack/io/csv.hpp"
#include "graspack/io/error.hpp"
#include "graspack/io/units.hpp"

namespace graspack::instances {

std::array<int, 3> resting_footprint(const BoxType& t) {
  // Try each side as the vertical one, keep the largest allowed footprint;
  // ties go to the earlier side so the choice is deterministic.
  std::array<int, 3> best{0, 0, 0};
  std::int64_t best_area = -1;
  for (std::size_t v = 0; v < 3; ++v) {
    if (!t.may_be_vertical[v]) continue;
    const int a = t.dims[(v + 1) % 3];
    const int b = t.dims[(v + 2) % 3];
    const std::int64_t area = std::int64_t{a} * b;
    if (area > best_area) {
      best_area = area;
      best = {std::max(a, b), std::min(a, b), t.dims[v]};
    }
  }
  return best;
}

ItemStream make_stream(const Problem& p, const std::string& label, StreamOrder order, std::uint64_t stream_seed) {
  ItemStream s;
  s.label = label;
  s.problem = p.number();
  s.stream_seed = stream_seed;
  s.tray_length_um = std::int64_t{p.container()[0]} * 1000;
  s.tray_width_um = std::int64_t{p.container()[1]} * 1000;
  s.items.reserve(static_cast<std::size_t>(p.box_count()));
  for (const BoxType& t : p.types()) {
    const auto fp = resting_footprint(t);
    for (int c = 0; c < t.count; ++c)
      s.items.push_back(StreamItem{0, t.id, std::int64_t{fp[0]} * 1000, std::int64_t{fp[1]} * 1000,
                                   std::int64_t{fp[2]} * 1000, 0});
  }
  if (order == StreamOrder::shuffled) {
    core::SplitMix64 rng(core::mix_seed(core::mix_seed(core::fnv1a64(label), static_cast<std::uint64_t>(p.number())), stream_seed));
    for (std::size_t i = s.items.size(); i > 1; --i) std::swap(s.items[i - 1], s.items[rng.below(i)]);
  }
  for (std::size_t i = 0; i < s.items.size(); ++i) s.items[i].seq = static_cast<int>(i);
  return s;
}

void write_stream_csv_header(std::ostream& out) {
  out << "class,problem,stream_seed,seq,type,length_mm,width_mm,height_mm\n";
}

void write_stream_csv_rows(std::ostream& out, const ItemStream& s) {
  std::string buf;
  for (const StreamItem& it : s.items)
    fmt::format_to(std::back_inserter(buf), "{},{},{},{},{},{},{},{}\n", s.label, s.problem, s.stream_seed, it.seq,
                   it.type, io::format_um_as_mm(it.length_um), io::format_um_as_mm(it.width_um),
                   io::format_um_as_mm(it.height_um));
  out << buf;
}

bool is_valid_label(const std::string& label) {
  return !label.empty() && label.size() <= 64 && std::all_of(label.begin(), label.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.';
  });
}

namespace {

// A stream read without a `class` column is named after its file:
// "my items.csv" -> "my_items".
std::string label_from_file(const std::string& file) {
  std::string stem = std::filesystem::path(file).stem().string();
  for (char& c : stem)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.')) c = '_';
  if (stem.size() > 64) stem.resize(64);
  return is_valid_label(stem) ? stem : std::string("stream");
}

}  // namespace

std::vector<ItemStream> read_stream_csv(io::TextFile file, std::int64_t tray_length_um, std::int64_t tray_width_um) {
  const io::CsvTable t = io::CsvTable::parse(std::move(file), {"length_mm", "width_mm"});
  if (t.has("type") && t.has("id"))
    throw io::InputError(t.file(), 1, "columns 'type' and 'id' name the same thing: give one of them");
  const char* type_column = t.has("id") ? "id" : "type";
  const std::string default_label = label_from_file(t.file());
  constexpr std::int64_t kMaxUm = std::int64_t{Limits::kMaxDimension} * 1000;
  std::vector<ItemStream> streams;
  std::map<std::pair<std::string, int>, std::size_t> index;
  for (std::size_t r = 0; r < t.size(); ++r) {
    const long line = t.line_of(r);
    std::string label = t.has("class") ? std::string(t.text(r, "class")) : default_label;
    if (!is_valid_label(label))
      throw io::InputError(t.file(), line, fmt::format("column 'class': '{}' is not a valid label (letters, digits, _ - .)", label));
    const auto problem = t.has("problem") ? static_cast<int>(t.integer(r, "problem", 1, Limits::kMaxProblems)) : 1;
    const auto key = std::make_pair(label, problem);
    auto it = index.find(key);
    if (it == index.end()) {
      ItemStream s;
      s.label = label;
      s.problem = problem;
      s.stream_seed = t.has("stream_seed") ? static_cast<std::uint64_t>(t.integer(r, "stream_seed", 0, INT64_MAX)) : 0;
      s.tray_length_um = tray_length_um;
      s.tray_width_um = tray_width_um;
      s.source = t.file();
      it = index.emplace(key, streams.size()).first;
      streams.push_back(std::move(s));
    } else if (it->second + 1 != streams.size()) {
      throw io::InputError(t.file(), line,
                           fmt::format("rows of stream {} problem {} are not contiguous", label, problem));
    }
    ItemStream& s = streams[it->second];
    if (s.items.size() >= static_cast<std::size_t>(Limits::kMaxItems))
      throw io::InputError(t.file(), line, fmt::format("stream has more than {} items", Limits::kMaxItems));
    StreamItem item;
    item.line = line;
    item.seq = t.has("seq") ? static_cast<int>(t.integer(r, "seq", 0, INT32_MAX)) : static_cast<int>(s.items.size());
    item.type = t.has(type_column) ? static_cast<int>(t.integer(r, type_column, 0, INT32_MAX)) : 0;
    item.length_um = io::parse_mm_to_um(t.text(r, "length_mm"), 1, kMaxUm, t.file(), line, "column 'length_mm'");
    item.width_um = io::parse_mm_to_um(t.text(r, "width_mm"), 1, kMaxUm, t.file(), line, "column 'width_mm'");
    item.height_um = t.has("height_mm")
                         ? io::parse_mm_to_um(t.text(r, "height_mm"), 0, kMaxUm, t.file(), line, "column 'height_mm'")
                         : 0;
    // A footprint has no direction: the longer side is its length.
    if (item.width_um > item.length_um) std::swap(item.width_um, item.length_um);
    s.items.push_back(item);
  }
  if (streams.empty()) throw io::InputError(t.file(), 2, "stream file has a header but no items");
  // With a seq column, items arrive in seq order (stable: the file already may be).
  if (t.has("seq")) {
    for (ItemStream& s : streams) {
      std::stable_sort(s.items.begin(), s.items.end(), [](const StreamItem& a, const StreamItem& b) { return a.seq < b.seq; });
      for (std::size_t i = 1; i < s.items.size(); ++i)
        if (s.items[i].seq == s.items[i - 1].seq)
          throw io::InputError(t.file(), s.items[i].line,
                               fmt::format("column 'seq': {} appears twice in stream {} problem {} (also line {})",
                                           s.items[i].seq, s.label, s.problem, s.items[i - 1].line));
    }
  }
  for (ItemStream& s : streams)
    for (std::size_t i = 0; i < s.items.size(); ++i) s.items[i].seq = static_cast<int>(i);
  return streams;
}

std::vector<ItemStream> read_stream_csv_file(const std::string& path, std::int64_t tray_length_um,
                                             std::int64_t tray_width_um) {
  return read_stream_csv(io::TextFile::read(path), tray_length_um, tray_width_um);
}

}  // namespace graspack::instances
