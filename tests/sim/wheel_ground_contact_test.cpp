// The wheels' ground contacts in Bullet come from wheelGroundContacts: exact on planes (the
// lower rim edge, the plane's normal, the distance to it), the step of a heightfield seen as its
// steep facet, nothing off the map.

#include <cmath>

#include <gtest/gtest.h>

#include "sim_test_support.hpp"
#include "terranav/sim/wheel_ground_contact.hpp"

namespace terranav {
namespace {

constexpr double kR = 0.04, kW = 0.03;

WheelGeometry wheelAt(const Eigen::Vector3d& centre, const Eigen::Vector3d& axle) {
  WheelGeometry w;
  w.centre = centre;
  w.axle = axle;
  w.radius_m = kR;
  w.width_m = kW;
  return w;
}

TEST(WheelGroundContact, OnFlatGroundBothRimEdgesTouchBelowTheAxle) {
  const ElevationMap flat = test::planeMap(0.0, 0.0, 0.1);
  const auto contacts = wheelGroundContacts(flat, wheelAt({0.3, 0.2, 0.1 + kR - 0.002}, {0, 1, 0}));
  for (int edge = 0; edge < 2; ++edge) {
    const WheelGroundContact& c = contacts[static_cast<std::size_t>(edge)];
    ASSERT_TRUE(c.valid);
    EXPECT_NEAR(c.distance_m, -0.002, 1e-6);  // float heights
    EXPECT_NEAR((c.normal - Eigen::Vector3d::UnitZ()).norm(), 0.0, 1e-9);
    const Eigen::Vector3d expected(0.3, 0.2 + (edge == 0 ? -0.5 : 0.5) * kW, 0.098);
    EXPECT_NEAR((c.point_on_wheel - expected).norm(), 0.0, 1e-6) << edge;
  }
}

TEST(WheelGroundContact, OnATiltedPlaneTheLowerEdgeTouchesAlongThePlanesNormal) {
  // Ground rising along +y at 0.5 rad; an upright wheel (axle along y) above the origin.
  const double slope = 0.5;
  const ElevationMap plane = test::planeMap(0.0, std::tan(slope));
  const Eigen::Vector3d centre(0.0, 0.0, 0.08);
  const auto contacts = wheelGroundContacts(plane, wheelAt(centre, {0, 1, 0}));
  const Eigen::Vector3d n(0.0, -std::sin(slope), std::cos(slope));
  for (const WheelGroundContact& c : contacts) {
    ASSERT_TRUE(c.valid);
    EXPECT_NEAR((c.normal - n).norm(), 0.0, 1e-6);
    EXPECT_NEAR(c.distance_m, c.point_on_wheel.dot(n), 1e-6);  // the plane passes the origin
  }
  // The rim's points lie on the two edge circles; the uphill (+y) edge is the deeper one, and
  // it is the deepest point of its circle: straight below its centre, as the plane's normal
  // has no component in the rim's plane.
  const WheelGroundContact& uphill = contacts[1];
  EXPECT_LT(uphill.distance_m, contacts[0].distance_m);
  EXPECT_NEAR((uphill.point_on_wheel - Eigen::Vector3d(0.0, 0.5 * kW, 0.08 - kR)).norm(), 0.0,
              1e-6);
  EXPECT_NEAR(uphill.distance_m, (0.08 - kR - 0.5 * kW * std::tan(slope)) * std::cos(slope), 1e-6);
}

TEST(WheelGroundContact, OnASlopeAlongTheWheelsPathTheContactMovesUphillOnTheRim) {
  // Ground rising along +x at 0.4 rad; the wheel rolls along x. The contact is where the rim's
  // radius is normal to the plane: 0.4 rad ahead of the lowest point.
  const double slope = 0.4;
  const ElevationMap plane = test::planeMap(std::tan(slope), 0.0);
  const Eigen::Vector3d centre(0.0, 0.0, kR / std::cos(slope) - 0.001);
  const auto contacts = wheelGroundContacts(plane, wheelAt(centre, {0, 1, 0}));
  const Eigen::Vector3d n(-std::sin(slope), 0.0, std::cos(slope));
  for (int edge = 0; edge < 2; ++edge) {
    const WheelGroundContact& c = contacts[static_cast<std::size_t>(edge)];
    ASSERT_TRUE(c.valid);
    const Eigen::Vector3d rim_centre = centre + Eigen::Vector3d(0.0, (edge - 0.5) * kW, 0.0);
    EXPECT_NEAR((c.point_on_wheel - (rim_centre - kR * n)).norm(), 0.0, 1e-6);
    EXPECT_NEAR((c.normal - n).norm(), 0.0, 1e-6);
    EXPECT_NEAR(c.distance_m, -0.001 * std::cos(slope), 1e-6);
  }
}

TEST(WheelGroundContact, AStepOneCellWideIsASteepFacetAndOffTheMapThereIsNoGround) {
  // A 3 cm step up at x = 0 (cells 5 cm): a wheel rolling in +x with its rim over the facet
  // touches it with a normal pointing back at the wheel.
  ElevationMap step = test::planeMap(0.0, 0.0);
  for (int iy = 0; iy < step.sizeY(); ++iy)
    for (int ix = 0; ix < step.sizeX(); ++ix)
      if (step.geometry().cellCenter({ix, iy}).x() > 0.0) step.at(ix, iy) = 0.03f;
  const auto front = wheelGroundContacts(step, wheelAt({-0.03, 0.0, kR}, {0, 1, 0}));
  ASSERT_TRUE(front[0].valid);
  EXPECT_LT(front[0].distance_m, 0.0);
  EXPECT_LT(front[0].normal.x(), -0.3);
  EXPECT_GT(front[0].point_on_wheel.x(), -0.03);  // ahead of the axle

  const auto off = wheelGroundContacts(step, wheelAt({5.0, 0.0, kR}, {0, 1, 0}));
  EXPECT_FALSE(off[0].valid);
  EXPECT_FALSE(off[1].valid);
}

}  // namespace
}  // namespace terranav
