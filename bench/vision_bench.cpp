// Object modeller speed: one 640 x 480 image, one object, one thread.
//   build/release/bench/vision_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <opencv2/core/utility.hpp>

#include "graspack/vision/modeller.hpp"
#include "graspack/vision/scene.hpp"

namespace {
using namespace graspack::vision;

Scene one_object(const std::string& shape, bool shadow) {
  Scene s;
  s.seed = 7;
  s.render.shadow = shadow;
  SceneObject o;
  o.spec.name = shape;
  o.x_mm = 20;
  o.y_mm = -10;
  o.theta = 0.5;
  s.objects = {o};
  return s;
}

/// Models the rendered scene once per iteration, one thread.
void measure(benchmark::State& state, const Scene& s, const ModellerParams& p = {}) {
  cv::setNumThreads(1);
  const cv::Mat img = render(s);
  std::size_t found = 0;
  for (auto _ : state) {
    const auto models = model_objects(img, s.camera, p);
    found = models.size();
    benchmark::DoNotOptimize(models.data());
  }
  state.counters["objects"] = static_cast<double>(found);
}

void BM_ModelOneObject(benchmark::State& state, const std::string& shape, bool shadow) {
  measure(state, one_object(shape, shadow));
}

/// The remote control with its shadow at another noise level. At 8 grey
/// levels the image is blurred first (sensor_noise.hpp); at the default 2,
/// without the stage, against remote_control_shadow: the noise estimate's cost.
void BM_ModelNoisy(benchmark::State& state, double noise, bool smooth) {
  Scene s = one_object("remote_control", true);
  s.render.noise = noise;
  ModellerParams p;
  p.smooth_noise = smooth;
  measure(state, s, p);
}

/// remote_control_shadow with the faint-object stage (dim_objects.hpp) off
/// or always on: against it (where the stage does not run, something being
/// found), the stage's cost.
void BM_ModelFaintStage(benchmark::State& state, ModellerParams::FaintObjects faint) {
  ModellerParams p;
  p.faint_objects = faint;
  measure(state, one_object("remote_control", true), p);
}

void BM_ModelSixObjects(benchmark::State& state, bool heights) {
  Scene s;
  s.seed = 9;
  const char* names[] = {"remote_control", "rattle", "salt_shaker", "pepper_shaker", "music_player", "box"};
  const double xs[] = {-120, 90, -150, -60, 150, 20}, ys[] = {80, -60, -110, -110, 100, 0};
  for (int i = 0; i < 6; ++i) {
    SceneObject o;
    o.spec.name = names[i];
    o.x_mm = xs[i];
    o.y_mm = ys[i];
    o.theta = 0.3 * i;
    s.objects.push_back(o);
  }
  ModellerParams p;
  p.estimate_heights = heights;  // the raised-tops stage's cost: these objects are flat
  measure(state, s, p);
}

void BM_ModelOverlapping(benchmark::State& state) {
  Scene s;
  s.seed = 5;
  SceneObject below, above;
  below.spec.name = "remote_control";
  below.theta = 0.6;
  above.spec.name = "box";
  above.x_mm = 25;
  above.y_mm = 18;
  above.theta = 1.3;
  s.objects = {below, above};
  measure(state, s);
}

void BM_Render(benchmark::State& state) {
  cv::setNumThreads(1);
  const Scene s = one_object("remote_control", true);
  for (auto _ : state) benchmark::DoNotOptimize(render(s).data);
}

}  // namespace

BENCHMARK_CAPTURE(BM_ModelOneObject, remote_control, std::string("remote_control"), false)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ModelOneObject, box, std::string("box"), false)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ModelOneObject, rattle, std::string("rattle"), false)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ModelOneObject, remote_control_shadow, std::string("remote_control"), true)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ModelNoisy, remote_control_shadow_no_noise_stage, 2.0, false)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ModelNoisy, remote_control_shadow_noise8, 8.0, true)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ModelFaintStage, off, ModellerParams::FaintObjects::off)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ModelFaintStage, always, ModellerParams::FaintObjects::always)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ModelSixObjects, heights, true)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ModelSixObjects, no_heights, false)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ModelOverlapping)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Render)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
