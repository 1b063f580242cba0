#pragma once
// The local half of the closed loop: a path follower that works on the map being built. Each
// mapping update hands it the new map (it rebuilds its own terrain model from it); every control
// period it returns one command towards the goal along the reference. MPPI with a cost preset is
// one implementation; the DWA baseline is the other.

#include <cstdint>
#include <memory>
#include <string>

#include "terranav/core/pose.hpp"
#include "terranav/costs/terrain_model.hpp"
#include "terranav/planners/local/controller_preset.hpp"
#include "terranav/planners/local/dwa.hpp"
#include "terranav/terrain/elevation_map.hpp"

namespace terranav {

/// One command of a local controller.
struct LocalCommand {
  Twist twist;
  bool blocked = false;   ///< no admissible motion: the controller returned a stop
  bool escaping = false;  ///< the robot's own state was a collision, and the command leaves it
};

/// A local controller on a live map.
class LocalController {
 public:
  virtual ~LocalController() = default;
  /// Display name, e.g. "MPPI-SR".
  virtual const std::string& name() const = 0;
  /// The map changed: rebuild the terrain model on `live_map` (unknown cells are NaN).
  virtual void setMap(const ElevationMap& live_map) = 0;
  /// One control step from `pose` moving at `current` towards `goal` along `reference` (>= 1
  /// pose, map frame). Requires setMap() first.
  virtual LocalCommand computeCommand(const Pose2& pose, const Twist& current,
                                      const Path& reference, const Pose2& goal) = 0;
};

/// MPPI with a resolved controller preset (its costs, Sock parameters and MPPI settings); the
/// live map's unknown cells are collisions for its cost terms, as in every terrain model.
std::unique_ptr<LocalController> makeMppiLocalController(const std::string& name,
                                                         const ControllerSetup& setup,
                                                         std::uint64_t seed);

/// The DWA baseline as the paper configured it: the live map binarised by the traversability
/// of `binarise`'s analysis (Sock's Slope-Traversability mask, the paper's choice), unknown cells
/// blocked, obstacles inflated by params.inflation_radius_m around the robot's radius.
std::unique_ptr<LocalController> makeDwaLocalController(const std::string& name,
                                                        const TerrainSetup& binarise,
                                                        const DwaParams& params);

/// The paper's DWA for `robot`: its limits, its inscribed radius (half the shorter side of the
/// chassis) for collisions, 0.25 m inflation, DWB's critic weights.
DwaParams dwaParamsFor(const RobotParams& robot);

/// The free mask DWA sees: 1 where the model's map cell is known and traversable.
MaskLayer binarisedFreeMask(const TerrainModel& model);

}  // namespace terranav
