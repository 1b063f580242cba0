// The stability term: 1 - static tip-over margin / its flat-ground value, worst heading, on the
// footprint's fitted plane. 0 on flat ground, 1 at the analytic tip-over slope
// atan(d_min / h) over the narrower support width, and its closed form equals the minimum over
// headings of robot/stability.hpp's per-edge static margins.

#include <algorithm>
#include <cmath>
#include <tuple>
#include <utility>

#include <gtest/gtest.h>

#include "term_test_support.hpp"
#include "terranav/core/error.hpp"
#include "terranav/robot/stability.hpp"

namespace terranav {
namespace {

constexpr double kPi = 3.14159265358979323846;

// A plane of slope `slope_rad` falling towards the direction `downhill_rad`.
ElevationMap tiltedPlane(double slope_rad, double downhill_rad) {
  const double g = std::tan(slope_rad);
  return analyticMap(30, 30, [&](double x, double y) {
    return -g * (std::cos(downhill_rad) * x + std::sin(downhill_rad) * y);
  });
}

// The robot of the default setup, with a chosen support rectangle.
TerrainSetup stabilitySetup(double wheel_base_m, double track_m, double min_margin_rad = 0.0) {
  return singleTermSetup("stability", [&](TerrainSetup& s) {
    s.robot.wheel_base_m = wheel_base_m;
    s.robot.track_width_m = track_m;
    s.robot.com_height_m = 0.06;
    s.costs.term("stability").values[0] = min_margin_rad;  // min_margin_rad
  });
}

// Smallest static margin over headings (every 0.1 degree) of the robot on the plane.
double worstStaticMargin(const RobotParams& robot, double slope_rad, double downhill_rad) {
  SupportPlane plane;
  plane.origin = Eigen::Vector3d::Zero();
  plane.gradient =
      -std::tan(slope_rad) * Eigen::Vector2d(std::cos(downhill_rad), std::sin(downhill_rad));
  double worst = INFINITY;
  for (int i = 0; i < 3600; ++i)
    worst = std::min(
        worst, staticEdgeMargins(robotSupportOnPlane(robot, plane, i * kPi / 1800)).min_angle_rad);
  return worst;
}

TEST(StabilityTerm, ZeroOnFlatGroundAndOneAtTheTipOverSlope) {
  // Narrower along (half wheel base 0.055 m), then narrower across (half track 0.05 m).
  for (const auto& [wheel_base, track, d_min] :
       {std::tuple{0.11, 0.20, 0.055}, std::tuple{0.30, 0.10, 0.05}}) {
    const double tip = std::atan(d_min / 0.06);
    const TerrainModel flat(tiltedPlane(0.0, 0.0), stabilitySetup(wheel_base, track));
    EXPECT_NEAR(valueAt(flat, "stability", 15, 15), 0.0, 1e-6);
    EXPECT_FALSE(collisionAt(flat, 15, 15));
    const TerrainModel at_tip(tiltedPlane(tip, 0.4), stabilitySetup(wheel_base, track));
    EXPECT_NEAR(valueAt(at_tip, "stability", 15, 15), 1.0, 1e-5) << tip;
    const TerrainModel below(tiltedPlane(tip - 0.01, 0.4), stabilitySetup(wheel_base, track));
    EXPECT_NEAR(valueAt(below, "stability", 15, 15), (tip - 0.01) / tip, 1e-5);
    EXPECT_FALSE(collisionAt(below, 15, 15));
    const TerrainModel beyond(tiltedPlane(tip + 0.01, 0.4), stabilitySetup(wheel_base, track));
    EXPECT_GT(valueAt(beyond, "stability", 15, 15), 1.0f);
    EXPECT_TRUE(collisionAt(beyond, 15, 15));
  }
}

TEST(StabilityTerm, ClosedFormEqualsTheWorstHeadingOfTheRobotsEdgeMargins) {
  for (const auto& [wheel_base, track] : {std::pair{0.11, 0.20}, std::pair{0.30, 0.10}}) {
    const TerrainSetup setup = stabilitySetup(wheel_base, track);
    const double flat = worstStaticMargin(setup.robot, 0.0, 0.0);
    EXPECT_NEAR(flat, std::atan(0.5 * std::min(wheel_base, track) / 0.06), 1e-9);
    for (const double slope : {0.05, 0.2, 0.45})
      for (const double downhill : {0.0, 0.4, 2.0}) {
        // The 0.1 degree grid passes within 0.05 degrees of the worst heading (the narrower
        // edge's normal pointing downhill), which changes the margin by less than 1e-6 rad.
        const double margin = worstStaticMargin(setup.robot, slope, downhill);
        EXPECT_NEAR(margin, flat - slope, 1e-6) << slope << " " << downhill;
        const TerrainModel model(tiltedPlane(slope, downhill), setup);
        EXPECT_NEAR(valueAt(model, "stability", 15, 15), 1.0 - margin / flat, 1e-5)
            << slope << " " << downhill;
      }
  }
}

TEST(StabilityTerm, MinimumMarginMakesAnEarlierCollisionAndMustLieBelowTheFlatMargin) {
  const double tip = std::atan(0.055 / 0.06);
  const TerrainModel model(tiltedPlane(tip - 0.25, 1.0), stabilitySetup(0.11, 0.20, 0.3));
  EXPECT_TRUE(collisionAt(model, 15, 15));  // margin 0.25 <= 0.3
  const TerrainModel looser(tiltedPlane(tip - 0.25, 1.0), stabilitySetup(0.11, 0.20, 0.2));
  EXPECT_FALSE(collisionAt(looser, 15, 15));
  try {
    TerrainModel(tiltedPlane(0.0, 0.0), stabilitySetup(0.11, 0.20, tip + 0.01));
    FAIL() << "a minimum margin above the flat-ground margin was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("min_margin_rad"), std::string::npos) << e.what();
  }
}

TEST(StabilityTerm, TheSetupTakesTheSupportFromTheRobot) {
  const TerrainSetup s = stabilitySetup(0.11, 0.18).resolved();
  EXPECT_DOUBLE_EQ(s.costs.half_wheel_base_m, 0.055);
  EXPECT_DOUBLE_EQ(s.costs.half_track_m, 0.09);
  EXPECT_DOUBLE_EQ(s.costs.com_height_m, 0.06);
  // The plane fit is all it reads: no optional layer.
  EXPECT_FALSE(s.analysis.neighbour_step_layer);
  EXPECT_FALSE(s.analysis.height_std_layer);
}

}  // namespace
}  // namespace terranav
