// graspack paper: the main job. For now it regenerates the instance streams
// the experiments consume and summarises them.
#include <fmt/format.h>

#include <filesystem>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "graspack/instances/br_generator.hpp"
#include "graspack/instances/stream.hpp"
#include "graspack/io/atomic_file.hpp"

namespace graspack::app {
namespace {

using namespace instances;

struct PaperOptions {
  std::string instances_dir = "instances";
  std::uint64_t stream_seed = kDefaultStreamSeed;
};

int run_paper(const PaperOptions& o) {
  const int tray_area = BrClass::kContainer[0] * BrClass::kContainer[1];
  fmt::print("Bischoff-Ratcliff streams (tray {} x {} mm, stream seed {})\n", BrClass::kContainer[0],
             BrClass::kContainer[1], o.stream_seed);
  fmt::print("{:<6}{:>9}{:>7}{:>10}{:>10}{:>10}{:>16}\n", "class", "problems", "types", "items", "min", "max",
             "footprint/tray");
  for (int c = 1; c <= 7; ++c) {
    const std::string label = BrClass::name(c);
    const std::string path = (std::filesystem::path(o.instances_dir) / "streams" / (label + ".csv")).string();
    io::AtomicFile out(path);
    write_stream_csv_header(out.stream());
    long total = 0, lo = 1L << 40, hi = 0;
    double ratio = 0;
    for (int p = 1; p <= BrClass::kProblems; ++p) {
      const ItemStream s = make_stream(generate_br_problem(c, p), label, StreamOrder::shuffled, o.stream_seed);
      write_stream_csv_rows(out.stream(), s);
      const long n = static_cast<long>(s.items.size());
      total += n;
      lo = std::min(lo, n);
      hi = std::max(hi, n);
      double area = 0;
      for (const auto& it : s.items) area += double(it.length_mm) * it.width_mm;
      ratio += area / tray_area;
    }
    out.commit();
    fmt::print("{:<6}{:>9}{:>7}{:>10.1f}{:>10}{:>10}{:>15.2f}x\n", label, BrClass::kProblems,
               BrClass::kBoxTypes[static_cast<std::size_t>(c)], double(total) / BrClass::kProblems, lo, hi,
               ratio / BrClass::kProblems);
  }
  fmt::print("Streams written to {}/streams/BR1..BR7.csv\n", o.instances_dir);
  return 0;
}

}  // namespace

Runner add_paper(CLI::App& app) {
  auto o = std::make_shared<PaperOptions>();
  app.description(
      "Run the experiments behind the paper's results with embedded defaults and print graspack's\n"
      "figures beside the paper's. Currently: regenerate the BR1-BR7 item streams and summarise them.");
  app.add_option("--instances", o->instances_dir, "Folder that receives streams/BR1..BR7.csv")->capture_default_str();
  app.add_option("--stream-seed", o->stream_seed, "Seed of the arrival-order shuffle")->capture_default_str();
  return [o] { return run_paper(*o); };
}

}  // namespace graspack::app
