// Grasp planning speed, object model included (paper: 26.51 ms mean,
// 34.45 ms max over 6,000 runs). One thread, 640 x 480, one object.
//   build/release/bench/grasp_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <opencv2/core/utility.hpp>

#include "graspack/grasp/planner.hpp"
#include "graspack/vision/modeller.hpp"
#include "graspack/vision/scene.hpp"

namespace {
using namespace graspack;

void BM_ModelAndPlan(benchmark::State& state, const std::string& shape) {
  cv::setNumThreads(1);
  vision::Scene s;
  s.seed = 3;
  vision::SceneObject o;
  o.spec.name = shape;
  o.x_mm = 15;
  o.y_mm = -10;
  o.theta = 0.7;
  s.objects = {o};
  const cv::Mat img = vision::render(s);
  double hough = 0, pairing = 0, refine = 0;
  std::size_t n = 0;
  for (auto _ : state) {
    const auto models = vision::model_objects(img, s.camera);
    const auto plan = grasp::plan_grasps(models.front(), s.camera);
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

BENCHMARK_CAPTURE(BM_ModelAndPlan, rattle, std::string("rattle"))->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ModelAndPlan, salt_shaker, std::string("salt_shaker"))->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ModelAndPlan, pepper_shaker, std::string("pepper_shaker"))->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ModelAndPlan, remote_control, std::string("remote_control"))->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ModelAndPlan, music_player, std::string("music_player"))->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ModelAndPlan, box, std::string("box"))->Unit(benchmark::kMicrosecond);
BENCHMARK_MAIN();
