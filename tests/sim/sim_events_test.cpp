// Event rules on synthetic chassis samples: a sustained tilt or an upside-down chassis is a
// tip-over, a short wobble is not; downhill motion against the command with the chassis flat
// is a slide, driving downhill as commanded is not; no progress while commanded is stuck.

#include <cmath>

#include <gtest/gtest.h>

#include "terranav/sim/sim_events.hpp"

namespace terranav {
namespace {

constexpr double kDt = 0.01;

ChassisSample sampleAt(double t, double x, double pitch_rad, double vx, double command_v) {
  ChassisSample s;
  s.time_s = t;
  s.pose =
      Eigen::Translation3d(x, 0.0, 0.1) * Eigen::AngleAxisd(pitch_rad, Eigen::Vector3d::UnitY());
  s.velocity = Eigen::Vector3d(vx, 0.0, 0.0);
  s.command.v = command_v;
  return s;
}

TEST(EventMonitor, SustainedTiltOrUpsideDownTipsAShortWobbleDoesNot) {
  EventMonitor wobble;
  for (int i = 1; i <= 100; ++i)
    wobble.update(sampleAt(i * kDt, 0.0, i <= 10 ? 1.2 : 0.0, 0.0, 0.0), kDt);
  EXPECT_FALSE(wobble.tipped());

  EventMonitor lying;
  for (int i = 1; i <= 100; ++i) lying.update(sampleAt(i * kDt, 0.0, 1.3, 0.0, 0.0), kDt);
  ASSERT_TRUE(lying.tipped());
  EXPECT_NEAR(lying.first(SimEventKind::kTipped)->time_s, 0.25, 0.02);

  EventMonitor flipped;
  flipped.update(sampleAt(kDt, 0.0, M_PI, 0.0, 0.0), kDt);
  EXPECT_TRUE(flipped.tipped());
}

TEST(EventMonitor, UncommandedDownhillMotionIsASlide) {
  // Terrain falling towards +x (normal leans to +x), 20 degrees.
  const Eigen::Vector3d normal(std::sin(0.35), 0.0, std::cos(0.35));
  EventMonitor braked, driving;
  for (int i = 1; i <= 100; ++i) {
    ChassisSample s = sampleAt(i * kDt, 0.1 * i * kDt, 0.35, 0.1, 0.0);
    s.terrain_normal = normal;
    braked.update(s, kDt);
    s.command.v = 0.1;  // the same motion, commanded
    driving.update(s, kDt);
  }
  EXPECT_NE(braked.first(SimEventKind::kSlid), nullptr);
  EXPECT_EQ(driving.first(SimEventKind::kSlid), nullptr);
  EXPECT_FALSE(braked.tipped());
}

TEST(EventMonitor, NoProgressWhileCommandedIsStuck) {
  EventMonitor blocked, moving;
  for (int i = 1; i <= 300; ++i) {
    blocked.update(sampleAt(i * kDt, 0.0, 0.0, 0.0, 0.3), kDt);
    moving.update(sampleAt(i * kDt, 0.3 * i * kDt, 0.0, 0.3, 0.3), kDt);
  }
  EXPECT_NE(blocked.first(SimEventKind::kStuck), nullptr);
  EXPECT_EQ(moving.first(SimEventKind::kStuck), nullptr);
  ChassisSample off = sampleAt(3.01, 0.0, 0.0, 0.0, 0.0);
  off.on_map = false;
  moving.update(off, kDt);
  EXPECT_NE(moving.first(SimEventKind::kLeftMap), nullptr);
}

}  // namespace
}  // namespace terranav
