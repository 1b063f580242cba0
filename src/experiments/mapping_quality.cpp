#include "terranav/experiments/mapping_quality.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <limits>
#include <ostream>
#include <sstream>

#include "mapping_quality_detail.hpp"
#include "terranav/core/error.hpp"
#include "terranav/core/random.hpp"
#include "terranav/core/text_io.hpp"
#include "terranav/mapping/depth_camera.hpp"
#include "terranav/navigation/run_setup.hpp"
#include "terranav/planners/global/global_planner.hpp"
#include "terranav/robot/chassis_collision.hpp"
#include "terranav/robot/stability.hpp"

namespace terranav {

namespace fs = std::filesystem;

namespace mapping_quality {

void ErrorStats::add(double e) {
  ++n;
  sum += e;
  sum_abs += std::abs(e);
  sum2 += e * e;
  max_abs = std::max(max_abs, std::abs(e));
}
double ErrorStats::rmse() const { return n > 0 ? std::sqrt(sum2 / n) : std::nan(""); }
double ErrorStats::mae() const { return n > 0 ? sum_abs / n : std::nan(""); }
double ErrorStats::bias() const { return n > 0 ? sum / n : std::nan(""); }

namespace {

struct MapSpec {
  const char* id;
  const char* scenario;
  int authors_index;  ///< 0: a procedural scenario
};
constexpr MapSpec kMaps[] = {{"sim_world", "sim_world.yaml", 0},
                             {"authors_1", "authors_map_1.yaml", 1},
                             {"authors_2", "authors_map_2.yaml", 2},
                             {"authors_3", "authors_map_3.yaml", 3}};
const DepthNoiseKind kNoiseKinds[] = {DepthNoiseKind::kStructuredLight,
                                      DepthNoiseKind::kActiveStereo};

const MapSpec& findMap(const std::string& id) {
  for (const MapSpec& m : kMaps)
    if (id == m.id) return m;
  throwInputError("bench mapping", "--maps",
                  "unknown map id (valid: " + io::joined(mappingQualityMapIds(), ", ") + ")", id);
}

// Step edges of the truth: |second difference| along x or y above the threshold, grown by the
// margin (the cells whose fused heights a step reaches).
MaskLayer stepEdges(const ElevationMap& truth, const DriveSettings& s) {
  const int nx = truth.sizeX(), ny = truth.sizeY();
  MaskLayer kink = MaskLayer::Zero(nx, ny);
  const auto curved = [&](int x0, int y0, int x1, int y1, int x2, int y2) {
    const float a = truth.at(x0, y0), b = truth.at(x1, y1), c = truth.at(x2, y2);
    return std::isnan(a) || std::isnan(b) || std::isnan(c) ||
           std::abs(static_cast<double>(a) - 2.0 * b + c) > s.edge_curvature_m;
  };
  for (int iy = 0; iy < ny; ++iy)
    for (int ix = 0; ix < nx; ++ix)
      kink(ix, iy) = (ix > 0 && ix + 1 < nx && curved(ix - 1, iy, ix, iy, ix + 1, iy)) ||
                     (iy > 0 && iy + 1 < ny && curved(ix, iy - 1, ix, iy, ix, iy + 1));
  MaskLayer edge = MaskLayer::Zero(nx, ny);
  const int m = s.edge_margin_cells;
  for (int iy = 0; iy < ny; ++iy)
    for (int ix = 0; ix < nx; ++ix) {
      if (!kink(ix, iy)) continue;
      for (int y = std::max(0, iy - m); y <= std::min(ny - 1, iy + m); ++y)
        for (int x = std::max(0, ix - m); x <= std::min(nx - 1, ix + m); ++x) edge(x, y) = 1;
    }
  return edge;
}

// The path a drive follows from `start` to `goal`: Theta* on the truth with the scenario's
// robot (around bricks and the cone, as a navigating robot would go), else the straight line.
std::vector<Eigen::Vector2d> plannedLeg(const TerrainPlanningContext& context, const Pose2& start,
                                        const Pose2& goal, int& straight) {
  PlanRequest request;
  request.planner = "thetastar";
  request.start = start;
  request.goal = goal;
  const PlanResult r = planPath(context, request);
  std::vector<Eigen::Vector2d> points;
  if (r.status == PlanStatus::kSolved && r.path.size() >= 2) {
    for (std::size_t i = 1; i < r.path.size(); ++i) points.push_back(r.path[i].position());
  } else {
    ++straight;
    points.push_back(goal.position());
  }
  return points;
}

MapCase loadCase(const MapSpec& spec, const MappingQualityOptions& o, const DriveSettings& s) {
  MapCase mc;
  mc.id = spec.id;
  ScenarioContext context;
  context.authors_data_dir = o.authors_data_dir;
  mc.scenario = loadScenario(o.source_dir + "/scenarios/" + spec.scenario, context);
  const Scenario& sc = mc.scenario;
  const TerrainPlanningContext planning(sc.map, scenarioTerrainSetup(sc, ""));
  const auto leg = [&](DrivePlan& d, const Pose2& from, const Pose2& to) {
    const std::vector<Eigen::Vector2d> points = plannedLeg(planning, from, to, d.straight_legs);
    d.waypoints.insert(d.waypoints.end(), points.begin(), points.end());
    ++d.legs;
  };
  if (!sc.route.empty()) {  // the whole route as one drive
    DrivePlan d;
    d.label = "route";
    d.start = sc.route.front();
    for (std::size_t i = 1; i < sc.route.size(); ++i) leg(d, sc.route[i - 1], sc.route[i]);
    mc.drives.push_back(d);
  } else {
    const int n = std::min<int>(o.authors_tasks, static_cast<int>(sc.tasks.size()));
    for (int i = 0; i < n; ++i) {
      DrivePlan d;
      d.label = "task " + std::to_string(sc.tasks[i].id);
      d.start = sc.tasks[i].start;
      leg(d, sc.tasks[i].start, sc.tasks[i].goal);
      mc.drives.push_back(d);
    }
  }
  mc.edge = stepEdges(sc.map, s);
  mc.analysis.footprint_radius_m = sc.robot.footprint_radius_m;
  mc.truth_layers = analyzeTerrain(sc.map, mc.analysis);
  return mc;
}

// The planar poses of a drive, one per step: turn in place towards each waypoint, then drive
// straight to it.
Path drivePoses(const DrivePlan& plan, const DriveSettings& s) {
  Path poses{plan.start};
  Pose2 p = plan.start;
  const double max_turn = s.turn_rate_radps * s.step_s, max_move = s.speed_mps * s.step_s;
  for (const Eigen::Vector2d& w : plan.waypoints) {
    const Eigen::Vector2d a = p.position();
    const double length = (w - a).norm();
    if (length < 1e-9) continue;
    const double heading = std::atan2(w.y() - a.y(), w.x() - a.x());
    for (double left = wrapAngle(heading - p.yaw); std::abs(left) > 1e-12;
         left = wrapAngle(heading - p.yaw)) {
      p.yaw = wrapAngle(p.yaw + std::clamp(left, -max_turn, max_turn));
      poses.push_back(p);
    }
    const int n = static_cast<int>(std::ceil(length / max_move));
    for (int k = 1; k <= n; ++k) {
      const Eigen::Vector2d q = a + (static_cast<double>(k) / n) * (w - a);
      p.x = q.x();
      p.y = q.y();
      poses.push_back(p);
    }
  }
  return poses;
}

// 1 in every cell within `radius` of one of the points.
MaskLayer disksAround(const GridGeometry& g, const std::vector<Eigen::Vector2d>& points,
                      double radius) {
  MaskLayer mask = MaskLayer::Zero(g.size_x, g.size_y);
  const int r = static_cast<int>(std::ceil(radius / g.resolution)) + 1;
  for (const Eigen::Vector2d& p : points) {
    const Eigen::Vector2d q = (p - g.origin) / g.resolution;
    const int cx = static_cast<int>(std::floor(q.x())), cy = static_cast<int>(std::floor(q.y()));
    for (int iy = std::max(0, cy - r); iy <= std::min(g.size_y - 1, cy + r); ++iy)
      for (int ix = std::max(0, cx - r); ix <= std::min(g.size_x - 1, cx + r); ++ix)
        if ((g.cellCenter({ix, iy}) - p).squaredNorm() <= radius * radius) mask(ix, iy) = 1;
  }
  return mask;
}

// A feature of the truth (ledge, pit): the cells inside `box` whose height lies in (lo, hi),
// against the cells within `ring` cells of them at height `base`; heights as the mean over the
// feature minus the mean over its surroundings, in the truth, the raw and the fused map.
FeatureHeight featureHeight(const ElevationMap& truth, const ElevationMap& raw,
                            const ElevationMap& fused, const Eigen::AlignedBox2d& box, double lo,
                            double hi, double base, int ring) {
  FeatureHeight f;
  const GridGeometry& g = truth.geometry();
  const int nx = truth.sizeX(), ny = truth.sizeY();
  MaskLayer in = MaskLayer::Zero(nx, ny);
  for (int iy = 0; iy < ny; ++iy)
    for (int ix = 0; ix < nx; ++ix)
      in(ix, iy) =
          box.contains(g.cellCenter({ix, iy})) && truth.at(ix, iy) > lo && truth.at(ix, iy) < hi;
  double t_in = 0.0, r_in = 0.0, f_in = 0.0, t_out = 0.0, r_out = 0.0, f_out = 0.0;
  long n_in = 0, n_out = 0;
  double max_in = -std::numeric_limits<double>::infinity();
  for (int iy = 0; iy < ny; ++iy)
    for (int ix = 0; ix < nx; ++ix) {
      bool near = false;
      for (int y = std::max(0, iy - ring); y <= std::min(ny - 1, iy + ring) && !near; ++y)
        for (int x = std::max(0, ix - ring); x <= std::min(nx - 1, ix + ring) && !near; ++x)
          near = in(x, y);
      if (!near) continue;
      if (in(ix, iy)) ++f.cells;
      if (!raw.isKnown(ix, iy) || !fused.isKnown(ix, iy)) continue;
      if (in(ix, iy)) {
        t_in += truth.at(ix, iy);
        r_in += raw.at(ix, iy);
        f_in += fused.at(ix, iy);
        max_in = std::max(max_in, static_cast<double>(fused.at(ix, iy)));
        ++n_in;
      } else if (std::abs(truth.at(ix, iy) - base) < 1e-4) {
        t_out += truth.at(ix, iy);
        r_out += raw.at(ix, iy);
        f_out += fused.at(ix, iy);
        ++n_out;
      }
    }
  f.cells_known = n_in;
  if (n_in == 0 || n_out == 0) return f;
  f.truth_m = t_in / n_in - t_out / n_out;
  f.raw_m = r_in / n_in - r_out / n_out;
  f.fused_m = f_in / n_in - f_out / n_out;
  f.max_fused_m = max_in - f_out / n_out;
  return f;
}

// Compares a fused map with the truth and adds the statistics to `r`.
void evaluate(const MapCase& mc, const FusedElevationMap& fused, const ElevationMap& raw,
              const MaskLayer& near, const MaskLayer& corridor, ConfigResult& r) {
  const ElevationMap& truth = mc.scenario.map;
  const TerrainLayers layers = analyzeTerrain(fused.map, mc.analysis);
  for (int iy = 0; iy < truth.sizeY(); ++iy)
    for (int ix = 0; ix < truth.sizeX(); ++ix) {
      if (!truth.isKnown(ix, iy)) continue;
      const bool known = fused.map.isKnown(ix, iy);
      if (corridor(ix, iy)) {
        ++r.corridor_cells;
        r.corridor_known += known;
      }
      if (!known) continue;
      const double e = static_cast<double>(fused.map.at(ix, iy)) - truth.at(ix, iy);
      if (fused.source(ix, iy) == static_cast<std::uint8_t>(CellSource::kFilled)) {
        r.filled.add(e);
      } else {
        const bool inside = std::abs(e) <= 2.0 * std::sqrt(fused.map.variance()(ix, iy));
        ++r.sigma_known;
        r.sigma_inside += inside;
        const double e_raw = static_cast<double>(raw.at(ix, iy)) - truth.at(ix, iy);
        r.sigma_raw_inside += std::abs(e_raw) <= 2.0 * std::sqrt(raw.variance()(ix, iy));
        if (mc.edge(ix, iy)) {
          r.edge.add(e);
        } else {
          r.flat.add(e);
          if (near(ix, iy)) {
            r.flat_near.add(e);
            ++r.sigma_near_known;
            r.sigma_near_inside += inside;
          }
        }
      }
      // The untraversable mask where both maps decide it (Sock's score is defined).
      if (std::isfinite(layers.traversability(ix, iy)) &&
          std::isfinite(mc.truth_layers.traversability(ix, iy))) {
        ++r.mask_cells;
        const bool map_blocked = layers.traversable(ix, iy) == 0;
        const bool truth_blocked = mc.truth_layers.traversable(ix, iy) == 0;
        r.true_pos += map_blocked && truth_blocked;
        r.false_pos += map_blocked && !truth_blocked;
        r.false_neg += !map_blocked && truth_blocked;
      }
    }
}

// Every noise model with exact and with drifting odometry; on sim_world also active stereo with
// drifting odometry and no visibility clearing, which separates clearing from misregistration
// in what flattens the ledge.
std::vector<ConfigResult> configsFor(const std::string& map) {
  std::vector<ConfigResult> configs;
  for (const DepthNoiseKind noise : kNoiseKinds)
    for (const bool drifting : {false, true}) {
      ConfigResult r;
      r.map = map;
      r.noise = noise;
      r.drifting = drifting;
      configs.push_back(r);
    }
  if (map == "sim_world") {
    ConfigResult r;
    r.map = map;
    r.noise = DepthNoiseKind::kActiveStereo;
    r.drifting = true;
    r.clearing = false;
    configs.push_back(r);
  }
  return configs;
}

std::uint64_t runSeed(std::uint64_t base, const std::string& map, int drive, int stream) {
  std::uint64_t h = 1469598103934665603ULL;  // FNV-1a of the map id
  for (const char c : map) h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ULL;
  return deriveSeed(deriveSeed(base, h), static_cast<std::uint64_t>(drive * 16 + stream));
}

// One drive of one configuration: maps, fuses, evaluates into `r`; returns the picture.
RunPicture runDrive(const MapCase& mc, int drive_index, const MappingQualityOptions& o,
                    const DriveSettings& s, ConfigResult& r) {
  const DepthNoiseKind noise = r.noise;
  using Clock = std::chrono::steady_clock;
  const ElevationMap& truth = mc.scenario.map;
  const DrivePlan& plan = mc.drives[drive_index];
  const double radius = mc.scenario.robot.footprint_radius_m;
  DepthCameraParams cp = DepthCameraParams::paper();
  cp.noise = DepthNoiseModel::preset(noise);
  const DepthCamera camera(cp);
  ElevationMapperParams mp;
  mp.noise = cp.noise;
  mp.visibility_clearing = r.clearing;
  ElevationMapper mapper(truth.geometry(), mp);
  Eigen::Isometry3d mount = Eigen::Isometry3d::Identity();
  mount.translation() = Eigen::Vector3d(0.0, 0.0, s.camera_height_m);
  mount.linear() =
      Eigen::AngleAxisd(s.camera_pitch_rad, Eigen::Vector3d::UnitY()).toRotationMatrix();

  const Path poses = drivePoses(plan, s);
  RandomEngine camera_rng(runSeed(o.seed, mc.id, drive_index, static_cast<int>(noise)));
  OdometrySimulator odometry(r.drifting ? OdometryParams::drifting() : OdometryParams{},
                             basePoseOnTerrain(truth, radius, poses.front()),
                             runSeed(o.seed, mc.id, drive_index, 8));
  std::vector<Eigen::Vector2d> cameras, path_points;
  for (std::size_t k = 0; k < poses.size(); ++k) {
    const Eigen::Isometry3d base = basePoseOnTerrain(truth, radius, poses[k]);
    if (k > 0) odometry.step(base);
    path_points.push_back(poses[k].position());
    if (k % s.steps_per_scan != 0 && k + 1 != poses.size()) continue;
    const Eigen::Isometry3d estimate = odometry.estimate();
    const Eigen::Isometry3d camera_true = base * mount, camera_estimate = estimate * mount;
    const PointCloud cloud = camera.captureInSensorFrame(truth, camera_true, camera_rng);
    const Eigen::Vector2d at = estimate.translation().head<2>();
    const auto t0 = Clock::now();
    mapper.moveTo(at);
    mapper.predictMotion(at, odometry.takeMotionCovariance());
    mapper.fillFootprint(estimate);
    mapper.integrate(cloud, camera_estimate,
                     sensorPoseCovariance(odometry.attitudeCovariance(),
                                          estimate.linear() * mount.translation()));
    r.update_s += std::chrono::duration<double>(Clock::now() - t0).count();
    ++r.scans;
    cameras.push_back(camera_true.translation().head<2>());
  }
  const auto t0 = Clock::now();
  const FusedElevationMap& fused = mapper.fuse();
  r.fuse_s += std::chrono::duration<double>(Clock::now() - t0).count();
  ++r.drives;
  r.final_position_error_m += (odometry.estimate().translation() -
                               basePoseOnTerrain(truth, radius, poses.back()).translation())
                                  .head<2>()
                                  .norm();
  const MaskLayer near = disksAround(truth.geometry(), cameras, s.near_range_m);
  const MaskLayer corridor = disksAround(truth.geometry(), path_points, s.corridor_half_width_m);
  const ElevationMap& raw = mapper.map();
  evaluate(mc, fused, raw, near, corridor, r);
  if (mc.id == "sim_world" && drive_index == 0) {
    // The platform of scenarios/sim_world.yaml (x in [-1.5, 1.5], y in [1, 2], top 0.4 m) with
    // its 1.5 cm ledge and its 2.5 cm pit.
    const Eigen::AlignedBox2d platform(Eigen::Vector2d(-1.5, 1.0), Eigen::Vector2d(1.5, 2.0));
    r.ledge = featureHeight(truth, raw, fused.map, platform, 0.41, 0.42, 0.4, 3);
    r.pit = featureHeight(truth, raw, fused.map, platform, 0.37, 0.38, 0.4, 3);
  }
  return RunPicture{mc.id, fused.map, poses};
}

}  // namespace
}  // namespace mapping_quality

std::vector<std::string> mappingQualityMapIds() {
  std::vector<std::string> ids;
  for (const auto& m : mapping_quality::kMaps) ids.emplace_back(m.id);
  return ids;
}

void MappingQualityOptions::validate() const {
  for (const std::string& id : maps) mapping_quality::findMap(id);
  TERRANAV_REQUIRE(authors_tasks >= 1 && authors_tasks <= 100, "bench mapping", "--tasks",
                   "must be between 1 and 100", toText(authors_tasks));
  TERRANAV_REQUIRE(!output_dir.empty(), "bench mapping", "--output", "must not be empty", "");
}

MappingQualitySummary runMappingQuality(const MappingQualityOptions& options,
                                        std::ostream& progress) {
  using namespace mapping_quality;
  using Clock = std::chrono::steady_clock;
  options.validate();
  const DriveSettings settings;
  const bool have_authors =
      !options.authors_data_dir.empty() && fs::exists(options.authors_data_dir + "/data/map_1.xml");
  std::vector<std::string> ids = options.maps;
  if (ids.empty())
    for (const MapSpec& m : kMaps)
      if (m.authors_index == 0 || have_authors) ids.emplace_back(m.id);
  std::vector<MapCase> maps;
  for (const std::string& id : ids) {
    const MapSpec& spec = findMap(id);
    TERRANAV_REQUIRE(spec.authors_index == 0 || have_authors, "bench mapping", "--authors-data",
                     "map " + id + " needs the authors' folder (with data/map_1.xml)",
                     options.authors_data_dir);
    maps.push_back(loadCase(spec, options, settings));
  }
  std::vector<ConfigResult> results;
  int total = 0;
  for (const MapCase& mc : maps)
    for (const ConfigResult& r : configsFor(mc.id)) {
      results.push_back(r);
      total += static_cast<int>(mc.drives.size());
    }
  progress << "bench mapping: " << total << " drives on " << maps.size() << " map(s)\n"
           << std::flush;
  std::vector<RunPicture> pictures;
  int done = 0;
  const auto start = Clock::now();
  for (ConfigResult& r : results) {
    const MapCase& mc =
        *std::find_if(maps.begin(), maps.end(), [&](const MapCase& m) { return m.id == r.map; });
    for (int d = 0; d < static_cast<int>(mc.drives.size()); ++d) {
      const auto t0 = Clock::now();
      RunPicture picture = runDrive(mc, d, options, settings, r);
      if (d == 0 && r.noise == DepthNoiseKind::kActiveStereo && !r.drifting && r.clearing)
        pictures.push_back(std::move(picture));
      ++done;
      std::ostringstream line;
      line << std::fixed << std::setprecision(1) << "[" << done << "/" << total << "] " << mc.id
           << " " << mc.drives[d].label << ", " << configLabel(r) << ": flat RMSE within "
           << settings.near_range_m << " m so far " << 1000.0 * r.flat_near.rmse() << " mm, "
           << std::chrono::duration<double>(Clock::now() - t0).count() << " s (total "
           << std::chrono::duration<double>(Clock::now() - start).count() << " s)\n";
      progress << line.str() << std::flush;
    }
  }
  MappingQualitySummary summary;
  summary.runs = done;
  summary.markdown = writeReport(options, settings, maps, results, pictures);
  summary.table_path = options.output_dir + "/mapping_quality.md";
  progress << "bench mapping: wrote " << summary.table_path << "\n";
  return summary;
}

}  // namespace terranav
