#include "graspack/experiment/paper.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <filesystem>
#include <map>
#include <numeric>
#include <ostream>
#include <set>
#include <sstream>
#include <toml++/toml.h>
#include <variant>

#include "graspack/core/prng.hpp"
#include "graspack/analysis/compare.hpp"
#include "graspack/experiment/definition.hpp"
#include "graspack/runner/metadata.hpp"
#include "graspack/runner/options.hpp"
#include "graspack/experiment/pack_sweep.hpp"
#include "graspack/instances/br_generator.hpp"
#include "graspack/instances/stream.hpp"
#include "graspack/io/csv.hpp"
#include "graspack/io/error.hpp"
#include "graspack/io/text.hpp"
#include "graspack/packing/algorithm.hpp"

namespace graspack::experiment {
using namespace graspack::runner;  // the kinds run on the runner
using namespace graspack::analysis;
namespace fs = std::filesystem;

namespace {

// The quick-look overrides (--trials, --tables, --problems) and the plots
// folder, as keys: each applies to every part whose kind has that key.
struct Override {
  std::string key, literal, tag;  // tag: in the part's identity
};

std::vector<Override> overrides_of(const PaperOptions& o, const std::string& draw_dir) {
  std::vector<Override> out;
  if (o.trials) out.push_back({"trials", std::to_string(*o.trials), fmt::format("trials={}", *o.trials)});
  if (o.tables) out.push_back({"scenes", std::to_string(*o.tables), fmt::format("tables={}", *o.tables)});
  if (o.problems) {
    (void)parse_ranges(*o.problems, 1, 100000, "--problems");
    out.push_back({"problems", fmt::format("\"{}\"", *o.problems), "problems=" + *o.problems});
  }
  out.push_back({"draw", draw_dir, ""});  // pictures go to the plots folder under the part's file name for them
  return out;
}

// The part's definition with the overrides its kind takes; `identity` gets their tags.
std::string overridden(const std::string& text, const std::string& file, const Experiment& x, const std::vector<Override>& overrides,
                       std::string& identity) {
  toml::table root = toml::parse(text, file);
  const auto& kinds = experiment_kind_infos();
  const auto kind = std::find_if(kinds.begin(), kinds.end(), [&](const KindInfo& k) { return k.name == x.kind; });
  for (const Override& ov : overrides)
    for (const Key& k : kind->keys()) {
      if (k.name != ov.key || k.section.empty()) continue;
      toml::table* section = root[k.section].as_table();
      if (!section) continue;
      if (ov.key == "draw") {
        if (const auto d = (*section)[k.name].value<std::string>(); d && !d->empty())
          section->insert_or_assign(k.name, (fs::path(ov.literal) / fs::path(*d).filename()).string());
        continue;
      }
      section->insert_or_assign(k.name, *toml::parse("v = " + ov.literal).get("v"));
      if (!ov.tag.empty()) identity += ":" + ov.tag;
    }
  std::ostringstream out;
  out << root;
  return out.str();
}

}  // namespace

std::vector<PaperPart> paper_parts(const PaperOptions& o) {
  std::vector<fs::path> files;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(o.experiments_dir, ec))
    if (e.path().extension() == ".toml") files.push_back(e.path());
  if (ec) throw io::InputError(o.experiments_dir, 0, "cannot list the paper's experiment files: " + ec.message());
  std::sort(files.begin(), files.end());
  if (files.empty()) throw io::InputError(o.experiments_dir, 0, "holds no experiment files (*.toml)");
  std::set<std::string> wanted(o.only.begin(), o.only.end());
  const std::vector<Override> overrides = overrides_of(o, o.plots_dir);
  std::vector<PaperPart> parts;
  for (const fs::path& f : files) {
    const std::string text = io::TextFile::read(f.string(), std::size_t{1} << 20).text();
    PaperPart p;
    p.file = f.string();
    const Experiment as_written = parse_experiment(text, p.file);
    const std::string stem = f.stem().string();
    if (!wanted.empty() && !wanted.erase(as_written.name) && !wanted.erase(stem)) continue;
    // What is computed: the definition and the overrides (not where it goes).
    p.identity = fmt::format("{}:{:016x}", as_written.name, core::fnv1a64(text));
    p.experiment = parse_experiment(overridden(text, p.file, as_written, overrides, p.identity), p.file);
    p.out = (fs::path(o.results_dir) / fs::path(p.experiment.output).filename()).string();
    parts.push_back(std::move(p));
  }
  if (!wanted.empty())
    throw std::invalid_argument(fmt::format("--only: no part named '{}' in {}", *wanted.begin(), o.experiments_dir));
  return parts;
}

std::vector<io::OutputSpec> part_outputs(const PaperPart& p) {
  std::vector<io::OutputSpec> out = {{p.experiment.name + "'s sidecar", metadata_path(p.out)}};
  for (io::OutputSpec o : std::visit([&](const auto& sweep) { return sweep_outputs(sweep, p.out); }, p.experiment.sweep)) {
    o.flag = p.experiment.name + (o.flag == "rows" ? "" : "'s " + o.flag);
    out.push_back(std::move(o));
  }
  return out;
}

/// A part is done when its sidecar records this identity for the whole run
/// and every output it lists is there.
bool part_done(const PaperPart& p) {
  const std::string meta = metadata_path(p.out);
  std::error_code ec;
  if (!fs::is_regular_file(meta, ec)) return false;
  try {
    const auto j = nlohmann::json::parse(io::TextFile::read(meta, std::size_t{1} << 20).text());
    const auto& s = j.at("shard");
    if (s.at("identity").get<std::string>() != p.identity || s.at("n").get<int>() != 1) return false;
    for (const auto& o : s.at("outputs"))
      if (!fs::exists(fs::path(meta).parent_path() / o.at("path").get<std::string>(), ec)) return false;
    return true;
  } catch (const std::exception&) {
    return false;  // not a sidecar of ours: run the part
  }
}

int run_paper_parts(const std::vector<PaperPart>& parts, const PaperOptions& o, std::ostream& log) {
  int ran = 0;
  for (const PaperPart& p : parts) {
    if (o.control.resume && part_done(p)) {
      log << fmt::format("{}: done before, skipped ({})\n", p.experiment.name, p.out);
      continue;
    }
    RunControl ctl = o.control;
    ctl.config = p.file;
    const ExperimentRun run = run_experiment(p.experiment, p.out, ctl, p.identity);
    log << fmt::format("{}: {} cells ({} resumed) in {:.1f} s -> {}\n", p.experiment.name, run.cells.total,
                       run.cells.resumed, run.cells.seconds, p.out);
    ++ran;
  }
  return ran;
}

namespace {

fs::path stream_file(const PaperOptions& o, int c) {
  return fs::path(o.instances_dir) / "streams" / (instances::BrClass::name(c) + ".csv");
}

}  // namespace

std::vector<io::OutputSpec> paper_run_outputs(const std::vector<PaperPart>& parts, const PaperOptions& o) {
  std::vector<io::OutputSpec> outputs;
  for (int c = 1; c <= 7; ++c) {
    std::error_code ec;
    if (!o.control.resume || !fs::is_regular_file(stream_file(o, c), ec)) outputs.push_back({"--instances", stream_file(o, c).string()});
  }
  for (const PaperPart& p : parts)
    if (!o.control.resume || !part_done(p))
      for (auto& spec : part_outputs(p)) outputs.push_back(std::move(spec));
  return outputs;
}

std::vector<io::OutputSpec> paper_report_outputs(const PaperOptions& o) {
  const fs::path dir(o.results_dir);
  std::vector<io::OutputSpec> files = {{"--results", (dir / "SUMMARY.md").string()},
                                       {"--results", (dir / "paper.meta.json").string()}};
  // The pictures plots/plot_paper.py draws (a test keeps this list and the script in step).
  for (const char* png : {"density_per_class.png", "density_vs_margin.png", "grasp_success.png", "timing.png",
                          "layout_figure3.png"})
    files.push_back({"--plots", (fs::path(o.plots_dir) / png).string()});
  return files;
}

void write_paper_streams(const PaperOptions& o, io::Overwrite overwrite) {
  using namespace instances;
  for (int c = 1; c <= 7; ++c) {
    std::error_code ec;
    if (o.control.resume && fs::is_regular_file(stream_file(o, c), ec)) continue;
    io::AtomicFile out(stream_file(o, c).string(), overwrite);
    write_stream_csv_header(out.stream());
    for (int p = 1; p <= BrClass::kProblems; ++p)
      write_stream_csv_rows(out.stream(), make_stream(generate_br_problem(c, p), BrClass::name(c), StreamOrder::shuffled,
                                                      kDefaultStreamSeed));
    out.commit();
  }
}

}  // namespace graspack::experiment
