#pragma once
// The plant a controller drives: the kinematic unicycle of the authors' protocol, or the
// four-wheel robot in Bullet (a fresh world per plant). Both clamp each command to the robot's
// velocity and acceleration limits with the shared DiffDriveModel and apply it for one control
// period, after an optional command delay (the time a controller's step takes on a real robot,
// while the previous command stays in force); only the physics after that differs. The Bullet plant
// also records the executed 3D trajectory and the physical events (sim_events.hpp).

#include <memory>
#include <string>
#include <vector>

#include "terranav/core/pose.hpp"
#include "terranav/robot/diff_drive.hpp"
#include "terranav/robot/robot_params.hpp"
#include "terranav/sim/bullet_world.hpp"
#include "terranav/sim/sim_events.hpp"
#include "terranav/terrain/elevation_map.hpp"
#include "terranav/terrain/terrain_builder.hpp"

namespace terranav {

/// Which plant runs.
enum class PlantKind { kKinematic, kBullet };

/// "kinematic" or "bullet".
const char* toString(PlantKind kind);

/// Parses "kinematic" or "bullet"; InputError naming source, key and value otherwise.
PlantKind parsePlantKind(const std::string& text, const std::string& source,
                         const std::string& key);

/// One executed pose in 3D: chassis centre, its roll, pitch, yaw (ZYX) and its linear velocity,
/// map frame.
struct PoseSample3 {
  double time_s = 0.0;
  double x = 0.0, y = 0.0, z = 0.0;
  double roll = 0.0, pitch = 0.0, yaw = 0.0;
  double vx = 0.0, vy = 0.0, vz = 0.0;  ///< m/s
};

/// Interface of a plant, stepped once per control period.
class Plant {
 public:
  virtual ~Plant() = default;
  /// Which implementation this is.
  virtual PlantKind kind() const = 0;
  /// Clamps the command to the limits and applies it for one control period.
  virtual void step(const Twist& command) = 0;
  /// Planar pose now (what the controller sees).
  virtual Pose2 pose() const = 0;
  /// The last applied (clamped) command: the velocity the controller's model starts from.
  virtual const Twist& velocity() const = 0;
  /// Planar pose after every step, the start included.
  virtual const Path& trajectory() const = 0;
  /// Control steps so far.
  int steps() const { return static_cast<int>(trajectory().size()) - 1; }
  /// Executed 3D trajectory (empty for a plant without one).
  virtual const std::vector<PoseSample3>& trajectory3d() const = 0;
  /// Physical events so far (none for the kinematic plant).
  virtual const std::vector<SimEvent>& events() const = 0;
  /// True once the run cannot go on physically (tipped over or left the map).
  virtual bool failed() const = 0;
};

/// What a plant is built on: the terrain, its solids and the robot.
struct PlantWorld {
  const ElevationMap* map = nullptr;
  const std::vector<SolidBox>* solids = nullptr;  ///< may be null (none)
  const RobotParams* robot = nullptr;
  const BulletRobotParams* bullet = nullptr;  ///< masses, motors, friction; null: the defaults
  const EventThresholds* events = nullptr;    ///< event rules; null: the defaults
};

/// A plant of the given kind at `start`, stepped every dt seconds; each command takes effect
/// command_delay_s (in [0, dt)) into its period. Throws InputError for a start the Bullet world
/// rejects (off the map, unknown cell) and for a delay outside [0, dt).
std::unique_ptr<Plant> makePlant(PlantKind kind, const PlantWorld& world,
                                 const DiffDriveLimits& limits, const Pose2& start, double dt,
                                 double command_delay_s = 0.0);

}  // namespace terranav
