#pragma once
// Rigid-body simulation of the four-wheel differential-drive robot on a terrain, in Bullet: the
// elevation map as a btHeightfieldTerrainShape, the robot one rigid body (a box chassis and four
// cylinder wheels in a compound shape), a fixed step of 1/240 s and 30 solver iterations, a fresh
// world per BulletWorld. The wheels are velocity-controlled with a torque limit: the solver makes
// each wheel contact stick to the ground at the wheel's surface speed, up to the motor's force
// along the rolling direction, and solves each contact's friction as Coulomb's cone
// (driven_wheel_solver.hpp). Separate wheel bodies on hinge motors needed 50 iterations and
// more, the chassis-wheel mass ratio slowing the solver, and Bullet's one friction row per contact
// let them skid-steer where Coulomb friction would not. The wheels touch the heightfield at their
// rim edges (wheel_ground_contact.hpp), not through Bullet's triangle contacts, whose points
// behind the axle or with tilted normals made the robot tip 0.07-0.17 rad before its static
// limit. The robot starts resting on the ground, its lowest wheel edge touching it. Static boxes
// give bricks, ledges and platforms their vertical walls (the heightfield alone would make each a
// ramp one cell wide). It confirms the analytic tip-over margin (tip_over.hpp) and drives the
// robot with the same (v, w) commands as the kinematic simulator. Bullet types stay in the .cpp
// files.

#include <cmath>
#include <memory>
#include <vector>

#include <Eigen/Geometry>

#include "terranav/core/pose.hpp"
#include "terranav/robot/robot_params.hpp"
#include "terranav/sim/sim_events.hpp"
#include "terranav/terrain/elevation_map.hpp"
#include "terranav/terrain/terrain_builder.hpp"

namespace terranav {

/// What Bullet needs beyond RobotParams: masses, wheels, motors, friction, solver.
struct BulletRobotParams {
  double chassis_mass_kg = 2.0;
  double wheel_mass_kg = 0.1;  ///< each; part of the robot's one rigid body
  double wheel_radius_m = 0.04;
  double wheel_width_m = 0.03;
  double max_wheel_torque_nm = 0.5;  ///< per wheel motor
  double friction = 2.0;             ///< wheels and terrain (Bullet multiplies the two)
  /// The chassis against the terrain and the solids; by default the wheels' rubber.
  double chassis_friction = 2.0;
  double time_step_s = 1.0 / 240.0;
  int solver_iterations = 30;

  /// Throws InputError naming source and key for non-positive or non-finite values.
  void validate(const char* source = "bullet robot") const;
};

/// Height above the wheels' contact plane at which the Bullet model puts the chassis' own centre
/// of mass, so that the robot's, wheels included, is at RobotParams::com_height_m:
/// (com (m_chassis + 4 m_wheel) - 4 m_wheel r) / m_chassis. Throws InputError when that lies
/// outside the chassis box.
double chassisComHeight(const RobotParams& robot, const BulletRobotParams& params = {});

/// The robot as the Bullet model stands for the analytic limits: its centre of mass where the
/// file puts it (chassisComHeight makes that so), and its lateral support at the wheels' outer
/// rims (a cylinder wheel tilted sideways rests on its rim): track_width_m + wheel_width_m.
RobotParams bulletSupportRobot(const RobotParams& robot, const BulletRobotParams& params = {});

/// Height of the chassis box centre above the wheels' contact plane: clearance_m + height_m / 2.
inline double chassisCentreHeight(const RobotParams& robot) {
  return robot.clearance_m + 0.5 * robot.height_m;
}

class BulletWorld {
 public:
  /// Builds the world: the terrain (unknown cells at the lowest known height) and the robot,
  /// standing at `start` with its wheels on the ground. Throws InputError for invalid
  /// parameters, a map without known cells or a start off the map.
  BulletWorld(const ElevationMap& terrain, const RobotParams& robot, const Pose2& start,
              const BulletRobotParams& params = {});
  /// Same, with static boxes on the terrain (SolidBox, e.g. Scenario::solids) and event rules.
  /// Throws InputError also for a NaN cell under the start or a box that is not a box.
  BulletWorld(const ElevationMap& terrain, const std::vector<SolidBox>& solids,
              const RobotParams& robot, const Pose2& start, const BulletRobotParams& params = {},
              const EventThresholds& thresholds = {});
  ~BulletWorld();
  BulletWorld(const BulletWorld&) = delete;
  BulletWorld& operator=(const BulletWorld&) = delete;

  /// Runs duration_s of simulated time (whole fixed steps) with the wheels driven at the
  /// speeds of the body twist (v, w); v = w = 0 holds the wheels (brakes).
  void drive(const Twist& command, double duration_s);

  /// Sets gravity (m/s^2, map frame; the default is (0, 0, -9.81)). A tilt table turns gravity
  /// instead of the ground, so the robot stands still while its support tilts. The event rules
  /// keep judging tilt and downhill against the terrain, not gravity.
  void setGravity(const Eigen::Vector3d& gravity);

  /// The chassis' pose (centre of its box) in the map frame.
  Eigen::Isometry3d chassisPose() const;
  /// Planar pose of the chassis: position and heading of its forward axis.
  Pose2 planarPose() const;
  /// Linear velocity of the chassis, m/s, map frame.
  Eigen::Vector3d chassisVelocity() const;
  /// Angle between the chassis' up axis and the terrain normal under it, rad.
  double tiltFromTerrainRad() const;
  /// True once a tipped event was raised (tilt from the terrain beyond the threshold for the
  /// sustain time, or upside down).
  bool tippedOver() const { return monitor_.tipped(); }
  /// Events so far (EventMonitor's rules), in time order.
  const std::vector<SimEvent>& events() const { return monitor_.events(); }
  /// Simulated time so far, s.
  double time() const { return time_s_; }

 private:
  bool chassisTouches() const;

  struct Impl;
  std::unique_ptr<Impl> impl_;
  EventMonitor monitor_;
  double time_s_ = 0.0;
};

}  // namespace terranav
