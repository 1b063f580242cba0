// Validity predicate: footprint disk, tip-over margin in closed form, chassis collision by grid
// query against FCL, and the precomputed masks against the per-pose reference.

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "terranav/robot/chassis_collision.hpp"
#include "terranav/robot/footprint.hpp"
#include "terranav/robot/pose_validity.hpp"
#include "terranav/robot/tip_over.hpp"
#include "terranav/terrain/footprint_disk.hpp"
#include "terranav/terrain/terrain_analysis.hpp"

namespace terranav {
namespace {

ElevationMap flatMap(int nx, int ny, double res = 0.05) {
  GridGeometry g;
  g.resolution = res;
  g.size_x = nx;
  g.size_y = ny;
  return ElevationMap(g, Eigen::MatrixXf::Zero(nx, ny));
}

TEST(Footprint, DiskCellsMatchOffsets) {
  const ElevationMap map = flatMap(40, 40);
  const auto offsets = diskOffsets(0.3, 0.05);
  EXPECT_EQ(offsets.size(), 113u);  // lattice points with dx^2 + dy^2 <= 36
  const auto cells = footprintCells(map.geometry(), map.geometry().cellCenter({20, 20}), 0.3);
  EXPECT_EQ(cells.size(), offsets.size());
  // Near the border the disk is clipped.
  EXPECT_LT(footprintCells(map.geometry(), map.geometry().cellCenter({0, 0}), 0.3).size(), 40u);
}

TEST(TipOver, ClosedFormOnPlanes) {
  RobotParams robot;
  const double h = robot.com_height_m, a = 0.5 * robot.wheel_base_m, b = 0.5 * robot.track_width_m;
  const double flat = std::min(std::atan(a / h), std::atan(b / h));
  EXPECT_NEAR(staticTipOver(robot, {0, 0}, 0.3).margin_rad, flat, 1e-12);
  const double theta = 0.3;
  // Nose downhill: the plane falls along +x, robot heading +x.
  const TipOverState down = staticTipOver(robot, {-std::tan(theta), 0.0}, 0.0);
  EXPECT_NEAR(down.forward_offset_m, h * std::tan(theta), 1e-12);
  EXPECT_NEAR(down.lateral_offset_m, 0.0, 1e-12);
  EXPECT_NEAR(down.margin_rad, std::min(std::atan(a / h) - theta, std::atan(b / h)), 1e-12);
  // Side slope: heading +y on the same plane.
  const TipOverState side = staticTipOver(robot, {-std::tan(theta), 0.0}, M_PI_2);
  EXPECT_NEAR(std::fabs(side.lateral_offset_m), h * std::tan(theta), 1e-12);
  EXPECT_NEAR(side.margin_rad, std::min(std::atan(a / h), std::atan(b / h) - theta), 1e-12);
  // The worst case over headings is the closed form.
  double worst = 1e9;
  for (int k = 0; k < 360; ++k)
    worst = std::min(worst, staticTipOver(robot, {0.2, -0.25}, k * M_PI / 180).margin_rad);
  const double closed = worstCaseTipOverMargin(robot, std::atan(std::hypot(0.2, 0.25)));
  EXPECT_GE(worst, closed - 1e-12);
  EXPECT_NEAR(worst, closed, 1e-4);  // 1 degree heading steps
  // Tipping: a slope steeper than atan(a / h) nose down has a negative margin.
  EXPECT_LT(staticTipOver(robot, {-std::tan(std::atan(a / h) + 0.05), 0.0}, 0.0).margin_rad, 0.0);
}

TEST(ChassisCollision, BumpUnderTheChassis) {
  RobotParams robot;  // 0.20 x 0.22 chassis, 2 cm clearance
  ElevationMap map = flatMap(40, 40);
  SupportPlane plane;
  plane.origin = Eigen::Vector3d(1.0, 1.0, 0.0);
  EXPECT_FALSE(chassisHitsTerrain(map, robot, plane, 0.0));
  map.at(21, 20) = 0.03f;  // centre (1.075, 1.025): under the chassis
  EXPECT_TRUE(chassisHitsTerrain(map, robot, plane, 0.0));
  EXPECT_TRUE(chassisHitsTerrainFcl(map, robot, plane, 0.0));
  map.at(21, 20) = 0.015f;  // below the clearance
  EXPECT_FALSE(chassisHitsTerrain(map, robot, plane, 0.0));
  map.at(21, 20) = 0.0f;
  // (1.125, 1.075) is off the rectangle at yaw 0 (half-length 0.10) but within the
  // circumscribed radius 0.1487: hit when a chassis corner points at it, and at "some heading".
  map.at(22, 21) = 0.05f;
  EXPECT_FALSE(chassisHitsTerrain(map, robot, plane, 0.0));
  const double corner_yaw = std::atan2(0.075, 0.125) - std::atan2(0.11, 0.10);
  EXPECT_TRUE(chassisHitsTerrain(map, robot, plane, corner_yaw));
  EXPECT_TRUE(chassisHitsTerrainFcl(map, robot, plane, corner_yaw));
  EXPECT_TRUE(chassisHitsTerrainAnyYaw(map, robot, plane));
}

TEST(ChassisCollision, GridQueryAgreesWithFcl) {
  RobotParams robot;
  ElevationMap map = flatMap(60, 60);
  std::mt19937 rng(3);
  std::normal_distribution<float> bump(0.0f, 0.01f);
  for (int iy = 0; iy < 60; ++iy)
    for (int ix = 0; ix < 60; ++ix) map.at(ix, iy) = 0.1f * std::sin(0.2f * ix) + bump(rng);
  std::uniform_real_distribution<double> pos(0.4, 2.6), yaw(-M_PI, M_PI), grad(-0.3, 0.3);
  int hits = 0, misses = 0;
  for (int k = 0; k < 300; ++k) {
    SupportPlane plane;
    const double x = pos(rng), y = pos(rng);
    plane.origin = Eigen::Vector3d(x, y, *map.heightAt({x, y}));
    plane.gradient = Eigen::Vector2d(grad(rng), grad(rng));
    const double th = yaw(rng);
    const bool grid = chassisHitsTerrain(map, robot, plane, th);
    EXPECT_EQ(grid, chassisHitsTerrainFcl(map, robot, plane, th)) << "pose " << x << "," << y;
    (grid ? hits : misses)++;
  }
  EXPECT_GT(hits, 20);
  EXPECT_GT(misses, 20);
}

TEST(PoseValidity, FaultsOnCraftedTerrain) {
  // 4 m x 3 m: flat, a 0.3 m high block (untraversable edge), an unknown patch, and a 0.25 rad
  // ramp: Sock-traversable (tan 0.25 / 2 * 5 < ln 2) but beyond the 0.2 rad slope limit.
  ElevationMap map = flatMap(80, 60);
  for (int iy = 0; iy < 60; ++iy)
    for (int ix = 60; ix < 80; ++ix) map.at(ix, iy) = std::tan(0.25) * (ix - 60) * 0.05;
  for (int iy = 40; iy < 60; ++iy)
    for (int ix = 0; ix < 10; ++ix) map.at(ix, iy) = NAN;
  for (int iy = 0; iy < 10; ++iy)
    for (int ix = 30; ix < 40; ++ix) map.at(ix, iy) = 0.3f;
  TerrainAnalysisParams ap;
  const TerrainLayers layers = analyzeTerrain(map, ap);
  RobotParams robot;
  const PoseValidity validity(map, layers, robot);
  EXPECT_EQ(validity.check({1.0, 1.5, 0.0}), PoseFault::kNone);
  EXPECT_EQ(validity.check({-0.1, 1.5, 0.0}), PoseFault::kOffMap);
  EXPECT_EQ(validity.check({4.5, 1.5, 0.0}), PoseFault::kOffMap);
  // The footprint (0.3 m) must lie on the map: the world ends at its edge.
  EXPECT_EQ(validity.check({0.25, 1.5, 0.0}), PoseFault::kOffMap);
  EXPECT_EQ(validity.check({1.0, 2.8, 0.0}), PoseFault::kOffMap);
  EXPECT_EQ(validity.check({0.35, 1.5, 0.0}), PoseFault::kNone);
  EXPECT_EQ(validity.check({0.4, 2.5, 0.0}), PoseFault::kUnknown);
  EXPECT_EQ(validity.check({0.7, 2.5, 0.0}), PoseFault::kUntraversable) << "unknown in the disk";
  EXPECT_EQ(validity.check({1.75, 0.6, 0.0}), PoseFault::kUntraversable) << "block edge nearby";
  EXPECT_EQ(validity.check({3.6, 1.5, 0.0}), PoseFault::kSlope);
  // Unknown allowed: the unknown patch becomes valid where its layers allow.
  ValidityParams allow;
  allow.allow_unknown = true;
  const PoseValidity lenient(map, layers, robot, allow);
  EXPECT_NE(lenient.check({0.7, 2.5, 0.0}), PoseFault::kUnknown);
  EXPECT_GT(validity.clearance({1.0, 1.5}), 0.5);
  EXPECT_EQ(validity.clearance({-1.0, 1.5}), 0.0);
}

TEST(PoseValidity, MasksMatchThePerPoseReference) {
  ElevationMap map = flatMap(50, 50);
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  for (int iy = 0; iy < 50; ++iy)
    for (int ix = 0; ix < 50; ++ix)
      map.at(ix, iy) =
          0.02f * std::sin(0.3f * ix) * std::cos(0.2f * iy) + (u(rng) < 0.01f ? 0.2f : 0.0f);
  const TerrainLayers layers = analyzeTerrain(map, TerrainAnalysisParams{});
  RobotParams robot;
  const PoseValidity validity(map, layers, robot);
  const std::size_t disk_size = diskCellOffsets(robot.footprint_radius_m / map.resolution()).size();
  int base_free = 0, base_blocked = 0;
  for (int iy = 0; iy < 50; ++iy)
    for (int ix = 0; ix < 50; ++ix) {
      const Eigen::Vector2d c = map.geometry().cellCenter({ix, iy});
      // Reference footprint: every disk cell known and traversable.
      const std::vector<CellIndex> cells =
          footprintCells(map.geometry(), c, robot.footprint_radius_m);
      bool footprint_ok = cells.size() == disk_size;  // none clipped at the map's edge
      for (const CellIndex& f : cells)
        footprint_ok = footprint_ok && layers.traversable(f.ix, f.iy) && map.isKnown(f.ix, f.iy);
      const bool limits_ok = layers.slope_rad(ix, iy) <= robot.max_slope_rad &&
                             layers.roughness_m(ix, iy) <= robot.max_roughness_m;
      const bool base = footprint_ok && limits_ok;
      EXPECT_EQ(validity.baseMask()(ix, iy) != 0, base) << ix << "," << iy;
      (base ? base_free : base_blocked)++;
      // Valid at every heading implies valid at sampled headings; valid at none implies
      // not all.
      bool all = true;
      for (int k = 0; k < 16; ++k) all = all && validity.isValid({c.x(), c.y(), k * M_PI / 8});
      if (validity.allYawsMask()(ix, iy)) {
        EXPECT_TRUE(all) << ix << "," << iy;
      }
    }
  EXPECT_GT(base_free, 100);
  EXPECT_GT(base_blocked, 100);
}

}  // namespace
}  // namespace terranav
