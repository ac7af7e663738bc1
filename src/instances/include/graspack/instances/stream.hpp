#pragma once
// Online 2D item streams: what the delivery planner sees, one item at a time.
//
// Derivation from a container-loading problem (graspack's own; the paper says
// only that its tests "are based on the benchmarks from Bischoff and Ratcliff"):
//  - the tray is the container floor, L x W, read as millimetres;
//  - each box becomes one item, resting on the allowed orientation with the
//    largest footprint (its smallest side vertical whenever the flags allow);
//  - arrival order is a Fisher-Yates shuffle driven by SplitMix64 seeded from
//    (label, problem, stream seed), or the file's own order.
#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include "graspack/instances/problem.hpp"
#include "graspack/io/text.hpp"

namespace graspack::instances {

/// Lengths are integer micrometres (1 mm = 1000), as inside the packer, so
/// a stream file's decimals survive exactly.
struct StreamItem {
  int seq = 0;                ///< 0-based arrival position
  int type = 0;               ///< box type id in the problem (0: not given)
  std::int64_t length_um = 0; ///< longer footprint side
  std::int64_t width_um = 0;  ///< shorter footprint side
  std::int64_t height_um = 0; ///< vertical side when resting (0: not given)
  long line = 0;              ///< line in the file it was read from (0 when generated)
};

enum class StreamOrder { shuffled, file };

struct ItemStream {
  std::string label;  ///< instance class, e.g. "BR3", or the name of a read file
  int problem = 0;
  std::uint64_t stream_seed = 0;
  std::int64_t tray_length_um = 0;  ///< container length, micrometres
  std::int64_t tray_width_um = 0;   ///< container width, micrometres
  std::vector<StreamItem> items;
  std::string source;  ///< file it was read from (empty when generated)
};

inline constexpr std::uint64_t kDefaultStreamSeed = 1;

/// The resting footprint of a box type: {length, width, height} with
/// length >= width, choosing the orientation with the largest footprint area.
std::array<int, 3> resting_footprint(const BoxType& t);

/// Expands a problem into its item stream.
ItemStream make_stream(const Problem& p, const std::string& label, StreamOrder order,
                       std::uint64_t stream_seed = kDefaultStreamSeed);

/// CSV: class,problem,stream_seed,seq,type,length_mm,width_mm,height_mm.
/// The tray is not a column: streams are always read with the tray given separately
/// (the Bischoff-Ratcliff floor unless told otherwise).
void write_stream_csv_header(std::ostream& out);
void write_stream_csv_rows(std::ostream& out, const ItemStream& s);
/// Reads a stream CSV: one or many streams, grouped by class and problem in
/// file order. Only `length_mm` and `width_mm` are required; `class`
/// (default: the file's name), `problem` (1), `stream_seed` (0), `seq` (file
/// order; given, items arrive sorted by it), `type` or `id` (0) and
/// `height_mm` (0) are optional. Lengths are decimal millimetres rounded to
/// the micrometre; a row whose length is below its width is swapped. Quoted
/// fields, CRLF and a UTF-8 byte-order mark are read as spreadsheets and
/// pandas write them. Throws io::InputError naming file and line.
std::vector<ItemStream> read_stream_csv(io::TextFile file, std::int64_t tray_length_um, std::int64_t tray_width_um);
std::vector<ItemStream> read_stream_csv_file(const std::string& path, std::int64_t tray_length_um,
                                             std::int64_t tray_width_um);

/// Labels go into CSV cells and file names: letters, digits, '_', '-', '.'.
bool is_valid_label(const std::string& label);

}  // namespace graspack::instances
