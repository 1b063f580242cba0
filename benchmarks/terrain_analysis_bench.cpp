// Speed of the terrain analysis layers (DESIGN section 7): the full analysis on 200x200 and
// 1024x1024 rough maps at 5 cm cells (footprint radius 0.3 m), each layer alone (the optional
// neighbour step and height deviation layers too, and the full analysis with them), and the
// prefix-sum plane fit against the per-cell reference fit over all cells of the same 200x200 map,
// measured side by side in this run; the ratio is printed at the end.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <string>

#include <benchmark/benchmark.h>

#include "benchmark_main.hpp"

#include "benchmark_maps.hpp"

#include "terranav/core/random.hpp"
#include "terranav/terrain/terrain_analysis.hpp"

namespace terranav {
namespace {

// Hills, ridges and 5 mm noise: every cell known, slopes between flat and untraversable.
ElevationMap benchmarkMap(int size) {
  RandomEngine rng(42);
  return wavyBenchmarkMap(size, WavyMapAmplitudes{}, rng);
}

TerrainAnalysisParams benchmarkParams() {
  TerrainAnalysisParams p;
  p.footprint_radius_m = 0.3;
  return p;
}

void BM_AnalyzeTerrain(benchmark::State& state) {
  const ElevationMap map = benchmarkMap(static_cast<int>(state.range(0)));
  const TerrainAnalysisParams params = benchmarkParams();
  for (auto _ : state) {
    TerrainLayers layers = analyzeTerrain(map, params);
    benchmark::DoNotOptimize(layers.slope_rad.data());
    benchmark::ClobberMemory();
  }
  state.counters["cells"] = static_cast<double>(map.geometry().cellCount());
  state.counters["ns_per_cell"] = secondsPerItem(static_cast<double>(map.geometry().cellCount()));
}
BENCHMARK(BM_AnalyzeTerrain)->Arg(200)->Arg(1024)->Unit(benchmark::kMillisecond);

// Floor of the allocating analyzeTerrain: fresh layers of the same sizes, allocated and written
// once (page faults on first touch), with no analysis at all.
void BM_FreshLayersOnly(benchmark::State& state) {
  const int size = static_cast<int>(state.range(0));
  for (auto _ : state) {
    TerrainLayers layers;
    for (Eigen::MatrixXf* m :
         {&layers.slope_rad, &layers.roughness_m, &layers.sock_score, &layers.traversability,
          &layers.distance_to_untraversable_m, &layers.step_height_m})
      m->setZero(size, size);
    layers.traversable.setZero(size, size);
    benchmark::DoNotOptimize(layers.slope_rad.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_FreshLayersOnly)->Arg(200)->Arg(1024)->Unit(benchmark::kMillisecond);

// The per-map-update case: layers reused from the previous update (no fresh allocation).
void BM_AnalyzeTerrainInPlace(benchmark::State& state) {
  const ElevationMap map = benchmarkMap(static_cast<int>(state.range(0)));
  const TerrainAnalysisParams params = benchmarkParams();
  TerrainLayers layers;
  for (auto _ : state) {
    analyzeTerrain(map, params, layers);
    benchmark::DoNotOptimize(layers.slope_rad.data());
    benchmark::ClobberMemory();
  }
  state.counters["blocked_share"] = static_cast<double>((layers.traversable.array() == 0).count()) /
                                    static_cast<double>(map.geometry().cellCount());
}
BENCHMARK(BM_AnalyzeTerrainInPlace)->Arg(200)->Arg(1024)->Unit(benchmark::kMillisecond);

void BM_PlaneFitLayers(benchmark::State& state) {
  const ElevationMap map = benchmarkMap(static_cast<int>(state.range(0)));
  const TerrainAnalysisParams params = benchmarkParams();
  Eigen::MatrixXf slope, rough;
  for (auto _ : state) {
    computePlaneFitLayers(map, params, slope, rough);
    benchmark::DoNotOptimize(slope.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_PlaneFitLayers)->Arg(200)->Arg(1024)->Unit(benchmark::kMillisecond);

// The paper's literal formulas: one least-squares fit per cell over its disk.
void BM_ReferencePlaneFitAllCells(benchmark::State& state) {
  const ElevationMap map = benchmarkMap(static_cast<int>(state.range(0)));
  const TerrainAnalysisParams params = benchmarkParams();
  Eigen::MatrixXf slope(map.sizeX(), map.sizeY()), rough(map.sizeX(), map.sizeY());
  for (auto _ : state) {
    for (int iy = 0; iy < map.sizeY(); ++iy)
      for (int ix = 0; ix < map.sizeX(); ++ix) {
        const PlaneFit fit =
            referencePlaneFit(map, map.geometry().cellCenter({ix, iy}), params.footprint_radius_m);
        slope(ix, iy) = static_cast<float>(fit.slope_rad);
        rough(ix, iy) = static_cast<float>(fit.roughness_m);
      }
    benchmark::DoNotOptimize(slope.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_ReferencePlaneFitAllCells)->Arg(200)->Unit(benchmark::kMillisecond);

void BM_SockLayers(benchmark::State& state) {
  const ElevationMap map = benchmarkMap(static_cast<int>(state.range(0)));
  const TerrainAnalysisParams params = benchmarkParams();
  Eigen::MatrixXf s, p;
  MaskLayer free;
  for (auto _ : state) {
    computeSockLayers(map, params, s, p, free);
    benchmark::DoNotOptimize(free.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_SockLayers)->Arg(200)->Arg(1024)->Unit(benchmark::kMillisecond);

void BM_DistanceToBlocked(benchmark::State& state) {
  const ElevationMap map = benchmarkMap(static_cast<int>(state.range(0)));
  Eigen::MatrixXf s, p, d;
  MaskLayer free;
  computeSockLayers(map, benchmarkParams(), s, p, free);
  for (auto _ : state) {
    distanceToBlocked(free, map.resolution(), d);
    benchmark::DoNotOptimize(d.data());
    benchmark::ClobberMemory();
  }
  state.counters["blocked_share"] = static_cast<double>((free.array() == 0).count()) /
                                    static_cast<double>(map.geometry().cellCount());
}
BENCHMARK(BM_DistanceToBlocked)->Arg(200)->Arg(1024)->Unit(benchmark::kMillisecond);

void BM_StepHeightLayer(benchmark::State& state) {
  const ElevationMap map = benchmarkMap(static_cast<int>(state.range(0)));
  const TerrainAnalysisParams params = benchmarkParams();
  Eigen::MatrixXf step;
  for (auto _ : state) {
    computeStepHeightLayer(map, params, step);
    benchmark::DoNotOptimize(step.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_StepHeightLayer)->Arg(200)->Arg(1024)->Unit(benchmark::kMillisecond);

// The optional layers (computed only when a cost term reads them), one layer function each.
using LayerFunction = void (*)(const ElevationMap&, const TerrainAnalysisParams&, Eigen::MatrixXf&);
void BM_OptionalLayer(benchmark::State& state, LayerFunction compute) {
  const ElevationMap map = benchmarkMap(static_cast<int>(state.range(0)));
  const TerrainAnalysisParams params = benchmarkParams();
  Eigen::MatrixXf layer;
  for (auto _ : state) {
    compute(map, params, layer);
    benchmark::DoNotOptimize(layer.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK_CAPTURE(BM_OptionalLayer, neighbour_step, &computeNeighbourStepLayer)
    ->Arg(200)
    ->Arg(1024)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_OptionalLayer, height_std, &computeHeightStdLayer)
    ->Arg(200)
    ->Arg(1024)
    ->Unit(benchmark::kMillisecond);

// The full analysis in place with both optional layers requested.
void BM_AnalyzeTerrainInPlaceAllLayers(benchmark::State& state) {
  const ElevationMap map = benchmarkMap(static_cast<int>(state.range(0)));
  TerrainAnalysisParams params = benchmarkParams();
  params.neighbour_step_layer = params.height_std_layer = true;
  TerrainLayers layers;
  for (auto _ : state) {
    analyzeTerrain(map, params, layers);
    benchmark::DoNotOptimize(layers.max_neighbour_step_m.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_AnalyzeTerrainInPlaceAllLayers)->Arg(200)->Arg(1024)->Unit(benchmark::kMillisecond);

// Minimum over a few repetitions of one call's CPU time (s) of this process (the kernels are
// single-threaded), so other load on a shared machine does not skew the printed ratio.
template <typename F>
double bestCpuSeconds(int repetitions, F&& call) {
  double best = 1e30;
  for (int i = 0; i < repetitions; ++i) {
    const std::clock_t t0 = std::clock();
    call();
    const std::clock_t t1 = std::clock();
    best = std::min(best, static_cast<double>(t1 - t0) / CLOCKS_PER_SEC);
  }
  return best;
}

// Fast plane fit vs reference over all cells of the 200x200 map, timed back to back.
void printSpeedRatio() {
  const ElevationMap map = benchmarkMap(200);
  const TerrainAnalysisParams params = benchmarkParams();
  Eigen::MatrixXf slope, rough;
  Eigen::MatrixXf ref_slope(map.sizeX(), map.sizeY());
  const double fast = bestCpuSeconds(20, [&] {
    computePlaneFitLayers(map, params, slope, rough);
    benchmark::DoNotOptimize(slope.data());
  });
  const double reference = bestCpuSeconds(3, [&] {
    for (int iy = 0; iy < map.sizeY(); ++iy)
      for (int ix = 0; ix < map.sizeX(); ++ix)
        ref_slope(ix, iy) = static_cast<float>(
            referencePlaneFit(map, map.geometry().cellCenter({ix, iy}), params.footprint_radius_m)
                .slope_rad);
    benchmark::DoNotOptimize(ref_slope.data());
  });
  const double max_diff = (slope - ref_slope).cwiseAbs().maxCoeff();
  std::printf(
      "plane fit 200x200, r = 0.3 m, best CPU time: prefix sums %.3f ms, per-cell reference "
      "%.3f ms, ratio %.1fx (target >= 50x); max |slope difference| %.2e rad\n",
      fast * 1e3, reference * 1e3, reference / fast, max_diff);
}

}  // namespace
}  // namespace terranav

int main(int argc, char** argv) {
  return terranav::benchmarkMain(
      argc, argv,
      {[] { std::printf("(all kernels single-threaded)\n"); }, nullptr, terranav::printSpeedRatio});
}
