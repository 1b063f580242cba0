// Speed of the grid planners (issue targets: Theta* at most 5 ms per query on the authors'
// 200x200 maps and 200 ms on a 1024x1024 map, one core). A* on the same queries is the
// baseline in the same binary; mean path cost and length are printed as counters, and
// s_per_query is the time per query (one iteration plans every query once).
// The authors' maps are read from $TERRANAV_AUTHORS_DATA (or the default folder); without
// them only the synthetic maps run.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "benchmark_main.hpp"

#include "benchmark_maps.hpp"

#include "terranav/core/random.hpp"
#include "terranav/navigation/scenario.hpp"
#include "terranav/planners/global/grid/grid_planner.hpp"
#include "terranav/planners/global/terrain_planning.hpp"
#include "terranav/terrain/map_io.hpp"

namespace terranav {
namespace {

struct Workload {
  std::unique_ptr<TerrainPlanningContext> context;
  CostGrid grid;  ///< the searched grid (the context's, or a binary uniform-cost one)
  std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> queries;
};

// Up to five tasks whose start and goal are valid, spread over the task list.
void addAuthorsQueries(Workload& w, const std::vector<NavTask>& tasks) {
  const CostGrid& grid = w.grid;
  const auto ok = [&](const Pose2& p) {
    const auto c = grid.geometry.cellAt(p.position());
    return c && grid.free(c->ix, c->iy);
  };
  for (size_t i = 0; i < tasks.size() && w.queries.size() < 5; i += 7)
    if (ok(tasks[i].start) && ok(tasks[i].goal))
      w.queries.push_back({tasks[i].start.position(), tasks[i].goal.position()});
}

// Rolling 1024 x 1024 map at 5 cm (slopes mostly under the 0.2 rad limit) with 2 mm noise and
// 80 random 0.3 m high blocks of 0.5 to 1.5 m.
ElevationMap hillyMap(int size) {
  RandomEngine rng(42);
  ElevationMap map = wavyBenchmarkMap(size, WavyMapAmplitudes{0.12, 0.01, 0.002}, rng);
  for (int b = 0; b < 80; ++b) {
    const int w = 10 + static_cast<int>(rng.uniform() * 20),
              h = 10 + static_cast<int>(rng.uniform() * 20);
    const int x0 = static_cast<int>(rng.uniform() * (size - w)),
              y0 = static_cast<int>(rng.uniform() * (size - h));
    for (int iy = y0; iy < y0 + h; ++iy)
      for (int ix = x0; ix < x0 + w; ++ix) map.at(ix, iy) += 0.3f;
  }
  return map;
}

Workload* workload(const std::string& name) {
  static std::map<std::string, std::unique_ptr<Workload>> cache;
  auto it = cache.find(name);
  if (it != cache.end()) return it->second.get();
  auto w = std::make_unique<Workload>();
  TerrainSetup setup;
  if (name.rfind("authors_map_", 0) == 0) {
    const std::string dir = defaultAuthorsDataDir();
    if (dir.empty()) return nullptr;
    const std::string n = name.substr(12);
    w->context = std::make_unique<TerrainPlanningContext>(
        loadAuthorsXmlMap(dir + "/data/map_" + n + ".xml"), setup);
    w->grid = w->context->searchGrid();
    addAuthorsQueries(*w, loadAuthorsTasks(dir + "/data/tasks_map_" + n + ".xml"));
  } else {
    if (name == "terrain_1024") {
      w->context = std::make_unique<TerrainPlanningContext>(hillyMap(1024), setup);
      w->grid = w->context->searchGrid();
    } else {
      // Binary: the same blocks as obstacles, uniform cost 1 per metre.
      const ElevationMap m = hillyMap(1024);
      MaskLayer free(1024, 1024);
      for (int iy = 0; iy < 1024; ++iy)
        for (int ix = 0; ix < 1024; ++ix) free(ix, iy) = m.at(ix, iy) < 0.2f ? 1 : 0;
      w->grid = uniformCostGrid(m.geometry(), free);
    }
    // Corner to corner and across, between valid cells found by a scan from each corner.
    const CostGrid& grid = w->grid;
    const auto nearestFree = [&](int ix0, int iy0, int sx, int sy) {
      for (int d = 0; d < 1024; ++d)
        for (int k = 0; k <= d; ++k) {
          const int ix = ix0 + sx * k, iy = iy0 + sy * (d - k);
          if (grid.isFree(ix, iy)) return grid.geometry.cellCenter({ix, iy});
        }
      return grid.geometry.cellCenter({ix0, iy0});
    };
    const Eigen::Vector2d a = nearestFree(20, 20, 1, 1), b = nearestFree(1003, 1003, -1, -1);
    const Eigen::Vector2d c = nearestFree(20, 1003, 1, -1), d = nearestFree(1003, 20, -1, 1);
    w->queries = {{a, b}, {c, d}};
  }
  Workload* raw = w.get();
  cache[name] = std::move(w);
  return raw;
}

// The map's workload, or nullptr after marking the benchmark skipped.
Workload* workloadOrSkip(benchmark::State& state, const std::string& map) {
  Workload* w = workload(map);
  if (w && !w->queries.empty()) return w;
  state.SkipWithError("map or valid queries not available (set TERRANAV_AUTHORS_DATA)");
  return nullptr;
}

void runPlanner(benchmark::State& state, const std::string& map, GridAlgorithm algorithm) {
  Workload* w = workloadOrSkip(state, map);
  if (!w) return;
  // One iteration plans every query once, so the counters are exact means over the queries.
  GridPlanner planner(w->grid);
  long solved = 0, runs = 0;
  double length = 0.0, cost = 0.0, expansions = 0.0;
  for (auto _ : state) {
    solved = runs = 0;
    length = cost = expansions = 0.0;
    for (const auto& [s, g] : w->queries) {
      const GridPlanResult r = planner.plan(algorithm, s, g);
      benchmark::DoNotOptimize(r.cost);
      ++runs;
      if (r.status == PlanStatus::kSolved) {
        ++solved;
        length += r.length_m;
        cost += r.cost;
      }
      expansions += r.expansions;
    }
  }
  const double queries = static_cast<double>(w->queries.size());
  state.counters["queries"] = queries;
  state.counters["s_per_query"] = secondsPerItem(queries);
  state.counters["solved_pct"] = 100.0 * solved / std::max(1L, runs);
  state.counters["mean_length_m"] = length / std::max(1L, solved);
  state.counters["mean_cost"] = cost / std::max(1L, solved);
  state.counters["expansions"] = expansions / std::max(1L, runs);
}

// What `terranav plan` and `terranav bench ompl` see: each query on a planner made for it (its
// scratch memory not yet allocated), construction included.
void runFirstQuery(benchmark::State& state, const std::string& map, GridAlgorithm algorithm) {
  Workload* w = workloadOrSkip(state, map);
  if (!w) return;
  for (auto _ : state) {
    for (const auto& [s, g] : w->queries) {
      GridPlanner planner(w->grid);
      benchmark::DoNotOptimize(planner.plan(algorithm, s, g).cost);
    }
  }
  state.counters["s_per_query"] = secondsPerItem(static_cast<double>(w->queries.size()));
}

void registerAll() {
  // On a shared machine the fastest repetition is the one least disturbed.
  const auto fastest = [](const std::vector<double>& v) {
    return *std::min_element(v.begin(), v.end());
  };
  for (const std::string map :
       {"authors_map_1", "authors_map_2", "authors_map_3", "binary_1024", "terrain_1024"}) {
    for (GridAlgorithm a :
         {GridAlgorithm::kAStar, GridAlgorithm::kThetaStar, GridAlgorithm::kLazyThetaStar}) {
      benchmark::RegisterBenchmark(("GridPlanner/" + map + "/" + toString(a)).c_str(),
                                   [map, a](benchmark::State& s) { runPlanner(s, map, a); })
          ->Unit(benchmark::kMillisecond)
          ->ComputeStatistics("min", fastest);
    }
    benchmark::RegisterBenchmark(
        ("GridPlanner/" + map + "/thetastar_first_query").c_str(),
        [map](benchmark::State& s) { runFirstQuery(s, map, GridAlgorithm::kThetaStar); })
        ->Unit(benchmark::kMillisecond)
        ->ComputeStatistics("min", fastest);
  }
}

}  // namespace
}  // namespace terranav

int main(int argc, char** argv) {
  return terranav::benchmarkMain(argc, argv, {terranav::registerAll, nullptr, {}});
}
