// The Bullet world: speed (simulated seconds per wall-clock second while driving over a wavy
// 10 m x 10 m map) and the tip-over check it exists for: the steepest slope the robot stands on
// in Bullet, beside the analytic static margin (tip_over.hpp), sideways and nose downhill.

#include <cmath>
#include <cstdio>

#include <benchmark/benchmark.h>

#include "benchmark_main.hpp"

#include "benchmark_maps.hpp"

#include "terranav/core/random.hpp"
#include "terranav/robot/tip_over.hpp"
#include "terranav/sim/bullet_world.hpp"

namespace terranav {
namespace {

void BM_BulletDriveOneSecond(benchmark::State& state) {
  RandomEngine rng(5);
  const ElevationMap map = wavyBenchmarkMap(200, WavyMapAmplitudes{0.1, 0.01, 0.002}, rng);
  const RobotParams robot;
  for (auto _ : state) {
    BulletWorld world(map, robot, {3.0, 5.0, 0.3});
    world.drive({0.3, 0.2}, 1.0);
    benchmark::DoNotOptimize(world.planarPose().x);
  }
  state.counters["sim_s_per_s"] =
      benchmark::Counter(1.0, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_BulletDriveOneSecond)->Unit(benchmark::kMillisecond);

// The speed target: the robot alone on a 256 x 256 heightfield at 1/240 s, stepping
// only (the world is built once); it drives a 1.5 m circle so it stays on the wavy map.
void BM_BulletStep256(benchmark::State& state) {
  RandomEngine rng(5);
  const ElevationMap map = wavyBenchmarkMap(256, WavyMapAmplitudes{0.1, 0.01, 0.002}, rng);
  const RobotParams robot;
  BulletWorld world(map, robot, {6.4, 5.0, 0.0});
  for (auto _ : state) {
    world.drive({0.3, 0.2}, 1.0);
    benchmark::DoNotOptimize(world.planarPose().x);
  }
  state.counters["sim_s_per_s"] =
      benchmark::Counter(1.0, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_BulletStep256)->Unit(benchmark::kMillisecond);

// Building a world on the 256 x 256 map (what each run pays once).
void BM_BulletWorld256(benchmark::State& state) {
  RandomEngine rng(5);
  const ElevationMap map = wavyBenchmarkMap(256, WavyMapAmplitudes{0.1, 0.01, 0.002}, rng);
  const RobotParams robot;
  for (auto _ : state) {
    BulletWorld world(map, robot, {6.4, 5.0, 0.0});
    benchmark::DoNotOptimize(world.planarPose().x);
  }
}
BENCHMARK(BM_BulletWorld256)->Unit(benchmark::kMillisecond);

// 4 m x 4 m plane rising along `direction` (unit, map frame) at `slope_rad`.
ElevationMap slopedPlane(const Eigen::Vector2d& direction, double slope_rad) {
  GridGeometry g;
  g.resolution = 0.05;
  g.size_x = g.size_y = 80;
  g.origin = Eigen::Vector2d(-2.0, -2.0);
  ElevationMap map(g);
  for (int iy = 0; iy < g.size_y; ++iy)
    for (int ix = 0; ix < g.size_x; ++ix)
      map.at(ix, iy) =
          static_cast<float>(std::tan(slope_rad) * direction.dot(g.cellCenter({ix, iy})));
  return map;
}

// Steepest whole-degree slope on which the robot, facing +x with the brakes on, stands for 2 s.
int steepestStandingDeg(const RobotParams& robot, const Eigen::Vector2d& uphill) {
  int last = 0;
  for (int deg = 20; deg <= 80; ++deg) {
    BulletWorld world(slopedPlane(uphill, deg * M_PI / 180.0), robot, {0.0, 0.0, 0.0});
    world.drive({0.0, 0.0}, 2.0);
    if (world.tippedOver()) break;
    last = deg;
  }
  return last;
}

// Slope at which the static margin on a plane rising along `uphill` reaches zero (robot facing +x).
double analyticTipSlope(const RobotParams& robot, const Eigen::Vector2d& uphill) {
  double lo = 0.0, hi = 1.5;
  for (int k = 0; k < 50; ++k) {
    const double mid = 0.5 * (lo + hi);
    (staticTipOver(robot, std::tan(mid) * uphill, 0.0).margin_rad > 0 ? lo : hi) = mid;
  }
  return lo;
}

void printTipOverTable() {
  const RobotParams robot;
  // Sideways the Bullet model rests on its wheels' outer rims.
  const RobotParams model = bulletSupportRobot(robot);
  std::printf(
      "\nTip-over: steepest slope the robot stands on (brakes on, 2 s), and where the\n"
      "analytic static margin reaches zero (centre of mass %.3f m) for support at the wheel\n"
      "centres and, as the Bullet model stands, at the wheels' outer rims\n",
      robot.com_height_m);
  std::printf("  %-24s %-12s %-12s %s\n", "direction", "analytic", "at the rims", "Bullet");
  const struct {
    const char* name;
    Eigen::Vector2d uphill;
  } cases[] = {{"sideways (left uphill)", {0.0, 1.0}}, {"nose downhill", {-1.0, 0.0}}};
  for (const auto& c : cases)
    std::printf("  %-24s %5.1f deg    %5.1f deg    %d deg\n", c.name,
                analyticTipSlope(robot, c.uphill) * 180.0 / M_PI,
                analyticTipSlope(model, c.uphill) * 180.0 / M_PI,
                steepestStandingDeg(robot, c.uphill));
}

}  // namespace
}  // namespace terranav

int main(int argc, char** argv) {
  return terranav::benchmarkMain(argc, argv, {{}, nullptr, terranav::printTipOverTable});
}
