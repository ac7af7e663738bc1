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

struct StreamItem {
  int seq = 0;        ///< 0-based arrival position
  int type = 0;       ///< box type id in the problem
  int length_mm = 0;  ///< longer footprint side
  int width_mm = 0;   ///< shorter footprint side
  int height_mm = 0;  ///< vertical side when resting
  long line = 0;      ///< line in the file it was read from (0 when generated)
};

enum class StreamOrder { shuffled, file };

struct ItemStream {
  std::string label;  ///< instance class, e.g. "BR3", or the name of a read file
  int problem = 0;
  std::uint64_t stream_seed = 0;
  int tray_length_mm = 0;  ///< container length
  int tray_width_mm = 0;   ///< container width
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
/// Reads a stream CSV (one or many streams, grouped by class and problem in
/// file order). Throws io::InputError naming file and line.
std::vector<ItemStream> read_stream_csv(io::TextFile file, int tray_length_mm, int tray_width_mm);
std::vector<ItemStream> read_stream_csv_file(const std::string& path, int tray_length_mm, int tray_width_mm);

/// Labels go into CSV cells and file names: letters, digits, '_', '-', '.'.
bool is_valid_label(const std::string& label);

}  // namespace graspack::instances
