#include "graspack/instances/stream.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <map>

#include "graspack/instances/prng.hpp"
#include "graspack/io/csv.hpp"
#include "graspack/io/error.hpp"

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
  s.tray_length_mm = p.container()[0];
  s.tray_width_mm = p.container()[1];
  s.items.reserve(static_cast<std::size_t>(p.box_count()));
  for (const BoxType& t : p.types()) {
    const auto fp = resting_footprint(t);
    for (int c = 0; c < t.count; ++c) s.items.push_back(StreamItem{0, t.id, fp[0], fp[1], fp[2], 0});
  }
  if (order == StreamOrder::shuffled) {
    SplitMix64 rng(mix_seed(mix_seed(fnv1a64(label), static_cast<std::uint64_t>(p.number())), stream_seed));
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
                   it.type, it.length_mm, it.width_mm, it.height_mm);
  out << buf;
}

bool is_valid_label(const std::string& label) {
  return !label.empty() && label.size() <= 64 && std::all_of(label.begin(), label.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.';
  });
}

std::vector<ItemStream> read_stream_csv(io::TextFile file, int tray_length_mm, int tray_width_mm) {
  const std::vector<std::string> cols = {"class", "problem", "stream_seed", "seq", "type", "length_mm", "width_mm", "height_mm"};
  const io::CsvTable t = io::CsvTable::parse(std::move(file), cols);
  std::vector<ItemStream> streams;
  std::map<std::pair<std::string, int>, std::size_t> index;
  for (std::size_t r = 0; r < t.size(); ++r) {
    const long line = t.line_of(r);
    std::string label(t.text(r, "class"));
    if (!is_valid_label(label))
      throw io::InputError(t.file(), line, fmt::format("column 'class': '{}' is not a valid label (letters, digits, _ - .)", label));
    const auto problem = static_cast<int>(t.integer(r, "problem", 1, Limits::kMaxProblems));
    const auto key = std::make_pair(label, problem);
    auto it = index.find(key);
    if (it == index.end()) {
      ItemStream s;
      s.label = label;
      s.problem = problem;
      s.stream_seed = static_cast<std::uint64_t>(t.integer(r, "stream_seed", 0, INT64_MAX));
      s.tray_length_mm = tray_length_mm;
      s.tray_width_mm = tray_width_mm;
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
    item.seq = static_cast<int>(t.integer(r, "seq", 0, Limits::kMaxItems));
    if (item.seq != static_cast<int>(s.items.size()))
      throw io::InputError(t.file(), line, fmt::format("column 'seq': expected {}, got {}", s.items.size(), item.seq));
    item.type = static_cast<int>(t.integer(r, "type", 1, Limits::kMaxBoxTypes));
    item.length_mm = static_cast<int>(t.integer(r, "length_mm", 1, Limits::kMaxDimension));
    item.width_mm = static_cast<int>(t.integer(r, "width_mm", 1, Limits::kMaxDimension));
    item.height_mm = static_cast<int>(t.integer(r, "height_mm", 1, Limits::kMaxDimension));
    if (item.width_mm > item.length_mm)
      throw io::InputError(t.file(), line,
                           fmt::format("width_mm {} exceeds length_mm {}: a footprint lists its longer side first",
                                       item.width_mm, item.length_mm));
    s.items.push_back(item);
  }
  if (streams.empty()) throw io::InputError(t.file(), 2, "stream file has a header but no items");
  return streams;
}

std::vector<ItemStream> read_stream_csv_file(const std::string& path, int tray_length_mm, int tray_width_mm) {
  return read_stream_csv(io::TextFile::read(path), tray_length_mm, tray_width_mm);
}

}  // namespace graspack::instances
