// graspack merge: shard CSVs of one experiment -> the CSV of an unsharded run.
#include <fmt/format.h>

#include "graspack/runner/cells.hpp"
#include "commands.hpp"

namespace graspack::app {

Runner add_merge(CLI::App& app) {
  struct Options {
    std::vector<std::string> files;
    std::string out;
  };
  auto o = std::make_shared<Options>();
  app.description(
      "Join the shard CSVs of one experiment (written by `graspack run --shard K/N`) into exactly the CSV an\n"
      "unsharded run writes. Each shard is found through its sidecar (NAME.meta.json), which says which cells\n"
      "it holds; all N shards must be given, once each, in any order. Experiments with a second output (tidy's\n"
      "summary) get it merged too, as OUT_summary.csv. A metadata sidecar for OUT is written beside it.\n"
      "Example:\n"
      "  graspack run experiments/density.toml --shard 1/2\n"
      "  graspack run experiments/density.toml --shard 2/2\n"
      "  graspack merge results/density.part-*-of-2.csv --out results/density.csv --force");
  app.add_option("files", o->files, "The shard CSVs")->required()->check(CLI::ExistingFile);
  app.add_option("--out", o->out, "Merged CSV")->required();
  return [o](const Context& ctx) {
    merge_shards(o->files, o->out, ctx.overwrite);
    fmt::print("merged {} shards -> {}\n", o->files.size(), o->out);
    return 0;
  };
}

}  // namespace graspack::app
