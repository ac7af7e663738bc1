// graspack regress: re-run the stored regression instances and compare with
// the expected outputs (placements, exact densities, grasp outcomes; never
// timings). A change that alters a layout or a grasp fails until the expected
// file is updated on purpose with --update.
#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <memory>
#include <tuple>

#include "commands.hpp"
#include "graspack/grasp/evaluate.hpp"
#include "graspack/grasp/grasp_planner.hpp"
#include "graspack/grasp/target.hpp"
#include "graspack/core/prng.hpp"
#include "graspack/instances/stream.hpp"
#include "graspack/io/atomic_file.hpp"
#include "graspack/io/csv.hpp"
#include "graspack/io/error.hpp"
#include "graspack/validation/packing_adapter.hpp"
#include "graspack/vision/modeller.hpp"
#include "graspack/vision/scene.hpp"
#include "graspack/experiment/pack_sweep.hpp"

namespace graspack::app {
namespace {

namespace fs = std::filesystem;
using Key = std::tuple<std::string, std::string, std::string, std::string>;  // kind, case, variant, quantity

// Out of line: inlined into the loops below, GCC 12 at -O3 raises a false -Wrestrict.
[[gnu::noinline]] Key key(std::string_view kind, const std::string& id, const std::string& variant, std::string_view quantity) {
  return Key{std::string(kind), id, variant, std::string(quantity)};
}

struct RegressOptions {
  std::string dir = "instances/regression";
  std::string expected = "results/regression/expected.csv";
  bool update = false;
};

void packing_cases(const std::string& dir, std::map<Key, std::string>& out) {
  const auto streams = instances::read_stream_csv_file((fs::path(dir) / "streams.csv").string(), 587, 233);
  for (const auto& s : streams) {
    const std::string id = fmt::format("{}-{}-{}", s.label, s.problem, s.stream_seed);
    const auto boxes = item_boxes(s);
    for (const auto& [mname, m] : {std::pair{"none", packing::Margins::none()}, std::pair{"gripper", packing::Margins::of(packing::Gripper{})}})
      for (packing::Algorithm a : packing::all_algorithms()) {
        packing::PackParameters p;
        p.algorithm = a;
        p.margins = m;
        const packing::Layout l = packing::pack_stream(packing::from_mm(587), packing::from_mm(233), boxes, p, false);
        const validation::Report r = validation::validate(validation::from_layout(l));
        std::uint64_t h = 0xcbf29ce484222325ull;
        for (const auto& pl : l.placements) {
          const std::string cell = pl ? fmt::format("{},{},{},{},{};", pl->item.x, pl->item.y, pl->item.w, pl->item.h, pl->rotated) : "-;";
          h = core::mix_seed(h, core::fnv1a64(cell));
        }
        const std::string variant = fmt::format("{}/{}", packing::name(a), mname);
        out[key("pack", id, variant, "placed")] = fmt::format("{}", l.placed());
        out[key("pack", id, variant, "exact_density")] = r.density_exact;
        out[key("pack", id, variant, "valid")] = std::string(r.valid() ? "1" : "0");
        out[key("pack", id, variant, "layout_hash")] = fmt::format("{:016x}", h);
      }
  }
}

void grasp_cases(const std::string& dir, std::map<Key, std::string>& out) {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(fs::path(dir) / "scenes"))
    if (e.path().extension() == ".json") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  for (const fs::path& f : files) {
    const vision::Scene s = vision::parse_scene(f.string());
    const auto models = vision::model_objects(vision::render(s), s.camera);
    const std::string id = f.stem().string();
    out[key("grasp", id, std::string("-"), "models")] = fmt::format("{}", models.size());
    const auto target = grasp::choose_target(models);
    if (!target) continue;
    const auto truth = vision::ground_truth(s);
    for (const grasp::PlannerInfo& info : grasp::grasp_planners()) {  // every registered planner
      const std::string v(info.name);
      const auto plan = grasp::make_grasp_planner(info.name)->plan(models[target->model], target->obstacles, s.camera, {});
      out[key("grasp", id, v, "status")] = std::string(grasp::name(plan.status));
      if (plan.status != grasp::PlanStatus::ok) continue;
      const grasp::Grasp& g = plan.grasps.front();
      out[key("grasp", id, v, "outcome")] =
          std::string(grasp::name(grasp::evaluate_grasp(g, truth, static_cast<int>(truth.size()) - 1).outcome));
      out[key("grasp", id, v, "width_mm")] = fmt::format("{:.2f}", g.width_mm);
      out[key("grasp", id, v, "yaw_deg")] = fmt::format("{:.2f}", std::remainder(g.yaw, CV_PI) * 180 / CV_PI);
      out[key("grasp", id, v, "x_mm")] = fmt::format("{:.2f}", g.x_mm);
      out[key("grasp", id, v, "y_mm")] = fmt::format("{:.2f}", g.y_mm);
    }
  }
}

std::map<Key, std::string> read_expected(const std::string& path) {
  std::map<Key, std::string> m;
  const io::CsvTable t = io::CsvTable::read(path, {"kind", "case", "variant", "quantity", "value"});
  for (std::size_t r = 0; r < t.size(); ++r)
    m[{std::string(t.text(r, "kind")), std::string(t.text(r, "case")), std::string(t.text(r, "variant")),
       std::string(t.text(r, "quantity"))}] = std::string(t.text(r, "value"));
  return m;
}

int run_regress(const RegressOptions& o, io::Overwrite) {
  std::map<Key, std::string> now;
  packing_cases(o.dir, now);
  grasp_cases(o.dir, now);
  std::map<Key, std::string> before;
  const bool have = fs::exists(o.expected);
  if (have) before = read_expected(o.expected);
  std::vector<std::string> diffs;
  const auto name = [](const Key& k) { return fmt::format("{} {} {} {}", std::get<0>(k), std::get<1>(k), std::get<2>(k), std::get<3>(k)); };
  for (const auto& [k, v] : now) {
    const auto it = before.find(k);
    if (it == before.end()) diffs.push_back(fmt::format("new      {} = {}", name(k), v));
    else if (it->second != v) diffs.push_back(fmt::format("changed  {}: expected {}, got {}", name(k), it->second, v));
  }
  for (const auto& [k, v] : before)
    if (!now.count(k)) diffs.push_back(fmt::format("missing  {} (expected {})", name(k), v));
  for (const auto& d : diffs) fmt::print("{}\n", d);
  if (o.update) {
    // --update is the explicit request to replace the expectation
    io::AtomicFile f(o.expected, io::Overwrite::replace);
    io::CsvWriter w(f.stream(), {"kind", "case", "variant", "quantity", "value"});
    for (const auto& [k, v] : now) w.row(std::get<0>(k), std::get<1>(k), std::get<2>(k), std::get<3>(k), v);
    f.commit();
    fmt::print("{} values written to {} ({} changed)\n", now.size(), o.expected, diffs.size());
    return 0;
  }
  if (!have) throw io::InputError(o.expected, 0, "no expected results: create them with graspack regress --update");
  fmt::print("{} values checked: {} differ{}\n", now.size(), diffs.size(),
             diffs.empty() ? "" : " (if the change is intended: graspack regress --update)");
  return diffs.empty() ? 0 : 1;
}

}  // namespace

Runner add_regress(CLI::App& app) {
  auto o = std::make_shared<RegressOptions>();
  app.description(
      "Re-run the stored regression instances (21 Bischoff-Ratcliff streams x every algorithm x two margin\n"
      "settings; nine camera scenes) and compare placements, exact densities and grasp outcomes with the\n"
      "expected file. Exit 1 on any difference; --update rewrites the file and prints what changed.");
  app.add_option("--dir", o->dir, "Folder with streams.csv and scenes/*.json")->capture_default_str();
  app.add_option("--expected", o->expected, "Expected results CSV (kind,case,variant,quantity,value)")->capture_default_str();
  app.add_flag("--update", o->update, "Write the current results as the new expectation");
  return [o](const Context& ctx) { return run_regress(*o, ctx.overwrite); };
}

}  // namespace graspack::app
