// The tray loop's added cost per step (issue 18): matching the tray image's
// models to the stored objects, checking them, and rebuilding the delivery
// planner's free regions on the observed boxes. The image and its models
// are the regrasp check's, which the open executor makes already; their
// cost (vision_bench) is reported beside it for scale.
//   build/release/bench/executor_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <opencv2/core/utility.hpp>

#include "graspack/executor/observe.hpp"
#include "graspack/executor/tidy.hpp"
#include "graspack/vision/modeller.hpp"

namespace {
using namespace graspack;

/// A tray tidied from a seeded table of `n` objects (no robot errors), its
/// image's models and where the executor expects each object.
struct Tray {
  std::vector<vision::ObjectModel> models;
  std::vector<vision::Box> expected;
  executor::TidyParams params;
};

Tray make_tray(int n) {
  Tray t;
  t.params.loop = executor::TrayLoop::observe;
  t.params.regrasp_check = false;
  const executor::TidyResult r = executor::tidy(executor::random_table(n, 3), t.params, 3);
  t.models = vision::model_objects(vision::render(r.tray_scene), r.tray_scene.camera, t.params.tray_modeller);
  for (const auto& m : t.models) t.expected.push_back(m.box_mm);  // as last seen
  return t;
}

void BM_ObserveTray(benchmark::State& state) {
  cv::setNumThreads(1);
  const Tray t = make_tray(static_cast<int>(state.range(0)));
  executor::ObserveParams op;
  op.tray_w_mm = t.params.tray_w_mm;
  op.tray_h_mm = t.params.tray_h_mm;
  packing::OnlinePacker packer(packing::from_mm(op.tray_w_mm), packing::from_mm(op.tray_h_mm), t.params.packing);
  for (auto _ : state) {
    const executor::TrayObservation o = executor::observe_tray(t.models, t.expected, op);
    packer.observe(o.tray_items);
    benchmark::DoNotOptimize(packer.free_region_count());
  }
  state.counters["stored"] = static_cast<double>(t.expected.size());
}

/// For scale: modelling the same tray image with the default modeller
/// (second argument 0: what the open executor's regrasp check does anyway)
/// and with the loop's finer detection grid (1); the difference is what the
/// loop adds by modelling it finer.
void BM_ModelTrayImage(benchmark::State& state) {
  cv::setNumThreads(1);
  executor::TidyParams p;
  p.loop = executor::TrayLoop::observe;
  p.regrasp_check = false;
  const executor::TidyResult r = executor::tidy(executor::random_table(static_cast<int>(state.range(0)), 3), p, 3);
  const cv::Mat image = vision::render(r.tray_scene);
  const vision::ModellerParams modeller = state.range(1) ? p.tray_modeller : vision::ModellerParams{};
  for (auto _ : state) benchmark::DoNotOptimize(vision::model_objects(image, r.tray_scene.camera, modeller).size());
  state.counters["stored"] = static_cast<double>(r.tray_scene.objects.size());
}

}  // namespace

BENCHMARK(BM_ObserveTray)->Arg(10)->Arg(25)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ModelTrayImage)->ArgsProduct({{10, 25}, {0, 1}})->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
