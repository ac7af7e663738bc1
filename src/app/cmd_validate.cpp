// graspack validate: exact check of saved layouts (trace + optional regions).
#include <fmt/format.h>

#include "commands.hpp"
#include "graspack/packing/layout_io.hpp"
#include "graspack/validation/packing_adapter.hpp"

namespace graspack::app {
namespace {

struct ValidateOptions {
  std::string trace, regions;
  bool quiet = false;
};

int run_validate(const ValidateOptions& o, io::Overwrite) {  // writes nothing
  const std::vector<packing::StoredLayout> layouts = packing::read_layouts(o.trace, o.regions);
  std::size_t failed = 0, placements = 0;
  for (const auto& l : layouts) {
    const validation::Report r = validation::validate(validation::from_stored(l));
    placements += l.rows.size();
    const std::string id = fmt::format("{} problem {} seed {} {} ({})", l.key.label, l.key.problem, l.key.stream_seed,
                                       l.key.algorithm, l.key.split);
    if (r.valid()) {
      if (!o.quiet)
        fmt::print("valid    {}: {} items, density {:.4f} = {}\n", id, l.rows.size(), r.density, r.density_exact);
      continue;
    }
    ++failed;
    fmt::print("INVALID  {} (trace line {}): {} violation(s)\n", id, l.first_line, r.violations.size());
    for (const auto& v : r.violations) fmt::print("  {}\n", v.message);
  }
  fmt::print("{} layouts, {} placements{}: {} invalid\n", layouts.size(), placements,
             o.regions.empty() ? " (free regions not checked: no --regions)" : "", failed);
  return failed == 0 ? 0 : 1;
}

}  // namespace

Runner add_validate(CLI::App& app) {
  auto o = std::make_shared<ValidateOptions>();
  app.description(
      "Check saved layouts exactly (CGAL, rational arithmetic): every item inside the tray, no two items\n"
      "overlapping, both jaw zones inside the tray and free of other items, and with --regions every free\n"
      "region free and their union exactly the free space. Exit 0 when all are valid, 1 when any is not,\n"
      "2 on malformed input.\n"
      "Example:\n"
      "  graspack pack --class BR3 --problems 1-5 --margins gripper --trace t.csv --regions r.csv\n"
      "  graspack validate --trace t.csv --regions r.csv");
  app.add_option("--trace", o->trace, "Trace CSV written by graspack pack --trace")->required()->check(CLI::ExistingFile);
  app.add_option("--regions", o->regions, "Free regions CSV written by graspack pack --regions")->check(CLI::ExistingFile);
  app.add_flag("--quiet", o->quiet, "Print only invalid layouts and the summary");
  return [o](const Context& ctx) { return run_validate(*o, ctx.overwrite); };
}

}  // namespace graspack::app
