// MPPI speed: one control step at the authors' size (200 samples x 50 steps x 3 iterations) with
// each cost function, one at Table 2's size (300 x 30 x 3) along a 3 m path of ten segments, one
// iteration at Nav2's reference size (2000 x 56), the floor of a bare
// rollout plus one map lookup per state, and the reference (literal per-state) evaluation mode.
// Ratios are measured in this one run and printed after the table, with the build flags.

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <memory>
#include <string>

#include <benchmark/benchmark.h>

#include "benchmark_main.hpp"

#include "terranav/costs/terrain_cost_model.hpp"
#include "terranav/costs/trajectory_cost.hpp"
#include "terranav/planners/local/mppi.hpp"
#include "terranav/terrain/terrain_analysis.hpp"
#include "terranav/terrain/terrain_builder.hpp"

namespace terranav {
namespace {

/// The paper's map 1 in closed form (10 x 10 m, truncated cone 3.5 / 1.5 m radii, 2.5 m high).
ElevationMap coneMap() {
  GridGeometry g;
  g.origin = {-5.0, -5.0};
  g.resolution = 0.05;
  g.size_x = g.size_y = 200;
  ElevationMap map = makeFlatMap(g, 0.0);
  drawCone(map, Eigen::Vector2d::Zero(), 7.0, 3.0, 2.5, HeightCombine::kMax);
  return map;
}

struct World {
  ElevationMap map = coneMap();
  TerrainLayers layers = analyzeTerrain(map, TerrainAnalysisParams{});
};

const World& world() {
  static const World w;
  return w;
}

CostParams costParams(TerrainMethod method, TerrainEvaluation evaluation) {
  CostParams p;  // the authors' weights
  p.method = method;
  p.evaluation = evaluation;
  return p;
}

const Pose2 kPose{4.5, 0.0, -3.05};
const Pose2 kGoal{-4.5, -0.81, -3.05};

/// The closed loop's reference (navigation_loop.cpp): the 3 m of a global path ahead, here ten
/// segments bending south-west from the robot, ending at the local goal.
Path pathAhead() {
  Path p{kPose};
  double heading = kPose.yaw;
  for (int i = 0; i < 10; ++i) {
    heading += 0.06;
    p.push_back(
        {p.back().x + 0.3 * std::cos(heading), p.back().y + 0.3 * std::sin(heading), heading});
  }
  return p;
}

void runControlStep(benchmark::State& state, TerrainMethod method, TerrainEvaluation evaluation,
                    int samples, int steps, int iterations,
                    const Path& reference = {kPose, kGoal}) {
  const World& w = world();
  const TerrainCostModel model(w.map, w.layers, costParams(method, evaluation));
  const TrajectoryCost cost(model);
  MppiParams params;
  params.batch_size = samples;
  params.time_steps = steps;
  params.iteration_count = iterations;
  MppiController controller(cost, params);
  for (auto _ : state) {
    const MppiCommand c =
        controller.computeCommand(kPose, Twist{0.3, 0.0}, reference, reference.back());
    benchmark::DoNotOptimize(c.twist.v);
  }
  state.counters["sample_steps"] = static_cast<double>(samples) * steps * iterations;
}

void BM_ControlStepAuthorsSR(benchmark::State& s) {
  runControlStep(s, TerrainMethod::kSlopeRoughness, TerrainEvaluation::kPrecomputed, 200, 50, 3);
}
void BM_ControlStepAuthorsST(benchmark::State& s) {
  runControlStep(s, TerrainMethod::kSlopeTraversability, TerrainEvaluation::kPrecomputed, 200, 50,
                 3);
}
/// Table 2's size (300 x 30 x 3) following a global path, as MPPI-SR does in the closed loop.
void BM_ControlStepTable2PathSR(benchmark::State& s) {
  runControlStep(s, TerrainMethod::kSlopeRoughness, TerrainEvaluation::kPrecomputed, 300, 30, 3,
                 pathAhead());
}
void BM_IterationNav2SizeSR(benchmark::State& s) {
  runControlStep(s, TerrainMethod::kSlopeRoughness, TerrainEvaluation::kPrecomputed, 2000, 56, 1);
}
void BM_ControlStepAuthorsSRReference(benchmark::State& s) {
  runControlStep(s, TerrainMethod::kSlopeRoughness, TerrainEvaluation::kReference, 200, 50, 3);
}
void BM_ControlStepAuthorsSTReference(benchmark::State& s) {
  runControlStep(s, TerrainMethod::kSlopeTraversability, TerrainEvaluation::kReference, 200, 50, 3);
}

/// The floor: noise, clamped unicycle rollout and one table lookup per state, 3 x 200 x 50.
void BM_BareRolloutPlusLookup(benchmark::State& state) {
  const World& w = world();
  const TerrainCostModel model(w.map, w.layers, CostParams{});
  const DiffDriveModel dd;
  RolloutBatch batch;
  batch.resize(200, 50);
  RandomEngine rng(1);
  Eigen::ArrayXf acc(200);
  for (auto _ : state) {
    for (int it = 0; it < 3; ++it) {
      rng.fillNormal(Eigen::Map<Eigen::ArrayXf>(batch.v.data(), batch.v.size()));
      rng.fillNormal(Eigen::Map<Eigen::ArrayXf>(batch.w.data(), batch.w.size()));
      batch.v = batch.v * 0.1f + 0.3f;
      batch.w *= 0.5f;
      dd.rollout(kPose, Twist{0.3, 0.0}, 0.1, batch);
      acc.setZero();
      for (int t = 0; t < 50; ++t)
        for (int k = 0; k < 200; ++k)
          acc[k] += model.row(model.cellIndex(batch.x(k, t), batch.y(k, t)))[0];
      benchmark::DoNotOptimize(acc.data());
    }
  }
  state.counters["sample_steps"] = 200.0 * 50 * 3;
}

BENCHMARK(BM_ControlStepAuthorsSR)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ControlStepAuthorsST)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ControlStepTable2PathSR)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_IterationNav2SizeSR)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_BareRolloutPlusLookup)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ControlStepAuthorsSRReference)->Unit(benchmark::kMicrosecond)->MinTime(1.0);
BENCHMARK(BM_ControlStepAuthorsSTReference)->Unit(benchmark::kMicrosecond)->MinTime(1.0);

/// Keeps each benchmark's CPU time per iteration (microseconds) for the ratios.
class CapturingReporter : public benchmark::ConsoleReporter {
 public:
  // The base's default forces colour codes even into a file.
  CapturingReporter() : ConsoleReporter(OO_Tabular) {}

  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs) {
      if (r.run_type == Run::RT_Iteration) {
        // CPU time of the (single-threaded) benchmark: robust on a shared machine.
        const std::string name = r.run_name.function_name;
        times_us[name] = r.GetAdjustedCPUTime();
        const auto it = r.counters.find("sample_steps");
        if (it != r.counters.end()) sample_steps[name] = it->second.value;
      }
    }
    ConsoleReporter::ReportRuns(runs);
  }
  std::map<std::string, double> times_us, sample_steps;
};

// Figures derived from the captured times: per sample-step costs and the ratios.
void printRatios(const CapturingReporter& reporter) {
  const auto& t = reporter.times_us;
  const auto nsPerSampleStep = [&](const std::string& name) {
    return t.at(name) * 1e3 / reporter.sample_steps.at(name);
  };
  const auto have = [&](const char* name) { return t.count(name) > 0; };
  std::printf("\nCPU time per sample-step (one rollout state incl. its cost):\n");
  for (const auto& [name, us] : t)
    std::printf("  %-36s %8.2f ns  (%.1f us per call)\n", name.c_str(), nsPerSampleStep(name), us);
  if (have("BM_BareRolloutPlusLookup")) {
    const double floor = nsPerSampleStep("BM_BareRolloutPlusLookup");
    for (const char* n :
         {"BM_ControlStepAuthorsSR", "BM_ControlStepAuthorsST", "BM_IterationNav2SizeSR"})
      if (have(n))
        std::printf("ratio %s / bare rollout + lookup: %.2fx (aim <= 3x)\n", n,
                    nsPerSampleStep(n) / floor);
  }
  const std::pair<const char*, const char*> modes[] = {
      {"BM_ControlStepAuthorsSRReference", "BM_ControlStepAuthorsSR"},
      {"BM_ControlStepAuthorsSTReference", "BM_ControlStepAuthorsST"}};
  for (const auto& [ref, pre] : modes)
    if (have(ref) && have(pre))
      std::printf("ratio %s / %s: %.0fx (expect >= 50x)\n", ref, pre, t.at(ref) / t.at(pre));
  for (const char* n : {"BM_ControlStepAuthorsSR", "BM_ControlStepAuthorsST"})
    if (have(n))
      std::printf("control step at the authors' size (%s): %.3f ms (target <= 0.3 ms)\n",
                  n + std::strlen("BM_ControlStepAuthors"), t.at(n) / 1e3);
  if (have("BM_ControlStepTable2PathSR"))
    std::printf(
        "control step at Table 2's size along a path (SR): %.3f ms, %.0fx below the "
        "paper's 21 ms (target >= 100x)\n",
        t.at("BM_ControlStepTable2PathSR") / 1e3, 21e3 / t.at("BM_ControlStepTable2PathSR"));
}

}  // namespace
}  // namespace terranav

int main(int argc, char** argv) {
  terranav::CapturingReporter reporter;
  return terranav::benchmarkMain(argc, argv,
                                 {{}, &reporter, [&] { terranav::printRatios(reporter); }});
}
