// Seeded runs give the same bits on any x86-64 machine: the normal draws and a short MPPI run
// on an analytic map are compared with rows checked in here. The sqrts that decide results are
// exact (core/exact_math.hpp) rather than Eigen's fast rsqrtps path, whose bits differ between
// CPU vendors; a change of these numbers means a result-deciding computation changed, on
// purpose or not. Both run with the packet kernels four lanes wide and, where the CPU has AVX2,
// eight (core/eigen_packet_math.hpp), which must give the same bits.

#include <cmath>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "../support/packet_widths.hpp"
#include "terranav/core/eigen_packet_math.hpp"
#include "terranav/core/random.hpp"
#include "terranav/costs/terrain_cost_model.hpp"
#include "terranav/costs/trajectory_cost.hpp"
#include "terranav/planners/local/mppi.hpp"
#include "terranav/terrain/terrain_builder.hpp"

namespace terranav {
namespace {

std::string hex(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%a", v);
  return buf;
}

using GoldenRun = PacketWidthTest;
INSTANTIATE_TEST_SUITE_P(PacketWidths, GoldenRun, ::testing::Values(false, true), packetWidthName);

TEST_P(GoldenRun, NormalDrawsAreBitExact) {
  RandomEngine rng(2024);
  Eigen::ArrayXf x(8);
  rng.fillNormal(x);
  const float expected[8] = {0x1.90063ap-7f, 0x1.e2a64ep-3f,  0x1.7004d2p+0f,  -0x1.8dae6cp-4f,
                             0x1.22d7bp+0f,  -0x1.8b7d62p+0f, -0x1.bdd562p-1f, 0x1.4f844p+0f};
  for (int i = 0; i < 8; ++i) EXPECT_EQ(x[i], expected[i]) << i << ": " << hex(x[i]);
}

TEST_P(GoldenRun, ShortMppiRunOnAConeIsBitExact) {
  GridGeometry g;
  g.origin = {-3.0, -3.0};
  g.resolution = 0.05;
  g.size_x = g.size_y = 120;
  ElevationMap map = makeFlatMap(g, 0.0);
  drawCone(map, Eigen::Vector2d::Zero(), 3.0, 1.0, 0.6, HeightCombine::kMax);
  const TerrainLayers layers = analyzeTerrain(map, TerrainAnalysisParams{});
  for (TerrainMethod method :
       {TerrainMethod::kSlopeRoughness, TerrainMethod::kSlopeTraversability}) {
    CostParams costs;
    costs.method = method;
    const TerrainCostModel model(map, layers, costs);
    const TrajectoryCost cost(model);
    MppiParams params;
    params.seed = 7;
    MppiController c(cost, params);
    Pose2 pose{-2.5, -0.4, 0.0};
    const Pose2 goal{2.5, 0.3, 0.0};
    Twist velocity;
    for (int i = 0; i < 10; ++i) {
      const Path reference{pose, goal};
      velocity = c.computeCommand(pose, velocity, reference, goal).twist;
      pose = DiffDriveModel::step(pose, velocity, 0.1);
    }
    const double expected[2][3] = {
        {-0x1.2014ed4a23a8dp+1, -0x1.517f9cdb06057p-2, 0x1.150d034p-1},
        {-0x1.33da65b632675p+1, -0x1.98594eada88e3p-2, 0x1.404f077333333p-5}};
    const double* e = expected[method == TerrainMethod::kSlopeRoughness ? 0 : 1];
    EXPECT_EQ(pose.x, e[0]) << toString(method) << " x " << hex(pose.x);
    EXPECT_EQ(pose.y, e[1]) << toString(method) << " y " << hex(pose.y);
    EXPECT_EQ(pose.yaw, e[2]) << toString(method) << " yaw " << hex(pose.yaw);
  }
}

}  // namespace
}  // namespace terranav
