#pragma once
// One layout format, written by the packer, read back by the validator and
// drawn by the plots (STYLE.md: "one certificate format").
//
// Trace CSV, one row per placement:
//   class,problem,stream_seed,algorithm,split,tray_w_mm,tray_h_mm,jaw_mm,
//   clearance_mm,safety_mm,policy,jaw_length_mm,free_jaw_axis,max_opening_mm,
//   seq,item,x_mm,y_mm,w_mm,h_mm,rotated,jaw_axis,region_index,free_regions
// (x, y, w, h: the real footprint; the enlarged box and the jaw zones follow
// from the margins, the policy and jaw_axis, the axis along which the jaws
// close; the four policy columns are optional on reading, `paper` without
// them). Regions CSV, one row per final free region:
//   class,problem,stream_seed,algorithm,split,jaw_mm,clearance_mm,safety_mm,
//   policy,jaw_length_mm,free_jaw_axis,max_opening_mm,order,x_mm,y_mm,w_mm,h_mm.
// Millimetres are written with at most three decimals and read back exactly.
#include <cstdint>
#include <ostream>
#include <optional>
#include <string>
#include <vector>

#include "graspack/io/text.hpp"
#include "graspack/packing/online_packer.hpp"

namespace graspack::packing {

/// What identifies a layout in trace and regions files.
struct LayoutKey {
  std::string label;  ///< instance class or stream label
  int problem = 0;
  std::uint64_t stream_seed = 0;
  std::string algorithm;
  std::string split;
  Margins margins;
  friend bool operator==(const LayoutKey&, const LayoutKey&) = default;
};

struct TraceRow {
  int seq = 0;    ///< placement number in this layout
  int item = 0;   ///< the item's position in the stream
  Placement placement;
};

/// A layout as stored in files: enough to check it without the packer.
struct StoredLayout {
  LayoutKey key;
  Length tray_w = 0, tray_h = 0;
  Margins margins;
  std::vector<TraceRow> rows;
  bool has_regions = false;
  std::vector<Rect> free_regions;
  long first_line = 0;  ///< line of its first trace row, for messages
};

std::string trace_header();
std::string regions_header();
/// Appends the rows of one layout (its placements are indexed by stream position).
void append_trace(std::string& out, const LayoutKey& key, const Layout& layout);
void append_regions(std::string& out, const LayoutKey& key, const Layout& layout);

/// Reads a trace file and, when `regions_path` is not empty, the matching
/// free regions. Throws io::InputError naming file and line.
std::vector<StoredLayout> read_layouts(const std::string& trace_path, const std::string& regions_path);
/// The same from files already in memory (no regions: std::nullopt).
std::vector<StoredLayout> read_layouts(io::TextFile trace, std::optional<io::TextFile> regions);

/// Parses a decimal number of millimetres with at most three decimals into
/// micrometres, exactly; throws std::invalid_argument otherwise.
Length parse_mm_exact(std::string_view text);
/// Micrometres as the shortest decimal millimetres ("12.5", "3", "0.001").
std::string format_mm(Length um);

/// An SVG drawing of a layout like the paper's Figure 3: items, their margins,
/// and the free regions numbered in list order.
std::string layout_svg(const Layout& layout, const std::string& title);

}  // namespace graspack::packing
