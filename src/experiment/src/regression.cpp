// The regression set: stored instances (item streams, camera scenes) re-run
// with every registered packing algorithm and grasp planner; every value that
// must not change silently (placements, exact densities, grasp outcomes;
// never timings) under a key (kind, case, variant, quantity).
#include "graspack/experiment/regression.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "graspack/core/prng.hpp"
#include "graspack/experiment/pack_sweep.hpp"
#include "graspack/grasp/evaluate.hpp"
#include "graspack/grasp/grasp_planner.hpp"
#include "graspack/grasp/target.hpp"
#include "graspack/instances/stream.hpp"
#include "graspack/io/csv.hpp"
#include "graspack/validation/packing_adapter.hpp"
#include "graspack/vision/modeller.hpp"
#include "graspack/vision/scene.hpp"

namespace graspack::experiment {
using namespace graspack::runner;  // the kinds run on the runner
namespace {

namespace fs = std::filesystem;


// Out of line: inlined into the loops below, GCC 12 at -O3 raises a false -Wrestrict.
[[gnu::noinline]] RegressionKey key(std::string_view kind, const std::string& id, const std::string& variant, std::string_view quantity) {
  return RegressionKey{std::string(kind), id, variant, std::string(quantity)};
}

// One value per layout: its placements in order (with `jaw_axis`, the axis
// each item's jaws close along, which a free jaw axis chooses).
std::string layout_hash(const packing::Layout& l, bool jaw_axis) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (const auto& pl : l.placements) {
    std::string cell = pl ? fmt::format("{},{},{},{},{}", pl->item.x, pl->item.y, pl->item.w, pl->item.h, pl->rotated) : "-";
    if (pl && jaw_axis) cell += pl->jaw_axis == packing::Axis::x ? ",x" : ",y";
    h = core::mix_seed(h, core::fnv1a64(cell + ";"));
  }
  return fmt::format("{:016x}", h);
}

void packing_cases(const std::string& dir, RegressionValues& out) {
  const auto streams = instances::read_stream_csv_file((fs::path(dir) / "streams.csv").string(), 587, 233);
  for (const auto& s : streams) {
    const std::string id = fmt::format("{}-{}-{}", s.label, s.problem, s.stream_seed);
    const auto boxes = item_boxes(s);
    const auto record = [&](const packing::PackParameters& p, const std::string& variant, bool jaw_axis) {
      const packing::Layout l = packing::pack_stream(packing::from_mm(587), packing::from_mm(233), boxes, p, false);
      const validation::Report r = validation::validate(validation::from_layout(l));
      out[key("pack", id, variant, "placed")] = fmt::format("{}", l.placed());
      out[key("pack", id, variant, "exact_density")] = r.density_exact;
      out[key("pack", id, variant, "valid")] = std::string(r.valid() ? "1" : "0");
      out[key("pack", id, variant, "layout_hash")] = layout_hash(l, jaw_axis);
    };
    for (const auto& [mname, m] : {std::pair{"none", packing::Margins::none()}, std::pair{"gripper", packing::Margins::of(packing::Gripper{})}})
      for (packing::Algorithm a : packing::builtin_algorithms()) {
        packing::PackParameters p;
        p.algorithm = a;
        p.margins = m;
        record(p, fmt::format("{}/{}", packing::name(a), mname), false);
      }
    // The margin policies and the free jaw axis, on the paper's objectives
    // (the only ones that take them), with the gripper's margins.
    for (packing::Algorithm a : packing::builtin_algorithms()) {
      if (!a.info().takes_policies) continue;
      for (const auto policy : {packing::MarginPolicy::paper, packing::MarginPolicy::shared, packing::MarginPolicy::jaws,
                                packing::MarginPolicy::jaws_outer})
        for (const bool free_axis : {false, true}) {
          if (policy == packing::MarginPolicy::paper && !free_axis) continue;  // the gripper row above
          packing::PackParameters p;
          p.algorithm = a;
          p.margins = packing::Margins::of(packing::Gripper{});
          p.margins.policy = policy;
          p.margins.free_jaw_axis = free_axis;
          record(p, fmt::format("{}/gripper/{}{}", packing::name(a), packing::name(policy), free_axis ? "+free_jaw_axis" : ""), true);
        }
    }
  }
}

void grasp_cases(const std::string& dir, RegressionValues& out) {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(fs::path(dir) / "scenes"))
    if (e.path().extension() == ".json") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  for (const fs::path& f : files) {
    const vision::Scene s = vision::parse_scene(f.string());
    const auto models = vision::model_objects(vision::render(s), s.camera, vision::modeller_params_for(s));
    const std::string id = f.stem().string();
    out[key("grasp", id, std::string("-"), "models")] = fmt::format("{}", models.size());
    const auto target = grasp::choose_target(models);
    if (!target) continue;
    const auto truth = vision::ground_truth(s);
    for (const grasp::PlannerInfo& info : grasp::builtin_grasp_planners()) {  // every built-in planner
      const std::string v(info.name);
      const auto plan = grasp::make_grasp_planner(info.name)->plan(models[target->model], target->obstacles,
                                                                vision::camera_for(models[target->model], s.camera), {});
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

}  // namespace

RegressionValues compute_regression(const std::string& dir) {
  RegressionValues now;
  packing_cases(dir, now);
  grasp_cases(dir, now);
  return now;
}

RegressionValues read_regression(const std::string& path) {
  RegressionValues m;
  const io::CsvTable t = io::CsvTable::read(path, {"kind", "case", "variant", "quantity", "value"});
  for (std::size_t r = 0; r < t.size(); ++r)
    m[{std::string(t.text(r, "kind")), std::string(t.text(r, "case")), std::string(t.text(r, "variant")),
       std::string(t.text(r, "quantity"))}] = std::string(t.text(r, "value"));
  return m;
}

std::string regression_csv(const RegressionValues& values) {
  std::ostringstream out;
  io::CsvWriter w(out, {"kind", "case", "variant", "quantity", "value"});
  for (const auto& [k, v] : values) w.row(std::get<0>(k), std::get<1>(k), std::get<2>(k), std::get<3>(k), v);
  return out.str();
}

std::vector<std::string> regression_differences(const RegressionValues& expected, const RegressionValues& now) {
  std::vector<std::string> diffs;
  const auto name = [](const RegressionKey& k) { return fmt::format("{} {} {} {}", std::get<0>(k), std::get<1>(k), std::get<2>(k), std::get<3>(k)); };
  for (const auto& [k, v] : now) {
    const auto it = expected.find(k);
    if (it == expected.end()) diffs.push_back(fmt::format("new      {} = {}", name(k), v));
    else if (it->second != v) diffs.push_back(fmt::format("changed  {}: expected {}, got {}", name(k), it->second, v));
  }
  for (const auto& [k, v] : expected)
    if (!now.count(k)) diffs.push_back(fmt::format("missing  {} (expected {})", name(k), v));
  return diffs;
}

}  // namespace graspack::experiment
