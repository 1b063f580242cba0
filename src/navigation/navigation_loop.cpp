#include "terranav/navigation/navigation_loop.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <optional>

#include "live_map.hpp"
#include "terranav/core/error.hpp"
#include "terranav/navigation/path_window.hpp"
#include "terranav/planners/global/global_planner.hpp"
#include "terranav/robot/stability.hpp"
#include "terranav/sim/kinematic_simulator.hpp"

namespace terranav {

using Clock = std::chrono::steady_clock;

void NavigationOptions::validate(const std::string& source) const {
  const auto positive = [&](double v, const char* key) {
    TERRANAV_REQUIRE(std::isfinite(v) && v > 0.0, source, key, "must be positive", toText(v));
  };
  positive(control_dt_s, "control_dt_s");
  TERRANAV_REQUIRE(command_delay_s >= 0.0 && command_delay_s < control_dt_s, source,
                   "command_delay_s", "must be in [0, control_dt_s)", toText(command_delay_s));
  positive(goal_tolerance_m, "goal_tolerance_m");
  positive(planner_time_limit_s, "planner_time_limit_s");
  positive(reference_length_m, "reference_length_m");
  TERRANAV_REQUIRE(std::isfinite(start_search_radius_m) && start_search_radius_m >= 0.0 &&
                       start_search_radius_m <= 10.0,
                   source, "start_search_radius_m", "must be in [0, 10] m",
                   toText(start_search_radius_m));
  TERRANAV_REQUIRE(std::isfinite(goal_search_radius_m) && goal_search_radius_m >= 0.0 &&
                       goal_search_radius_m <= 10.0,
                   source, "goal_search_radius_m", "must be in [0, 10] m",
                   toText(goal_search_radius_m));
  TERRANAV_REQUIRE(
      std::isfinite(unseen_cost_per_m) && unseen_cost_per_m >= 0.0 && unseen_cost_per_m <= 1e6,
      source, "unseen_cost_per_m", "must be in [0, 1e6]", toText(unseen_cost_per_m));
  positive(stuck_min_progress_m, "stuck_min_progress_m");
  positive(backup_distance_m, "backup_distance_m");
  positive(backup_speed_mps, "backup_speed_mps");
  TERRANAV_REQUIRE(recovery_after_blocked_steps > 0 && recovery_after_blocked_steps <= 1000000,
                   source, "recovery_after_blocked_steps", "must be in [1, 1e6]",
                   toText(recovery_after_blocked_steps));
  TERRANAV_REQUIRE(max_recoveries >= 0 && max_recoveries <= 1000000, source, "max_recoveries",
                   "must be in [0, 1e6]", toText(max_recoveries));
  TERRANAV_REQUIRE(std::isfinite(time_limit_s) && time_limit_s >= 0.0 && time_limit_s <= 1e6,
                   source, "time_limit_s", "must be in [0, 1e6] s (0: automatic)",
                   toText(time_limit_s));
  for (const auto& [v, key] : {std::pair{control_steps_per_update, "control_steps_per_update"},
                               {stuck_window_steps, "stuck_window_steps"},
                               {blocked_steps_to_abort, "blocked_steps_to_abort"}})
    TERRANAV_REQUIRE(v > 0 && v <= 1000000, source, key, "must be in [1, 1e6]", toText(v));
  TERRANAV_REQUIRE(!planner.empty(), source, "planner", "must not be empty", "");
  mapping.validate(source);
}

const char* toString(NavigationStatus status) {
  switch (status) {
    case NavigationStatus::kReached:
      return "reached";
    case NavigationStatus::kTimeout:
      return "timeout";
    case NavigationStatus::kStuck:
      return "stuck";
    case NavigationStatus::kBlocked:
      return "blocked";
    case NavigationStatus::kTipped:
      return "tipped";
  }
  return "?";
}

ElevationMap inpaintUnknown(const ElevationMap& map) {
  ElevationMap out = map;
  const int nx = map.sizeX(), ny = map.sizeY();
  std::vector<CellIndex> ring, next;
  Eigen::Matrix<std::uint8_t, Eigen::Dynamic, Eigen::Dynamic> queued =
      Eigen::Matrix<std::uint8_t, Eigen::Dynamic, Eigen::Dynamic>::Zero(nx, ny);
  const auto neighbours = [&](int ix, int iy, auto&& visit) {
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const int x = ix + dx, y = iy + dy;
        if ((dx != 0 || dy != 0) && x >= 0 && y >= 0 && x < nx && y < ny) visit(x, y);
      }
  };
  // The first ring: unknown cells next to a known one.
  for (int iy = 0; iy < ny; ++iy)
    for (int ix = 0; ix < nx; ++ix) {
      if (!map.isKnown(ix, iy)) continue;
      neighbours(ix, iy, [&](int x, int y) {
        if (!map.isKnown(x, y) && !queued(x, y)) {
          queued(x, y) = 1;
          ring.push_back({x, y});
        }
      });
    }
  if (ring.empty() && map.knownCount() == 0) {
    out.elevation().setZero();
    return out;
  }
  // Continuation never leaves the heights the map has seen.
  const auto [lo, hi] = *map.heightRange();
  while (!ring.empty()) {
    // Every cell of a ring takes the mean, over its neighbours filled before the ring, of the
    // line through the neighbour and the cell beyond it continued by one cell (the neighbour's
    // own height where there is no cell beyond): order-free, and a slope runs on into the
    // unknown instead of levelling off, so an unseen stretch of ramp keeps rising and meets the
    // ground beside it in a step, not in a smooth fake slope.
    std::vector<float> values(ring.size());
    for (std::size_t i = 0; i < ring.size(); ++i) {
      double sum = 0.0;
      int n = 0;
      neighbours(ring[i].ix, ring[i].iy, [&](int x, int y) {
        if (!out.isKnown(x, y)) return;
        const int x2 = 2 * x - ring[i].ix, y2 = 2 * y - ring[i].iy;
        const bool line = x2 >= 0 && y2 >= 0 && x2 < nx && y2 < ny && out.isKnown(x2, y2);
        sum += line ? 2.0 * out.at(x, y) - out.at(x2, y2) : out.at(x, y);
        ++n;
      });
      values[i] = std::clamp(static_cast<float>(sum / std::max(n, 1)), lo, hi);
    }
    next.clear();
    for (std::size_t i = 0; i < ring.size(); ++i) out.at(ring[i].ix, ring[i].iy) = values[i];
    for (const CellIndex& c : ring)
      neighbours(c.ix, c.iy, [&](int x, int y) {
        if (!out.isKnown(x, y) && !queued(x, y)) {
          queued(x, y) = 1;
          next.push_back({x, y});
        }
      });
    ring.swap(next);
  }
  return out;
}

bool clearBehind(const TerrainPlanningContext& terrain, const ElevationMap& live, const Pose2& pose,
                 double distance_m) {
  const GridGeometry& g = terrain.map().geometry();
  const double step = 0.25 * g.resolution;
  const int n = std::max(1, static_cast<int>(std::ceil(distance_m / step)));
  for (int k = 1; k <= n; ++k) {
    const double back = distance_m * k / n;
    const Pose2 q{pose.x - back * std::cos(pose.yaw), pose.y - back * std::sin(pose.yaw), pose.yaw};
    const auto cell = g.cellAt(q.position());
    if (!cell || !live.isKnown(cell->ix, cell->iy) || !terrain.validity().isValid(q)) return false;
  }
  return true;
}

namespace {

// The robot's true base: Bullet's chassis attitude over the truth's support plane, or the
// kinematic robot standing on the truth.
Eigen::Isometry3d trueBase(const Plant& plant, const ElevationMap& truth, double radius) {
  Eigen::Isometry3d base = basePoseOnTerrain(truth, radius, plant.pose());
  if (plant.kind() == PlantKind::kBullet && !plant.trajectory3d().empty()) {
    const PoseSample3& s = plant.trajectory3d().back();
    base.linear() = (Eigen::AngleAxisd(s.yaw, Eigen::Vector3d::UnitZ()) *
                     Eigen::AngleAxisd(s.pitch, Eigen::Vector3d::UnitY()) *
                     Eigen::AngleAxisd(s.roll, Eigen::Vector3d::UnitX()))
                        .toRotationMatrix();
  }
  return base;
}

class Loop {
 public:
  Loop(const NavigationWorld& world, const Pose2& start, const Path& waypoints,
       LocalController& controller, const NavigationOptions& options,
       const std::function<void(const NavigationSnapshot&)>& on_update);
  NavigationResult run();

 private:
  void mapAndPlan(int step);
  void plan(NavigationUpdate& update, const ElevationMap& live);
  Pose2 target() const { return waypoints_[waypoint_]; }
  /// The planner's model of the live map (filled, unseen cells dearer), built on first use
  /// after each update: the global planner's, and the back-up's check.
  const TerrainPlanningContext& liveTerrain(const ElevationMap& live);
  double timeLimit() const;
  std::optional<NavigationStatus> controlStep();
  Twist command(const Pose2& pose);
  Twist backUp();
  /// The plant's true base pose on the ground truth.
  Eigen::Isometry3d robotBase() const {
    return trueBase(*plant_, *world_.truth, world_.robot->footprint_radius_m);
  }

  const NavigationWorld& world_;
  const Path& waypoints_;
  LocalController& controller_;
  const NavigationOptions& options_;
  const std::function<void(const NavigationSnapshot&)>& on_update_;
  std::unique_ptr<Plant> plant_;
  std::unique_ptr<LiveMap> live_;
  StuckDetector stuck_;
  NavigationResult result_;
  Path global_path_;
  std::unique_ptr<TerrainPlanningContext> terrain_;  // liveTerrain(), reset at each update
  // Progress along a global path: the net advance along each path while it stands (a replan
  // that finds the way longer or shorter is neither), fed to stuck_.
  double advanced_m_ = 0.0;
  double last_to_go_ = NAN;  // NaN: the path has just been replaced
  int waypoint_ = 0;
  int blocked_run_ = 0;
  int backup_steps_left_ = 0;
  bool replan_now_ = true;
};

Loop::Loop(const NavigationWorld& world, const Pose2& start, const Path& waypoints,
           LocalController& controller, const NavigationOptions& options,
           const std::function<void(const NavigationSnapshot&)>& on_update)
    : world_(world),
      waypoints_(waypoints),
      controller_(controller),
      options_(options),
      on_update_(on_update),
      stuck_(options.stuck_window_steps, options.stuck_min_progress_m) {
  const GridGeometry& g = world.truth->geometry();
  TERRANAV_REQUIRE(g.contains(start.position()), "navigate", "start", "is off the map",
                   toText(start.x) + " " + toText(start.y));
  TERRANAV_REQUIRE(!waypoints.empty(), "navigate", "waypoints", "needs at least one goal", "");
  for (const Pose2& w : waypoints)
    TERRANAV_REQUIRE(g.contains(w.position()), "navigate", "goal", "is off the map",
                     toText(w.x) + " " + toText(w.y));
  const DiffDriveLimits limits = world.robot->driveLimits();
  plant_ = makePlant(world.plant, {world.truth, world.solids, world.robot}, limits, start,
                     options.control_dt_s, options.command_delay_s);
  live_ = std::make_unique<LiveMap>(*world.truth, options.mapping, robotBase(), options.seed,
                                    world.robot->footprint_radius_m);
}

double Loop::timeLimit() const {
  if (options_.time_limit_s > 0) return options_.time_limit_s;
  double length = distance(plant_->pose(), waypoints_.front());
  for (std::size_t i = 1; i < waypoints_.size(); ++i)
    length += distance(waypoints_[i - 1], waypoints_[i]);
  // Detours round what the map reveals and the controllers' slowing on slopes take several
  // times the straight route at top speed (MPPI on sim_world: about 0.2 m/s over 2 x the route).
  return 5.0 * length / world_.robot->max_v_mps + 60.0;
}

const TerrainPlanningContext& Loop::liveTerrain(const ElevationMap& live) {
  if (!terrain_)
    terrain_ = std::make_unique<TerrainPlanningContext>(
        inpaintUnknown(live), world_.planning,
        live.elevation().array().isNaN().cast<std::uint8_t>(), options_.unseen_cost_per_m);
  return *terrain_;
}

void Loop::plan(NavigationUpdate& update, const ElevationMap& live) {
  const Pose2 pose = live_->estimatedPose();
  terrain_.reset();                   // the map has changed
  if (options_.planner == "route") {  // the paper's route mode: the line to the waypoint
    Pose2 goal = target();
    goal.yaw = std::atan2(goal.y - pose.y, goal.x - pose.x);
    global_path_ = {pose, goal};
    return;
  }
  const auto t0 = Clock::now();
  const TerrainPlanningContext& context = liveTerrain(live);
  PlanRequest request;
  request.planner = options_.planner;
  request.start = pose;
  request.goal = target();
  request.time_limit_s = options_.planner_time_limit_s;
  PlanResult r = planPath(context, request);
  // A robot pressed against an edge stands where no pose is valid for the planner, and a
  // waypoint on an edge of the live map may be invalid there too: plan from (to) the nearest
  // valid pose around it (rings of 0.1 m up to the search radius).
  const auto search = [&](PlanStatus invalid, double max_radius, Pose2& moved, const Pose2& at) {
    for (double radius = 0.1; r.status == invalid && radius <= max_radius + 1e-9; radius += 0.1)
      for (int k = 0; k < 8 && r.status == invalid; ++k) {
        moved = {at.x + radius * std::cos(k * M_PI / 4), at.y + radius * std::sin(k * M_PI / 4),
                 at.yaw};
        r = planPath(context, request);
      }
  };
  search(PlanStatus::kInvalidStart, options_.start_search_radius_m, request.start, pose);
  search(PlanStatus::kInvalidGoal, options_.goal_search_radius_m, request.goal, target());
  if (isSolved(r.status)) {  // from the robot, to the waypoint
    if (distance(request.start, pose) > 0.0) r.path.insert(r.path.begin(), pose);
    if (distance(request.goal, target()) > 0.0) r.path.push_back(target());
  }
  update.planned = true;
  update.plan = r.status;
  if (isSolved(r.status) && r.path.size() >= 2) {
    global_path_ = r.path;
    last_to_go_ = NAN;
    ++result_.replans;
  } else {
    ++result_.plan_failures;
    if (global_path_.empty()) {
      global_path_ = {pose, target()};  // nothing better yet
      last_to_go_ = NAN;
    }
  }
  update.planning_s = std::chrono::duration<double>(Clock::now() - t0).count();
}

void Loop::mapAndPlan(int step) {
  NavigationUpdate update;
  update.time_s = step * options_.control_dt_s;
  update.waypoint = waypoint_;
  const auto t0 = Clock::now();
  const ElevationMap& live = live_->update(robotBase());
  const auto t1 = Clock::now();
  controller_.setMap(live);
  const auto t2 = Clock::now();
  update.mapping_s = std::chrono::duration<double>(t1 - t0).count();
  update.controller_map_s = std::chrono::duration<double>(t2 - t1).count();
  update.known_share =
      static_cast<double>(live.knownCount()) / static_cast<double>(live.geometry().cellCount());
  update.pose = live_->estimatedPose();
  plan(update, live);
  replan_now_ = false;
  result_.updates.push_back(update);
  if (on_update_) {
    const Path& trajectory = plant_->trajectory();
    on_update_({&result_.updates.back(), &live, &trajectory, &global_path_});
  }
}

// The local controller's command, and a recovery when it has been blocked for a while.
Twist Loop::command(const Pose2& pose) {
  // Route mode: the whole line to the waypoint, whose end is the goal (the paper's protocol).
  const Path reference = pathAhead(
      global_path_, pose, options_.planner == "route" ? INFINITY : options_.reference_length_m);
  const auto t0 = Clock::now();
  // The local goal is the end of the path ahead (the waypoint once it is within reach), so the
  // goal terms pull along the path, not straight at a waypoint behind a detour.
  const LocalCommand c =
      controller_.computeCommand(pose, plant_->velocity(), reference, reference.back());
  result_.control_time_s.push_back(std::chrono::duration<double>(Clock::now() - t0).count());
  blocked_run_ = c.blocked ? blocked_run_ + 1 : 0;
  result_.blocked_steps += c.blocked ? 1 : 0;
  result_.escape_steps += c.escaping ? 1 : 0;
  if (blocked_run_ >= options_.recovery_after_blocked_steps &&
      result_.recoveries < options_.max_recoveries &&
      clearBehind(liveTerrain(live_->current()), live_->current(), pose,
                  options_.backup_distance_m)) {
    ++result_.recoveries;
    blocked_run_ = 0;
    backup_steps_left_ = static_cast<int>(std::ceil(
        options_.backup_distance_m / (options_.backup_speed_mps * options_.control_dt_s)));
  }
  return c.twist;
}

Twist Loop::backUp() {
  --backup_steps_left_;
  return {-options_.backup_speed_mps, 0.0};
}

// One control period; a status when the run ends.
std::optional<NavigationStatus> Loop::controlStep() {
  const Pose2 pose = live_->estimatedPose();
  if (options_.planner == "route") {
    global_path_.front() = pose;  // the line always starts at the robot
  }
  plant_->step(backup_steps_left_ > 0 ? backUp() : command(pose));
  live_->move(robotBase());
  if (plant_->failed()) return NavigationStatus::kTipped;
  if (blocked_run_ >= options_.blocked_steps_to_abort) return NavigationStatus::kBlocked;
  // Progress and arrival are judged on the true pose.
  const double to_target = distance(plant_->pose(), target());
  if (to_target <= options_.goal_tolerance_m) {
    ++result_.waypoints_reached;
    if (waypoint_ + 1 == static_cast<int>(waypoints_.size())) return NavigationStatus::kReached;
    ++waypoint_;
    replan_now_ = true;
    stuck_ = StuckDetector(options_.stuck_window_steps, options_.stuck_min_progress_m);
    advanced_m_ = 0.0;
    global_path_.clear();
    return std::nullopt;
  }
  // Progress: along the global path when there is one (a detour may lead away from the target),
  // counted within each path, so that the ground a replan reveals is not lost progress.
  if (options_.planner == "route") {
    if (stuck_.update(to_target)) return NavigationStatus::kStuck;
    return std::nullopt;
  }
  const double to_go = pathLength(pathAhead(global_path_, plant_->pose(), INFINITY));
  if (std::isfinite(last_to_go_)) advanced_m_ += last_to_go_ - to_go;
  last_to_go_ = to_go;
  if (stuck_.update(-advanced_m_)) return NavigationStatus::kStuck;
  return std::nullopt;
}

NavigationResult Loop::run() {
  const auto t0 = Clock::now();
  const int max_steps =
      static_cast<int>(std::min(1e7, std::ceil(timeLimit() / options_.control_dt_s)));
  NavigationStatus status = NavigationStatus::kTimeout;
  mapAndPlan(0);
  if (waypoints_.size() == 1 &&
      distance(plant_->pose(), waypoints_.back()) <= options_.goal_tolerance_m) {
    status = NavigationStatus::kReached;
    result_.waypoints_reached = 1;
  } else {
    for (int step = 0; step < max_steps; ++step) {
      if (replan_now_ || (step > 0 && step % options_.control_steps_per_update == 0))
        mapAndPlan(step);
      if (const auto end = controlStep()) {
        status = *end;
        break;
      }
    }
  }
  NavigationResult& r = result_;
  r.status = status;
  r.reached = status == NavigationStatus::kReached;
  r.trajectory = plant_->trajectory();
  r.trajectory3d = plant_->trajectory3d();
  r.events = plant_->events();
  r.steps = plant_->steps();
  r.sim_time_s = r.steps * options_.control_dt_s;
  r.path_length_m = pathLength(r.trajectory);
  r.final_distance_m = distance(plant_->pose(), waypoints_.back());
  r.final_map = live_->current();
  r.last_global_path = global_path_;
  r.wall_time_s = std::chrono::duration<double>(Clock::now() - t0).count();
  return std::move(result_);
}

}  // namespace

NavigationResult navigate(const NavigationWorld& world, const Pose2& start, const Path& waypoints,
                          LocalController& controller, const NavigationOptions& options,
                          const std::function<void(const NavigationSnapshot&)>& on_update) {
  options.validate();
  TERRANAV_REQUIRE(world.truth != nullptr && world.robot != nullptr, "navigate", "world",
                   "needs a ground-truth map and a robot", "");
  Loop loop(world, start, waypoints, controller, options, on_update);
  return loop.run();
}

}  // namespace terranav
