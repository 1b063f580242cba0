#pragma once
// The paper's navigation system as one closed loop on simulated time (section "Navigation
// System"): every mapping period (about 1 s) the simulated depth camera takes a scan of the
// ground truth from the robot's true pose, the elevation mapper fuses it at the odometry's
// estimate (footprint fill under the robot, pose uncertainty), the local controller gets the new
// map, and the global path to the current waypoint is planned again on it; every control period
// (0.1 s) the local controller follows the path ahead and the plant (kinematic or Bullet)
// executes the command. Same seed, same inputs: the same trajectory (grid planners; OMPL's
// anytime planners stop on wall time).
//
// Unknown cells: for MPPI a state whose footprint reaches an unknown cell is a collision (it
// drives only where the camera has looked; unseen ground beyond a drop is not assumed flat);
// DWA's binary map blocks unknown cells, and its Sock test of a known cell uses the known
// neighbours only, so the seen area is eroded once, by DWA's own radius and inflation. For the
// global planner they are filled from the known cells around them, surfaces continued linearly
// (inpaintUnknown), and cost unseen_cost_per_m more per metre, so it plans optimistically through
// unexplored ground where no known way is about as cheap, and the next update corrects the path
// where the map shows otherwise.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "terranav/core/pose.hpp"
#include "terranav/costs/terrain_model.hpp"
#include "terranav/mapping/depth_camera.hpp"
#include "terranav/mapping/elevation_mapper.hpp"
#include "terranav/mapping/odometry.hpp"
#include "terranav/navigation/local_controller.hpp"
#include "terranav/navigation/plant.hpp"
#include "terranav/planners/global/plan_status.hpp"
#include "terranav/planners/global/terrain_planning.hpp"

namespace terranav {

/// The camera, odometry and mapper of the loop.
struct LiveMappingOptions {
  DepthCameraParams camera = DepthCameraParams::paper();
  double camera_height_m = 0.3;    ///< above the robot's base, on its centre
  double camera_pitch_rad = 0.45;  ///< below the horizon
  OdometryParams odometry;         ///< exact by default
  /// Its noise model is replaced by the camera's, and its footprint fills reach at least one
  /// cell beyond the robot's footprint.
  ElevationMapperParams mapper;
  /// Cell size of the live map over the truth's rectangle, m; 0: the truth's. Coarser than the
  /// camera's footprint on the ground (a 160 x 120 image leaves 2 cm cells sparse beyond 1-2 m)
  /// so that a scan covers the cells it looks at.
  double resolution_m = 0.05;
  bool fuse = true;  ///< hand the fused map (Fankhauser 2018) to planner and controller

  void validate(const std::string& source = "navigate") const;
};

/// Loop settings; the defaults are the paper's rates and goal tolerance.
struct NavigationOptions {
  double control_dt_s = 0.1;  ///< MPPI at 10 Hz
  /// Each command takes effect this long after the pose it was computed from, the previous one
  /// in force until then: a controller whose step takes this long on the robot. In [0, dt).
  double command_delay_s = 0.0;
  int control_steps_per_update = 10;  ///< mapping and planning every second
  double goal_tolerance_m = 0.15;     ///< a waypoint counts as reached within this
  double time_limit_s = 0.0;          ///< 0: 5 x the waypoints' polyline at top speed, + 60 s
  /// "route": the reference is the straight line from the robot to the current waypoint (the
  /// paper's route mode); else a planner name of planPath, run on the inpainted live map.
  std::string planner = "thetastar";
  double planner_time_limit_s = 1.0;
  /// When the robot's own pose is invalid for the planner (pressed against an edge), plan from
  /// the nearest valid pose within this radius (rings of 0.1 m, eight directions); 0: do not.
  double start_search_radius_m = 0.3;
  /// The same for a waypoint whose pose is invalid on the live map (on an edge, or in a cell
  /// seen only from one side): plan to the nearest valid pose within this radius, then on to
  /// the waypoint; 0: do not.
  double goal_search_radius_m = 0.3;
  /// Extra planning cost per metre through cells the live map does not know yet (the flat
  /// ground costs 1 per metre): the planner prefers a known way unless the unexplored one is
  /// this much cheaper. 0 plans through unknown ground as if it were known and flat.
  double unseen_cost_per_m = 2.0;
  double reference_length_m = 3.0;  ///< the part of the path ahead handed to the controller
  /// No progress of stuck_min_progress_m within this many steps: stuck. Progress is the net
  /// advance along the global path, each path counted while it stands (the distance to the
  /// waypoint in route mode).
  int stuck_window_steps = 300;
  double stuck_min_progress_m = 0.1;
  int blocked_steps_to_abort = 30;  ///< consecutive blocked control steps that end the run
  /// Recovery (as Nav2's BackUp behaviour): after this many consecutive blocked steps the robot
  /// backs up straight by backup_distance_m at backup_speed_mps, then the controller tries again;
  /// at most max_recoveries times per run, 0 disables it, and only where clearBehind allows.
  int recovery_after_blocked_steps = 5;
  double backup_distance_m = 0.15;
  double backup_speed_mps = 0.1;
  int max_recoveries = 5;
  LiveMappingOptions mapping;
  std::uint64_t seed = 1;  ///< camera noise and odometry; the controller has its own

  void validate(const std::string& source = "navigate") const;
};

/// How a closed-loop run ended.
enum class NavigationStatus {
  kReached,  ///< the last waypoint within the goal tolerance
  kTimeout,  ///< time limit while still making progress
  kStuck,    ///< no progress towards the current waypoint over the stuck window
  kBlocked,  ///< the local controller found no admissible motion for blocked_steps_to_abort steps
  kTipped,   ///< the plant tipped over or left the map (Bullet plant)
};

/// Lower-case name ("reached", "timeout", "stuck", "blocked", "tipped").
const char* toString(NavigationStatus status);

/// The ground truth the loop runs in.
struct NavigationWorld {
  const ElevationMap* truth = nullptr;
  const std::vector<SolidBox>* solids = nullptr;  ///< may be null
  const RobotParams* robot = nullptr;
  PlantKind plant = PlantKind::kKinematic;
  /// The global planner's terrain setup (robot, analysis, costs); its robot is the plant's.
  TerrainSetup planning;
};

/// One mapping and planning update, as logged and as shown to the progress callback.
struct NavigationUpdate {
  double time_s = 0.0;
  Pose2 pose;                             ///< the estimate the loop works with
  int waypoint = 0;                       ///< index into the waypoints of the current target
  double known_share = 0.0;               ///< share of the map's cells known
  bool planned = false;                   ///< the planner ran
  PlanStatus plan = PlanStatus::kSolved;  ///< its outcome (when planned)
  double mapping_s = 0.0;                 ///< wall time of scan, integration, fusion
  double controller_map_s = 0.0;          ///< wall time of the controller's model rebuild
  double planning_s = 0.0;                ///< wall time of inpainting, planning model and planning
};

/// What the progress callback sees after each update (valid only during the call).
struct NavigationSnapshot {
  const NavigationUpdate* update = nullptr;
  const ElevationMap* live_map = nullptr;
  const Path* trajectory = nullptr;   ///< executed planar poses so far
  const Path* global_path = nullptr;  ///< the path being followed
};

/// Everything a closed-loop run produced.
struct NavigationResult {
  NavigationStatus status = NavigationStatus::kTimeout;
  bool reached = false;
  int waypoints_reached = 0;
  Path trajectory;  ///< true planar poses: the start and the pose after every control step
  std::vector<PoseSample3> trajectory3d;  ///< Bullet plant only
  std::vector<SimEvent> events;           ///< Bullet plant only
  int steps = 0;
  double sim_time_s = 0.0;
  double path_length_m = 0.0;
  double final_distance_m = 0.0;  ///< to the last waypoint
  int blocked_steps = 0;
  int recoveries = 0;     ///< back-ups after blocked steps
  int escape_steps = 0;   ///< control steps leaving a collision state (MppiParams::escape_distance)
  int replans = 0;        ///< planner runs that returned a path
  int plan_failures = 0;  ///< planner runs that did not (the previous path was kept)
  std::vector<double> control_time_s;  ///< wall time of each local control computation
  std::vector<NavigationUpdate> updates;
  ElevationMap final_map;  ///< the live map at the end
  Path last_global_path;
  double wall_time_s = 0.0;
};

/// Runs the loop from `start` through `waypoints` (>= 1, the last is the goal) with `controller`.
/// `on_update` (optional) is called after every update. Throws InputError for invalid options,
/// a start or waypoint off the map, or a start the plant rejects; never inside the loop.
NavigationResult navigate(const NavigationWorld& world, const Pose2& start, const Path& waypoints,
                          LocalController& controller, const NavigationOptions& options,
                          const std::function<void(const NavigationSnapshot&)>& on_update = {});

/// The map with every unknown cell filled, ring by ring from the known cells inwards: each cell
/// takes the mean over its already filled 8-neighbours of the surface continued linearly through
/// the neighbour (2 h(n) - h(beyond n), or h(n) alone at an edge), clamped to the known heights
/// (an optimistic guess for planning through unexplored ground that keeps slopes sloping). A map
/// without known cells is returned filled with 0.
ElevationMap inpaintUnknown(const ElevationMap& map);

/// Whether the robot can back up straight from `pose` by distance_m: every pose along the way
/// (a quarter cell apart) lies on a cell the live map knows and is valid on `terrain` (the
/// planner's model of that map). The loop's recovery backs up only then, as Nav2's BackUp checks
/// its costmap, so it does not reverse off a drop it cannot see behind it.
bool clearBehind(const TerrainPlanningContext& terrain, const ElevationMap& live, const Pose2& pose,
                 double distance_m);

}  // namespace terranav
