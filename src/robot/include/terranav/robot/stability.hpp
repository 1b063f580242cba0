#pragma once
// Tip-over stability of the robot as a per-state quantity: roll and pitch on the support plane
// under the footprint, the static margin about each edge of the wheels' support rectangle, and
// the force-angle stability measure of Papadopoulos and Rey (1996), which adds the robot's
// acceleration to gravity.
//
// Force angle (Papadopoulos and Rey, "A New Measure of Tipover Stability Margin for Mobile
// Manipulators", ICRA 1996). Contact points p_1..p_n counter-clockwise seen from above the
// support; tip-over axis i runs from p_i to p_{i+1}, a_i its unit vector. With the centre of mass
// c, the axis normal through c is l_i = (I - a_i a_i^T)(p_{i+1} - c). The net force on the body
// that the supports must carry is f_r = m (g - a) (gravity plus the inertial force of the
// acceleration a of the centre of mass) and the net moment about c is n_r. Their parts that can
// tip the body about axis i are f_i = (I - a_i a_i^T) f_r and n_i = (a_i a_i^T) n_r; the moment
// is replaced by the force couple f_i* = f_i + (l^_i x n_i) / |l_i|. The angle theta_i between
// f_i* and l_i, positive while f_i* passes inside the support (the robot is pressed onto it),
// is the margin about edge i: it reaches 0 when the robot begins to tip about that edge.
// On flat ground at rest theta_i = atan(d_i / h) for an edge at distance d_i from the centre of
// mass' foot point and a centre of mass h above the support; on a slope theta tilts by the slope,
// and an acceleration of magnitude |a| tilts the net force by atan(|a| / g) against it. The
// measure is alpha = min_i(theta_i) |f_r| (N rad; the 1996 form, without the later |d_i| factor).
// Everything but fitSupportPlane is allocation-free, so cost modules may call it per state.

#include <array>
#include <optional>

#include <Eigen/Geometry>

#include "terranav/core/pose.hpp"
#include "terranav/robot/chassis_collision.hpp"
#include "terranav/robot/robot_params.hpp"
#include "terranav/terrain/elevation_map.hpp"

namespace terranav {

/// Standard gravity, m/s^2, pointing down the map's z axis.
inline Eigen::Vector3d standardGravity() { return {0.0, 0.0, -9.81}; }

/// Roll and pitch of the robot frame (ZYX angles, R = Rz(yaw) Ry(pitch) Rx(roll)), rad.
struct Attitude {
  double roll_rad = 0.0;   ///< > 0: left side up
  double pitch_rad = 0.0;  ///< > 0: nose down
};

/// Attitude of a robot at heading yaw_rad standing on a plane of gradient (dz/dx, dz/dy).
Attitude attitudeOnPlane(const Eigen::Vector2d& gradient, double yaw_rad);
/// Attitude of a rotation matrix whose columns are the robot's forward, left and up axes.
Attitude attitudeOf(const Eigen::Matrix3d& axes);

/// Least-squares plane through the known cell centres within radius_m of p (the footprint disk,
/// as terrain analysis fits it); origin = the plane at p. nullopt with fewer than 3 points, or
/// with an unknown cell in the disk.
std::optional<SupportPlane> fitSupportPlane(const ElevationMap& map, const Eigen::Vector2d& p,
                                            double radius_m);

/// The robot's base frame standing at p on `map`: origin on the plane fitted over the known
/// cells of the footprint disk (radius_m), x along the heading in that plane, z its normal. Off a
/// fit (fewer than 3 known cells) it stands level at the cell's height (0 when unknown).
Eigen::Isometry3d basePoseOnTerrain(const ElevationMap& map, double radius_m, const Pose2& p);

/// The four edges of the wheels' support rectangle, in the order of the polygon's edges.
enum class SupportEdge { kLeft = 0, kRear = 1, kRight = 2, kFront = 3 };
/// "left", "rear", "right", "front".
const char* toString(SupportEdge edge);

/// Contact points counter-clockwise seen from above the support: front-left, rear-left,
/// rear-right, front-right; edge i runs from point i to point i + 1 (SupportEdge order).
struct SupportPolygon {
  std::array<Eigen::Vector3d, 4> points;
};

/// The robot's support and centre of mass in the map frame.
struct RobotSupport {
  SupportPolygon polygon;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();  ///< columns: forward, left, up
};

/// The wheel contact rectangle (wheel_base x track_width) of a robot whose contact frame (origin
/// = centre of the rectangle, z = the support normal, x = forward) is `contact_frame`; the centre
/// of mass lies com_height_m along z.
RobotSupport robotSupport(const RobotParams& robot, const Eigen::Isometry3d& contact_frame);
/// Same for a robot at heading yaw_rad standing on `plane` with its centre above plane.origin.
RobotSupport robotSupportOnPlane(const RobotParams& robot, const SupportPlane& plane,
                                 double yaw_rad);

/// Force-angle stability about each edge of a support polygon.
struct ForceAngleStability {
  std::array<double, 4> angle_rad{};                ///< theta_i; <= 0: the robot tips about edge i
  SupportEdge critical_edge = SupportEdge::kFront;  ///< the edge of the smallest angle
  double min_angle_rad = 0.0;                       ///< min_i theta_i
  double measure = 0.0;  ///< alpha = min_i theta_i |f_r|, N rad (m/s^2 rad for a unit mass)
  double angle(SupportEdge e) const { return angle_rad[static_cast<int>(e)]; }
};

/// Force angle of a body with centre of mass `com` and mass mass_kg on `polygon`, under
/// `gravity` (m/s^2), with its centre of mass accelerating at `acceleration` (m/s^2) and an
/// extra moment `moment_nm` about the centre of mass (N m; 0 for the robot alone).
ForceAngleStability forceAngleStability(const SupportPolygon& polygon, const Eigen::Vector3d& com,
                                        const Eigen::Vector3d& gravity,
                                        const Eigen::Vector3d& acceleration, double mass_kg = 1.0,
                                        const Eigen::Vector3d& moment_nm = Eigen::Vector3d::Zero());

/// Static margin per edge: the force angle with no acceleration, under standard gravity.
ForceAngleStability staticEdgeMargins(const RobotSupport& support);

/// Acceleration of the robot's centre of mass for a planar motion with forward speed v_mps,
/// yaw rate w_radps and forward acceleration dv_dt (m/s^2), in the map frame: dv/dt along the
/// forward axis and the centripetal v w towards the left axis (a left turn pushes the robot out
/// to the right).
Eigen::Vector3d planarAcceleration(const Eigen::Matrix3d& axes, double v_mps, double w_radps,
                                   double dv_dt);

/// Everything a cost term reads about tip-over at one state.
struct StabilityState {
  Attitude attitude;
  ForceAngleStability static_margin;  ///< at rest
  ForceAngleStability dynamic;        ///< with the state's acceleration
};

/// The robot at `pose` on `plane` moving with `velocity` and forward acceleration dv_dt.
StabilityState stabilityAtState(const RobotParams& robot, const SupportPlane& plane,
                                const Pose2& pose, const Twist& velocity, double dv_dt);

}  // namespace terranav
