#include "graspack/packing/layout_io.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>

#include "graspack/io/csv.hpp"
#include "graspack/io/error.hpp"
#include "graspack/io/units.hpp"

namespace graspack::packing {

std::string format_mm(Length um) { return io::format_um_as_mm(um); }

Length parse_mm_exact(std::string_view text) {
  std::string_view t = text;
  bool neg = false;
  if (!t.empty() && (t.front() == '-' || t.front() == '+')) {
    neg = t.front() == '-';
    t.remove_prefix(1);
  }
  const auto dot = t.find('.');
  const std::string_view whole = t.substr(0, dot);
  const std::string_view frac = dot == std::string_view::npos ? std::string_view{} : t.substr(dot + 1);
  const auto digits = [](std::string_view s) {
    return std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
  };
  if (whole.empty() || !digits(whole) || !digits(frac) || (dot != std::string_view::npos && frac.empty()))
    throw std::invalid_argument(fmt::format("'{}' is not a decimal number of millimetres", text));
  if (frac.size() > 3)
    throw std::invalid_argument(fmt::format("'{}' has more than three decimals (graspack works in micrometres)", text));
  if (whole.size() > 7) throw std::invalid_argument(fmt::format("'{}' mm is more than 1 km", text));
  Length v = 0;
  for (char c : whole) v = v * 10 + (c - '0');
  v *= kPerMm;
  Length scale = 100;
  for (char c : frac) {
    v += (c - '0') * scale;
    scale /= 10;
  }
  if (v > kMaxLength) throw std::invalid_argument(fmt::format("'{}' mm is more than 1 km", text));
  return neg ? -v : v;
}

std::string trace_header() {
  return "class,problem,stream_seed,algorithm,split,tray_w_mm,tray_h_mm,jaw_mm,clearance_mm,safety_mm,policy,"
         "jaw_length_mm,free_jaw_axis,max_opening_mm,seq,item,x_mm,y_mm,w_mm,h_mm,rotated,jaw_axis,region_index,"
         "free_regions\n";
}

std::string regions_header() {
  return "class,problem,stream_seed,algorithm,split,jaw_mm,clearance_mm,safety_mm,policy,jaw_length_mm,free_jaw_axis,"
         "max_opening_mm,order,x_mm,y_mm,w_mm,h_mm\n";
}

namespace {
std::string key_prefix(const LayoutKey& k) {
  return fmt::format("{},{},{},{},{}", k.label, k.problem, k.stream_seed, k.algorithm, k.split);
}
std::string margin_cells(const Margins& m) {
  return fmt::format("{},{},{},{},{},{},{}", format_mm(from_mm(m.jaw_mm)), format_mm(from_mm(m.clearance_mm)),
                     format_mm(from_mm(m.safety_mm)), name(m.policy), format_mm(from_mm(m.jaw_length_mm)),
                     int{m.free_jaw_axis}, format_mm(from_mm(m.max_opening_mm)));
}
}  // namespace

void append_trace(std::string& out, const LayoutKey& key, const Layout& layout) {
  const std::string prefix = key_prefix(key);
  const std::string common = fmt::format("{},{},{},{}", prefix, format_mm(layout.tray_w), format_mm(layout.tray_h),
                                         margin_cells(layout.params.margins));
  // In the order placed: seq counts placements, item is the stream position.
  std::vector<std::size_t> order = layout.order;
  if (order.empty())
    for (std::size_t i = 0; i < layout.placements.size(); ++i) order.push_back(i);
  int seq = 0;
  for (const std::size_t i : order) {
    const auto& p = layout.placements[i];
    if (!p) continue;
    fmt::format_to(std::back_inserter(out), "{},{},{},{},{},{},{},{},{},{},{}\n", common, seq++, i,
                   format_mm(p->item.x), format_mm(p->item.y), format_mm(p->item.w), format_mm(p->item.h),
                   int{p->rotated}, p->jaw_axis == Axis::x ? "x" : "y", p->region_index, p->free_regions);
  }
}

void append_regions(std::string& out, const LayoutKey& key, const Layout& layout) {
  const std::string prefix = key_prefix(key) + "," + margin_cells(layout.params.margins);
  for (std::size_t i = 0; i < layout.free_regions.size(); ++i) {
    const Rect& r = layout.free_regions[i];
    fmt::format_to(std::back_inserter(out), "{},{},{},{},{},{}\n", prefix, i, format_mm(r.x), format_mm(r.y),
                   format_mm(r.w), format_mm(r.h));
  }
}

namespace {
LayoutKey read_key(const io::CsvTable& t, std::size_t r) {
  LayoutKey k;
  k.label = std::string(t.text(r, "class"));
  k.problem = static_cast<int>(t.integer(r, "problem", 0, 1'000'000));
  k.stream_seed = static_cast<std::uint64_t>(t.integer(r, "stream_seed", 0, INT64_MAX));
  k.algorithm = std::string(t.text(r, "algorithm"));
  k.split = std::string(t.text(r, "split"));
  return k;
}
Length mm(const io::CsvTable& t, std::size_t r, std::string_view col, bool allow_negative = false);
/// The policy columns are optional: traces written before them are `paper`.
Margins read_margins(const io::CsvTable& t, std::size_t r) {
  Margins m{to_mm(mm(t, r, "jaw_mm")), to_mm(mm(t, r, "clearance_mm")), to_mm(mm(t, r, "safety_mm"))};
  if (t.has("policy")) {
    const auto p = parse_policy(t.text(r, "policy"));
    if (!p)
      throw io::InputError(t.file(), t.line_of(r), fmt::format("column 'policy': expected one of {}, got '{}'",
                                                               policy_names(), t.text(r, "policy")));
    m.policy = *p;
  }
  if (t.has("jaw_length_mm")) m.jaw_length_mm = to_mm(mm(t, r, "jaw_length_mm"));
  if (t.has("free_jaw_axis")) m.free_jaw_axis = t.integer(r, "free_jaw_axis", 0, 1) == 1;
  if (t.has("max_opening_mm")) m.max_opening_mm = to_mm(mm(t, r, "max_opening_mm"));
  return m;
}
Length mm(const io::CsvTable& t, std::size_t r, std::string_view col, bool allow_negative) {
  try {
    const Length v = parse_mm_exact(t.text(r, col));
    if (v < 0 && !allow_negative) throw std::invalid_argument(fmt::format("{} mm is negative", t.text(r, col)));
    return v;
  } catch (const std::invalid_argument& e) {
    throw io::InputError(t.file(), t.line_of(r), fmt::format("column '{}': {}", col, e.what()));
  }
}
}  // namespace

std::vector<StoredLayout> read_layouts(const std::string& trace_path, const std::string& regions_path) {
  std::optional<io::TextFile> regions;
  if (!regions_path.empty()) regions = io::TextFile::read(regions_path);
  return read_layouts(io::TextFile::read(trace_path), std::move(regions));
}

std::vector<StoredLayout> read_layouts(io::TextFile trace, std::optional<io::TextFile> regions) {
  const io::CsvTable t = io::CsvTable::parse(
      std::move(trace), {"class", "problem", "stream_seed", "algorithm", "split", "tray_w_mm", "tray_h_mm", "jaw_mm",
                   "clearance_mm", "safety_mm", "seq", "item", "x_mm", "y_mm", "w_mm", "h_mm", "rotated",
                   "jaw_axis", "region_index", "free_regions"});
  std::vector<StoredLayout> out;
  for (std::size_t r = 0; r < t.size(); ++r) {
    LayoutKey key = read_key(t, r);
    const long line = t.line_of(r);
    const Length tw = mm(t, r, "tray_w_mm"), th = mm(t, r, "tray_h_mm");
    const Margins m = read_margins(t, r);
    key.margins = m;
    if (out.empty() || !(out.back().key == key)) {
      for (const auto& l : out)
        if (l.key == key) throw io::InputError(t.file(), line, "rows of this layout are not contiguous");
      StoredLayout l;
      l.key = key;
      l.tray_w = tw;
      l.tray_h = th;
      l.margins = m;
      l.first_line = line;
      if (tw <= 0 || th <= 0) throw io::InputError(t.file(), line, "tray sides must be positive");
      out.push_back(std::move(l));
    }
    StoredLayout& l = out.back();
    if (tw != l.tray_w || th != l.tray_h)
      throw io::InputError(t.file(), line, "tray differs from the layout's first row");
    TraceRow row;
    row.seq = static_cast<int>(t.integer(r, "seq", 0, 100'000'000));
    if (row.seq != static_cast<int>(l.rows.size()))
      throw io::InputError(t.file(), line, fmt::format("column 'seq': expected {}, got {}", l.rows.size(), row.seq));
    row.item = static_cast<int>(t.integer(r, "item", 0, 100'000'000));
    Placement& p = row.placement;
    p.item = Rect{mm(t, r, "x_mm", true), mm(t, r, "y_mm", true), mm(t, r, "w_mm"), mm(t, r, "h_mm")};
    if (p.item.w == 0 || p.item.h == 0) throw io::InputError(t.file(), line, "an item must have positive sides");
    p.rotated = t.integer(r, "rotated", 0, 1) == 1;
    const std::string_view axis = t.text(r, "jaw_axis");
    if (axis != "x" && axis != "y")
      throw io::InputError(t.file(), line, fmt::format("column 'jaw_axis': expected x or y, got '{}'", axis));
    p.jaw_axis = axis == "x" ? Axis::x : Axis::y;
    p.region_index = static_cast<int>(t.integer(r, "region_index", 0, 100'000'000));
    p.free_regions = static_cast<int>(t.integer(r, "free_regions", 0, 100'000'000));
    p.enlarged = enlarge(p.item, p.jaw_axis, m);
    l.rows.push_back(row);
  }
  if (regions) {
    const io::CsvTable g = io::CsvTable::parse(
        std::move(*regions), {"class", "problem", "stream_seed", "algorithm", "split", "jaw_mm", "clearance_mm", "safety_mm",
                       "order", "x_mm", "y_mm", "w_mm", "h_mm"});
    // Skyline keeps no free regions, so its layouts have none to check.
    for (auto& l : out) {
      const auto a = Algorithm::find(l.key.algorithm);  // offline_maxrects is not registered and keeps regions
      l.has_regions = !a || a->info().keeps_free_regions;
    }
    for (std::size_t r = 0; r < g.size(); ++r) {
      LayoutKey key = read_key(g, r);
      key.margins = read_margins(g, r);
      const auto it = std::find_if(out.begin(), out.end(), [&](const StoredLayout& l) { return l.key == key; });
      if (it == out.end())
        throw io::InputError(g.file(), g.line_of(r), "free region of a layout that the trace does not hold");
      const auto order = g.integer(r, "order", 0, 100'000'000);
      if (order != static_cast<std::int64_t>(it->free_regions.size()))
        throw io::InputError(g.file(), g.line_of(r),
                             fmt::format("column 'order': expected {}, got {}", it->free_regions.size(), order));
      it->free_regions.push_back(Rect{mm(g, r, "x_mm", true), mm(g, r, "y_mm", true), mm(g, r, "w_mm"), mm(g, r, "h_mm")});
    }
  }
  if (out.empty()) throw io::InputError(t.file(), 2, "the trace has a header but no placements: nothing to check");
  return out;
}

std::string layout_svg(const Layout& layout, const std::string& title) {
  const double scale = 1000.0 / static_cast<double>(std::max(layout.tray_w, layout.tray_h));
  const double W = static_cast<double>(layout.tray_w) * scale, H = static_cast<double>(layout.tray_h) * scale;
  const double pad = 30;
  // y grows upwards in the tray, downwards in SVG.
  const auto X = [&](Length x) { return pad + static_cast<double>(x) * scale; };
  const auto Y = [&](Length y) { return pad + H - static_cast<double>(y) * scale; };
  std::string s = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{:.0f}\" height=\"{:.0f}\" font-family=\"sans-serif\">\n"
      "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      "<text x=\"{}\" y=\"20\" font-size=\"14\">{}</text>\n",
      W + 2 * pad, H + 2 * pad + 20, pad, title);
  const char* palette[] = {"#e41a1c", "#377eb8", "#4daf4a", "#984ea3", "#ff7f00", "#a65628", "#f781bf", "#999999"};
  for (std::size_t i = 0; i < layout.free_regions.size(); ++i) {
    const Rect& r = layout.free_regions[i];
    const char* c = palette[i % 8];
    fmt::format_to(std::back_inserter(s),
                   "<rect x=\"{:.2f}\" y=\"{:.2f}\" width=\"{:.2f}\" height=\"{:.2f}\" fill=\"{}\" fill-opacity=\"0.12\" "
                   "stroke=\"{}\" stroke-width=\"2\"/>\n<text x=\"{:.2f}\" y=\"{:.2f}\" font-size=\"12\" fill=\"{}\">{}</text>\n",
                   X(r.x), Y(r.y1()), static_cast<double>(r.w) * scale, static_cast<double>(r.h) * scale, c, c,
                   X(r.x) + 4 + 10.0 * static_cast<double>(i % 3), Y(r.y1()) + 14 + 12.0 * static_cast<double>(i % 2), c, i + 1);
  }
  const Margins& m = layout.params.margins;
  const auto rect = [&](const Rect& r, const char* style) {
    fmt::format_to(std::back_inserter(s), "<rect x=\"{:.2f}\" y=\"{:.2f}\" width=\"{:.2f}\" height=\"{:.2f}\" {}/>\n", X(r.x),
                   Y(r.y1()), static_cast<double>(r.w) * scale, static_cast<double>(r.h) * scale, style);
  };
  // Under `paper` the enlarged box is the item's own; under shared and jaws
  // only the zones (drawn translucent, so shared strips show darker) and the
  // safety gap are.
  for (const auto& p : layout.placements) {
    if (!p) continue;
    if (m.policy == MarginPolicy::paper)
      rect(p->enlarged, "fill=\"#cccccc\" stroke=\"#888888\"");
    else if (from_mm(m.safety_mm) > 0)
      rect(safety_zone(p->item, m), "fill=\"none\" stroke=\"#888888\" stroke-dasharray=\"4 3\"");
  }
  for (const auto& p : layout.placements)
    if (p)
      for (const Rect& z : jaw_zones(p->item, p->jaw_axis, m, layout.tray_w, layout.tray_h)) rect(z, "fill=\"#ff7f00\" fill-opacity=\"0.35\"");
  for (const auto& p : layout.placements) {
    if (!p) continue;
    fmt::format_to(std::back_inserter(s),
                   "<rect x=\"{:.2f}\" y=\"{:.2f}\" width=\"{:.2f}\" height=\"{:.2f}\" fill=\"#202020\"/>\n", X(p->item.x),
                   Y(p->item.y1()), static_cast<double>(p->item.w) * scale, static_cast<double>(p->item.h) * scale);
  }
  fmt::format_to(std::back_inserter(s),
                 "<rect x=\"{}\" y=\"{}\" width=\"{:.2f}\" height=\"{:.2f}\" fill=\"none\" stroke=\"black\" stroke-width=\"2\"/>\n</svg>\n",
                 pad, pad, W, H);
  return s;
}

}  // namespace graspack::packing
