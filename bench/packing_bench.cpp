// Delivery planner speed (issue: paper reports <= 1.3 ms per object).
//
//   build/release/bench/packing_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
//
// BM_PackBR7: whole BR7 streams (100 problems, default seed, no margins);
//   us_per_item is the mean planning time per offered item.
// BM_PolicyBR7: bestfitDist on the same streams with the default gripper's
//   margins under each margin policy, fixed and free jaw axis (the policies'
//   target: at most 2x the paper policy per item).
// BM_ItemLatency: every single placement of the 100 BR7 streams timed on its
//   own, 5 times; per placement the fastest run counts (noise floor removed);
//   reports median, p99 and maximum over all placements, and the raw maximum.
// BM_Scaling: 2,000 items of 8-32 mm into a 1024 x 1024 mm tray, the classic
//   MaxRects stress case; the cost per item grows with the free-region count.
// BM_StreamLength: streams of 10 to 10,000 items of 8-32 mm into a square tray
//   whose area equals the items' (so every length fills it alike); the cost
//   per placement as streams grow.
// BM_ObjectiveBR7: bestfitDist on the same streams by its specialised scans
//   (0) and as an objective of one's own (1: builtin_objective, the generic
//   path a user's objective takes), without margins (0), with the gripper's
//   under the paper's policy (1) and under jaws_outer with a free jaw axis (2).
// BM_LookaheadBR7: bestfitDist on the same streams with a window of K
//   arrivals (packing::pack_lookahead): K = 1, 2, 5, 10 (arg 0), greedy (0)
//   or rollout (1) (arg 1), without margins (0) and under jaws_outer with a
//   free jaw axis (2) (arg 2); us_per_item per offered item, to set against
//   BM_ObjectiveBR7's specialised rows (issue 44: K = 5 at most 10x online).
// BM_KnapsackBound: packing::knapsack_bound (GLPK) on problems 1-5 of a class,
//   one per iteration, without margins (0) and with the gripper's (1); the
//   cost of one bound row of experiments/bounds.toml.
#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include <cmath>

#include <algorithm>
#include <chrono>
#include <string>
#include <vector>

#include "graspack/instances/br_generator.hpp"
#include "graspack/core/prng.hpp"
#include "graspack/instances/stream.hpp"
#include "graspack/packing/knapsack_bound.hpp"
#include "graspack/packing/lookahead.hpp"
#include "graspack/packing/objective.hpp"
#include "graspack/packing/online_packer.hpp"

namespace {
using namespace graspack;
using packing::Algorithm;

const std::vector<std::vector<packing::ItemBox>>& br7_streams() {
  static const auto streams = [] {
    std::vector<std::vector<packing::ItemBox>> out;
    for (int p = 1; p <= 100; ++p) {
      const auto s = instances::make_stream(instances::generate_br_problem(7, p), "BR7", instances::StreamOrder::shuffled);
      std::vector<packing::ItemBox> boxes;
      for (const auto& it : s.items) boxes.push_back({it.length_um, it.width_um});
      out.push_back(std::move(boxes));
    }
    return out;
  }();
  return streams;
}

const packing::Length kTrayW = packing::from_mm(587), kTrayH = packing::from_mm(233);

/// Microseconds per one of `n` things: `n` summed over all iterations
/// (kIsRate) or counted in each (kIsIterationInvariantRate).
benchmark::Counter us_per(std::size_t n, benchmark::Counter::Flags rate) {
  return benchmark::Counter(static_cast<double>(std::max<std::size_t>(n, 1)) * 1e-6, rate | benchmark::Counter::kInvert);
}

/// Packs the BR7 streams in turn, one per iteration; us_per_item per offered
/// item, us_per_placement per item placed (a policy that packs more items
/// does more work per stream).
void pack_br7(benchmark::State& state, const packing::PackParameters& prm, std::string label) {
  const auto& streams = br7_streams();
  std::size_t k = 0, items = 0, placed = 0;
  for (auto _ : state) {
    const auto& s = streams[k++ % streams.size()];
    packing::OnlinePacker p(kTrayW, kTrayH, prm);
    for (const auto& it : s) {
      const auto r = p.place(it.length, it.width);
      placed += static_cast<std::size_t>(r.has_value());
      benchmark::DoNotOptimize(r);
    }
    items += s.size();
  }
  state.SetLabel(label);
  state.counters["us_per_item"] = us_per(items, benchmark::Counter::kIsRate);
  state.counters["us_per_placement"] = us_per(placed, benchmark::Counter::kIsRate);
}

void BM_PackBR7(benchmark::State& state) {
  packing::PackParameters prm;
  prm.algorithm = Algorithm::at(static_cast<std::size_t>(state.range(0)));
  pack_br7(state, prm, std::string(packing::name(prm.algorithm)));
}

void BM_PolicyBR7(benchmark::State& state) {
  packing::PackParameters prm;
  prm.margins = packing::Margins::of(packing::Gripper{});
  prm.margins.policy = static_cast<packing::MarginPolicy>(state.range(0));
  prm.margins.free_jaw_axis = state.range(1) != 0;
  pack_br7(state, prm, std::string(packing::name(prm.margins.policy)) + (prm.margins.free_jaw_axis ? "+free_jaw_axis" : ""));
}

void BM_ObjectiveBR7(benchmark::State& state) {
  packing::PackParameters prm;
  if (state.range(0) == 1) prm.objective = packing::builtin_objective(packing::Objective::bestfitDist);
  if (state.range(1) > 0) prm.margins = packing::Margins::of(packing::Gripper{});
  if (state.range(1) == 2) prm.margins.policy = packing::MarginPolicy::jaws_outer, prm.margins.free_jaw_axis = true;
  pack_br7(state, prm, std::string(state.range(0) ? "generic" : "specialised") +
                           (state.range(1) == 0 ? " no margins" : state.range(1) == 1 ? " paper" : " jaws_outer+free"));
}

void BM_LookaheadBR7(benchmark::State& state) {
  const auto& streams = br7_streams();
  packing::PackParameters prm;
  if (state.range(2) > 0) prm.margins = packing::Margins::of(packing::Gripper{});
  if (state.range(2) == 2) prm.margins.policy = packing::MarginPolicy::jaws_outer, prm.margins.free_jaw_axis = true;
  const packing::Lookahead la{static_cast<std::size_t>(state.range(0)),
                              state.range(1) ? packing::LookaheadRule::rollout : packing::LookaheadRule::greedy};
  std::size_t k = 0, items = 0;
  for (auto _ : state) {
    const auto& s = streams[k++ % streams.size()];
    benchmark::DoNotOptimize(packing::pack_lookahead(kTrayW, kTrayH, s, prm, la));
    items += s.size();
  }
  state.SetLabel(fmt::format("K={} {}{}", la.window, packing::name(la.rule), state.range(2) ? " jaws_outer+free" : " no margins"));
  state.counters["us_per_item"] = us_per(items, benchmark::Counter::kIsRate);
}

void BM_ItemLatency(benchmark::State& state) {
  packing::PackParameters prm;
  prm.algorithm = Algorithm::at(static_cast<std::size_t>(state.range(0)));
  const auto& streams = br7_streams();
  // Per placement, the fastest of the iterations: on a shared 2-core VM a
  // single sample can catch an interrupt (~20 us even for Skyline), which says
  // nothing about the planner. The raw maximum is reported beside it.
  std::vector<double> best, raw_max_of;
  double raw_max = 0;
  bool first = true;
  for (auto _ : state) {
    std::size_t k = 0;
    for (const auto& s : streams) {
      packing::OnlinePacker p(kTrayW, kTrayH, prm);
      for (const auto& it : s) {
        const auto t0 = std::chrono::steady_clock::now();
        benchmark::DoNotOptimize(p.place(it.length, it.width));
        const double us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
        if (first) best.push_back(us);
        best[k] = std::min(best[k], us);
        raw_max = std::max(raw_max, us);
        ++k;
      }
    }
    first = false;
  }
  std::sort(best.begin(), best.end());
  state.SetLabel(std::string(packing::name(prm.algorithm)));
  state.counters["item_us_median"] = best[best.size() / 2];
  state.counters["item_us_p99"] = best[best.size() * 99 / 100];
  state.counters["item_us_max"] = best.back();
  state.counters["item_us_max_raw"] = raw_max;
  state.counters["placements"] = static_cast<double>(best.size());
}

/// Packs `items` online into a w x h tray per iteration and reports time per
/// offered item and per placement, the largest free-region count and placements.
void pack_items(benchmark::State& state, const packing::PackParameters& prm, const std::vector<packing::ItemBox>& items,
                packing::Length w, packing::Length h) {
  std::size_t regions = 0, placed = 0;
  for (auto _ : state) {
    packing::OnlinePacker p(w, h, prm);
    placed = 0;
    for (const auto& it : items) {
      placed += p.place(it.length, it.width).has_value();
      regions = std::max(regions, p.free_region_count());
    }
  }
  state.SetLabel(std::string(packing::name(prm.algorithm)));
  state.counters["us_per_item"] = us_per(items.size(), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["us_per_placement"] = us_per(placed, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["free_regions_max"] = static_cast<double>(regions);
  state.counters["placed"] = static_cast<double>(placed);
}

/// Items of 8-32 mm per side; `area_mm2` gets their total footprint.
std::vector<packing::ItemBox> small_items(std::size_t n, std::uint64_t seed, double& area_mm2) {
  core::SplitMix64 rng(seed);
  std::vector<packing::ItemBox> items(n);
  area_mm2 = 0;
  for (auto& it : items) {
    const double l = 8 + static_cast<double>(rng.below(25)), w = 8 + static_cast<double>(rng.below(25));
    area_mm2 += l * w;
    it = {packing::from_mm(l), packing::from_mm(w)};
  }
  return items;
}

void BM_Scaling(benchmark::State& state) {
  packing::PackParameters prm;
  prm.algorithm = Algorithm::at(static_cast<std::size_t>(state.range(0)));
  double area_mm2 = 0;
  const auto items = small_items(static_cast<std::size_t>(state.range(1)), 42, area_mm2);
  pack_items(state, prm, items, packing::from_mm(1024), packing::from_mm(1024));
}

void BM_StreamLength(benchmark::State& state) {
  packing::PackParameters prm;
  prm.algorithm = Algorithm::at(static_cast<std::size_t>(state.range(0)));
  double area_mm2 = 0;
  const auto items = small_items(static_cast<std::size_t>(state.range(1)), 7, area_mm2);
  const packing::Length side = packing::from_mm(std::max(40.0, std::ceil(std::sqrt(area_mm2))));
  pack_items(state, prm, items, side, side);
}

void BM_KnapsackBound(benchmark::State& state) {
  const int cls = static_cast<int>(state.range(0));
  std::vector<std::vector<packing::ItemBox>> streams;
  for (int p = 1; p <= 5; ++p) {
    const auto s = instances::make_stream(instances::generate_br_problem(cls, p), "BR", instances::StreamOrder::shuffled);
    std::vector<packing::ItemBox> boxes;
    for (const auto& it : s.items) boxes.push_back({it.length_um, it.width_um});
    streams.push_back(std::move(boxes));
  }
  const packing::Margins m = state.range(1) ? packing::Margins::of(packing::Gripper{}) : packing::Margins::none();
  std::size_t k = 0;
  for (auto _ : state) benchmark::DoNotOptimize(packing::knapsack_bound(kTrayW, kTrayH, streams[k++ % streams.size()], m));
  state.SetLabel("BR" + std::to_string(cls) + (state.range(1) ? " gripper margins" : " no margins"));
}

void all_algorithms(benchmark::internal::Benchmark* b) {
  for (Algorithm a : packing::all_algorithms()) b->Arg(static_cast<int>(a.index()));
}
void scaling_args(benchmark::internal::Benchmark* b) {
  for (Algorithm a : packing::all_algorithms())
    for (int n : {500, 2000}) b->Args({static_cast<int>(a.index()), n});
}

}  // namespace

BENCHMARK(BM_PackBR7)->Apply(all_algorithms);
BENCHMARK(BM_PolicyBR7)->ArgsProduct({{0, 1, 2, 3}, {0, 1}});
BENCHMARK(BM_ObjectiveBR7)->ArgsProduct({{0, 1}, {0, 1, 2}});
BENCHMARK(BM_LookaheadBR7)->ArgsProduct({{1, 2, 5, 10}, {0, 1}, {0, 2}});
BENCHMARK(BM_ItemLatency)->Apply(all_algorithms)->Iterations(5)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Scaling)->Apply(scaling_args)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_StreamLength)->Apply([](benchmark::internal::Benchmark* b) {
  for (Algorithm a : packing::all_algorithms())
    for (int n : {10, 100, 1000, 10000}) b->Args({static_cast<int>(a.index()), n});
})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_KnapsackBound)->ArgsProduct({{1, 3, 5, 7}, {0, 1}})->Iterations(5)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
