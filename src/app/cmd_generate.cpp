// graspack generate: Bischoff-Ratcliff instances and item streams.
#include <fmt/format.h>

#include <filesystem>

#include <chrono>

#include "commands.hpp"
#include "graspack/runner/metadata.hpp"
#include "graspack/instances/br_generator.hpp"
#include "graspack/instances/stream.hpp"
#include "graspack/instances/thpack.hpp"
#include "graspack/io/atomic_file.hpp"
#include "graspack/runner/options.hpp"

namespace graspack::app {
namespace {

using namespace instances;

struct GenerateOptions {
  std::string br_class;
  std::string from;
  std::string problems;
  std::string format;
  bool stream = false;
  std::uint64_t stream_seed = kDefaultStreamSeed;
  std::string order = "shuffled";
  std::string label;
  std::string out = "-";
};

int run_generate(const GenerateOptions& o, io::Overwrite overwrite) {
  const auto t0 = std::chrono::steady_clock::now();
  io::check_outputs({{"--out", o.out}, {"--out's sidecar", sidecar_for(o.out)}}, overwrite);
  std::vector<Problem> problems;
  std::string label;
  if (!o.from.empty()) {
    label = o.label.empty() ? std::filesystem::path(o.from).stem().string() : o.label;
    problems = o.problems.empty() ? read_thpack_file(o.from)
                                  : read_thpack_problems(o.from, parse_ranges(o.problems, 1, Limits::kMaxProblems, "--problems"));
  } else {
    const int c = naming("--class", [&] { return BrClass::parse(o.br_class); });
    label = o.label.empty() ? BrClass::name(c) : o.label;
    for (int k : parse_ranges(o.problems.empty() ? "1-100" : o.problems, 1, BrClass::kProblems, "--problems"))
      problems.push_back(generate_br_problem(c, k));
  }
  if (!is_valid_label(label))
    throw std::invalid_argument(fmt::format("label '{}' may hold only letters, digits, '_', '-', '.' (use --label)", label));

  const std::string format = o.format.empty() ? (o.stream ? "csv" : "thpack") : o.format;
  if (o.stream && format != "csv")
    throw std::invalid_argument("--stream writes CSV only: use --format csv or leave --format out");

  io::AtomicFile out(o.out, overwrite);
  if (o.stream) {
    const StreamOrder order = o.order == "file" ? StreamOrder::file : StreamOrder::shuffled;
    write_stream_csv_header(out.stream());
    for (const Problem& p : problems) write_stream_csv_rows(out.stream(), make_stream(p, label, order, o.stream_seed));
  } else if (format == "thpack") {
    write_thpack(out.stream(), problems);
  } else {
    write_box_types_csv(out.stream(), label, problems);
  }
  io::OutputSet outputs(overwrite);
  out.commit_with(outputs);
  add_sidecar(outputs, o.out, "generate", std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  outputs.commit();
  return 0;
}

}  // namespace

Runner add_generate(CLI::App& app) {
  auto o = std::make_shared<GenerateOptions>();
  app.description(
      "Generate Bischoff-Ratcliff container-loading instances (BR0-BR15, exactly as published for BR1-BR7)\n"
      "or the online 2D item streams derived from them, or read a thpack file and convert it.\n"
      "Examples:\n"
      "  graspack generate --class BR3 --format thpack --out BR3.txt\n"
      "  graspack generate --class BR3 --stream --stream-seed 7 --out BR3.csv\n"
      "  graspack generate --from instances/published/thpack1.txt --stream --out BR1.csv");
  auto* cls = app.add_option("--class", o->br_class, "Instance class to generate: BR0..BR15 (or 0..15)");
  auto* from = app.add_option("--from", o->from, "Read problems from this thpack file instead of generating them")
                   ->check(CLI::ExistingFile);
  cls->excludes(from);
  from->excludes(cls);
  app.add_option("--problems", o->problems,
                 "Problems to emit, as a range list like 1-100 or 1-5,7 (default: all; a class has 1-100)");
  app.add_option("--format", o->format,
                 "Output format: thpack (OR-Library layout) or csv (tidy; one row per box type, or per item "
                 "with --stream). Default: thpack, or csv with --stream")
      ->check(CLI::IsMember({"thpack", "csv"}));
  app.add_flag("--stream", o->stream,
               "Write the online 2D item stream: one row per box in arrival order, footprint = the allowed "
               "resting orientation with the largest area (mm)");
  app.add_option("--stream-seed", o->stream_seed, "Seed of the arrival-order shuffle (default 1)")->check(seed_check())->capture_default_str();
  app.add_option("--order", o->order, "Arrival order: shuffled (seeded Fisher-Yates) or file (box type order)")
      ->check(CLI::IsMember({"shuffled", "file"}))
      ->capture_default_str();
  app.add_option("--label", o->label,
                 "Value of the class column (default: BRk for --class, the file's stem for --from)");
  app.add_option("--out", o->out, "Output file; - is standard output (default -). Written atomically.")
      ->capture_default_str();
  app.callback([&app, cls, from] {
    if (cls->count() == 0 && from->count() == 0) throw CLI::RequiredError("--class or --from");
    (void)app;
  });
  return [o](const Context& ctx) { return run_generate(*o, ctx.overwrite); };
}

}  // namespace graspack::app
