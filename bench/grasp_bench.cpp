// Grasp planning speed, object model included (paper: 26.51 ms mean,
// 34.45 ms max over 6,000 runs; issue 15's target for the antipodal planner:
// mean <= 1.5 ms, max <= 5 ms). One thread, 640 x 480, one object; every
// registered planner on the paper's objects and one member of each family.
//   build/release/bench/grasp_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
//   build/release/bench/grasp_bench --benchmark_filter=antipodal
#include <benchmark/benchmark.h>

#include <opencv2/core/utility.hpp>

#include "graspack/grasp/grasp_planner.hpp"
#include "graspack/grasp/target.hpp"
#include "graspack/vision/modeller.hpp"
#include "graspack/vision/scene.hpp"

namespace {
using namespace graspack;

void BM_ModelAndPlan(benchmark::State& state, const std::string& planner_name, const std::string& shape) {
  cv::setNumThreads(1);
  vision::Scene s;
  s.seed = 3;
  s.render.shadow = true;  // as `graspack grasp` renders by default
  vision::SceneObject o;
  o.spec.name = shape;
  o.spec.seed = 3;
  o.x_mm = 15;
  o.y_mm = -10;
  o.theta = 0.7;
  s.objects = {o};
  const cv::Mat img = vision::render(s);
  // As the grasp experiments model it: synthetic objects are flat, so the
  // raised-tops stage is skipped (vision::modeller_params_for).
  const vision::ModellerParams params = vision::modeller_params_for(s);
  const auto planner = grasp::make_grasp_planner(planner_name);
  double hough = 0, pairing = 0, refine = 0;
  std::size_t n = 0;
  for (auto _ : state) {
    const auto models = vision::model_objects(img, s.camera, params);
    const auto target = grasp::choose_target(models);
    if (!target) {
      state.SkipWithError("no object modelled");
      return;
    }
    const auto plan = planner->plan(models[target->model], target->obstacles, s.camera, core::Gripper{});
    hough += plan.timings.hough_us;
    pairing += plan.timings.pairing_us;
    refine += plan.timings.refine_us;
    ++n;
    benchmark::DoNotOptimize(plan.grasps.data());
  }
  state.counters["hough_us"] = hough / static_cast<double>(n);
  state.counters["pairing_us"] = pairing / static_cast<double>(n);
  state.counters["refine_us"] = refine / static_cast<double>(n);
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> shapes = vision::paper_objects();
  for (const auto& f : vision::shape_families()) shapes.push_back(f);
  for (const auto& p : grasp::grasp_planners())
    for (const auto& shape : shapes)
      benchmark::RegisterBenchmark(("BM_ModelAndPlan/" + std::string(p.name) + "/" + shape).c_str(), BM_ModelAndPlan,
                                   std::string(p.name), shape)
          ->Unit(benchmark::kMicrosecond);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
