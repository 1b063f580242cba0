#include "terranav/experiments/mapping_run.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <ostream>
#include <sstream>
#include <vector>

#include "terranav/core/atomic_file.hpp"
#include "terranav/core/error.hpp"
#include "terranav/core/random.hpp"
#include "terranav/core/statistics.hpp"
#include "terranav/core/text_io.hpp"
#include "terranav/experiments/input.hpp"
#include "terranav/mapping/depth_camera.hpp"
#include "terranav/mapping/elevation_mapper.hpp"
#include "terranav/mapping/point_cloud_io.hpp"
#include "terranav/mapping/trajectory_io.hpp"
#include "terranav/viz/map_figure.hpp"

namespace terranav {
namespace {

// How well the fused map matches the ground truth over the cells both know.
struct MapError {
  double rms_m = std::nan("");
  double median_m = std::nan("");
  double p95_m = std::nan("");
  double max_m = std::nan("");
  double mean_sigma_m = std::nan("");
};

MapError compare(const ElevationMap& fused, const ElevationMap& truth) {
  std::vector<double> errors;
  double sum2 = 0.0, sum_sigma = 0.0;
  for (int iy = 0; iy < fused.sizeY(); ++iy)
    for (int ix = 0; ix < fused.sizeX(); ++ix) {
      if (!fused.isKnown(ix, iy) || !truth.isKnown(ix, iy)) continue;
      const double e = std::abs(static_cast<double>(fused.at(ix, iy)) - truth.at(ix, iy));
      errors.push_back(e);
      sum2 += e * e;
      sum_sigma += std::sqrt(static_cast<double>(fused.variance()(ix, iy)));
    }
  MapError m;
  if (errors.empty()) return m;
  std::sort(errors.begin(), errors.end());
  const double n = static_cast<double>(errors.size());
  m.rms_m = std::sqrt(sum2 / n);
  m.median_m = nearestRank(errors, 0.5);
  m.p95_m = nearestRank(errors, 0.95);
  m.max_m = errors.back();
  m.mean_sigma_m = sum_sigma / n;
  return m;
}

std::string mm(double metres) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(1) << 1000.0 * metres << " mm";
  return s.str();
}

/// The line driven and what the fused map came to.
struct MappingOutcome {
  std::string name;  ///< display name of the input
  Eigen::Vector2d a, b;
  Path scan_poses;
  MapError error;
  double known_pct = 0;
};

// The line's start and goal: the given ones, else the task's (the first task by default).
void resolveLine(const MappingRunOptions& o, const Scenario& scenario, Pose2& start, Pose2& goal) {
  if (o.line_given) {
    TERRANAV_REQUIRE(o.task_id < 0, "map", "--task", "give either --task or --start/--goal",
                     toText(o.task_id));
    start = o.start;
    goal = o.goal;
    return;
  }
  TERRANAV_REQUIRE(!scenario.tasks.empty(), o.input, "--task",
                   "the input has no tasks; give --start and --goal", "");
  const NavTask& task =
      o.task_id >= 0 ? findTask(scenario, o.input, o.task_id) : scenario.tasks.front();
  start = task.start;
  goal = task.goal;
}

// The camera on the robot: h above the ground point, pitched down, as the text that
// `fuse --sensor-to-robot` reads (so both build the transform from the same numbers).
std::string mountText(const MappingRunOptions& o) {
  return "0,0," + io::doubleText(o.camera_height_m) + ",0," + io::doubleText(o.camera_pitch_rad) +
         ",0";
}

// The robot at xy on the ground, heading yaw, as the TUM line stores it (the numbers fuse
// reads back exactly), and that line's pose.
StampedPose robotPose(double t, const Eigen::Vector2d& xy, double ground, double yaw) {
  const Eigen::Quaterniond q(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
  const double v[7] = {xy.x(), xy.y(), ground, q.x(), q.y(), q.z(), q.w()};
  return {t, poseFromTum(v)};
}

// What --save-clouds writes: DIR/scan_NNN.pcd in the camera frame (binary, F 8, stamped
// NNN s) and DIR/trajectory.txt (TUM, the robot's poses), with the fuse command that rebuilds
// this run's map from them in its header.
struct SavedRun {
  std::vector<StampedPose> poses;
  AtomicFileSet files;
};

std::string refuseCommand(const MappingRunOptions& o, const GridGeometry& g) {
  const Eigen::Vector2d hi = g.maxCorner();
  std::string cmd = "terranav fuse --poses " + o.clouds_dir + "/trajectory.txt --sensor-to-robot " +
                    mountText(o) + " --extent " + io::doubleText(g.origin.x()) + "," +
                    io::doubleText(g.origin.y()) + "," + io::doubleText(hi.x()) + "," +
                    io::doubleText(hi.y()) + " --resolution " + io::doubleText(g.resolution) +
                    " --motion-sigma " + io::doubleText(o.motion_sigma_m);
  if (!o.mapper_params.empty()) cmd += " --mapper-params " + o.mapper_params;
  return cmd + " " + o.clouds_dir + "/scan_*.pcd -o fused.asc";
}

// Scans along the line from a to b into the mapper; returns the scan poses. Each scan is taken
// as a real camera delivers it, in its own frame, and placed by the robot's pose and the
// camera's mounting (the same numbers and arithmetic as fuse --poses, so re-fusing the saved
// run gives this map bit for bit).
Path scanLine(const MappingRunOptions& o, const ElevationMap& truth, const Eigen::Vector2d& a,
              const Eigen::Vector2d& b, ElevationMapper& mapper, std::ostream& out) {
  const double yaw = (b - a).squaredNorm() > 0 ? std::atan2(b.y() - a.y(), b.x() - a.x()) : 0.0;
  const DepthCamera camera;
  const Eigen::Isometry3d mount = parseRigidTransform(mountText(o), "map", "camera mount");
  RandomEngine rng(o.seed);
  Path scan_poses;
  SavedRun saved;
  for (int k = 0; k < o.scans; ++k) {
    const double s = o.scans == 1 ? 0.0 : static_cast<double>(k) / (o.scans - 1);
    const Eigen::Vector2d xy = a + s * (b - a);
    const auto ground = truth.heightAt(xy);
    TERRANAV_REQUIRE(ground.has_value(), o.input, "scan pose",
                     "the line from start to goal crosses unknown cells",
                     toText(xy.x()) + "," + toText(xy.y()));
    const StampedPose robot = robotPose(k + 1, xy, *ground, yaw);
    const Eigen::Isometry3d camera_in_map = robot.pose * mount;
    if (k > 0) mapper.addMotionVariance(o.motion_sigma_m * o.motion_sigma_m);
    const PointCloud seen = camera.capture(truth, camera_in_map, rng);
    // The camera's own frame (double), then placed as fuse --poses places it.
    const Eigen::Matrix3Xd in_camera = camera_in_map.inverse() * seen.points.cast<double>();
    PointCloud cloud;
    cloud.points.resize(3, in_camera.cols());
    for (Eigen::Index i = 0; i < in_camera.cols(); ++i)
      cloud.points.col(i) = toMapFrame(camera_in_map, in_camera.col(i));
    cloud.origin = camera_in_map.translation();
    if (!o.clouds_dir.empty() && cloud.size() > 0) {  // an empty cloud file is bad input
      std::ostringstream name;
      name << o.clouds_dir << "/scan_" << std::setw(3) << std::setfill('0') << k + 1 << ".pcd";
      PointCloudSaveOptions save;
      save.binary = true;
      save.double_precision = true;
      save.timestamp = robot.t;
      saved.files.add(name.str(),
                      encodePointCloud(in_camera, Eigen::Vector3d::Zero(), name.str(), save));
    }
    saved.poses.push_back(robot);
    const IntegrationSummary summary = mapper.integrate(cloud);
    out << "scan " << k + 1 << "/" << o.scans << ": " << summary.toString() << "\n";
    scan_poses.push_back({xy.x(), xy.y(), yaw});
  }
  if (!o.clouds_dir.empty()) {
    const std::string trajectory = o.clouds_dir + "/trajectory.txt";
    const std::string command = refuseCommand(o, truth.geometry());
    saved.files.add(
        trajectory,
        encodeTumTrajectory(
            saved.poses,
            {"robot poses of terranav map (TUM: timestamp tx ty tz qx qy qz qw); scan_NNN.pcd "
             "was taken at t = NNN s, in the camera frame (x forward, z up)",
             "sensor to robot (x,y,z,roll,pitch,yaw): " + mountText(o),
             "the same map again: " + command}));
    saved.files.commit();
    out << "wrote " << saved.poses.size() << " poses to " << trajectory
        << " and the scans beside it; the same map again: " << command << "\n";
  }
  return scan_poses;
}

void writeFigure(const MappingRunOptions& o, const MappingOutcome& m, const ElevationMap& fused,
                 const ElevationMap& truth) {
  viz::Figure figure = viz::elevationFigure(
      fused,
      viz::elevationSpec(
          m.name + ": elevation mapped from " + std::to_string(o.scans) + " depth scans", truth));
  viz::LineStyle line;
  line.colour = {0.85, 0.1, 0.1, 1.0};
  line.width_px = 2.0;
  figure.drawPath(m.scan_poses, line);
  figure.addLegendEntry("robot's line, scans at its poses", line);
  viz::MarkerStyle marker = viz::startMarkerStyle();
  marker.radius_px = 3.0;
  for (const Pose2& p : m.scan_poses) figure.drawMarker(p.position(), marker);
  figure.writePng(o.png);
}

std::string summaryMarkdown(const MappingRunOptions& o, const MappingOutcome& m,
                            const ElevationMap& fused) {
  const MapError& err = m.error;
  std::ostringstream md;
  md << "# Elevation mapping: " << m.name << "\n\n"
     << o.run_info.markdown() << "- scans: " << o.scans << " along (" << m.a.x() << ", " << m.a.y()
     << ") -> (" << m.b.x() << ", " << m.b.y() << "), camera " << o.camera_height_m
     << " m above the ground, pitched " << o.camera_pitch_rad << " rad down; motion sigma per scan "
     << o.motion_sigma_m << " m; seed " << o.seed << "\n\n"
     << "| known cells | % of the map | median error | 95th percentile | RMS error | max error "
        "| mean estimated sigma |\n|---|---|---|---|---|---|---|\n"
     << "| " << fused.knownCount() << " | " << std::fixed << std::setprecision(1) << m.known_pct
     << " | " << mm(err.median_m) << " | " << mm(err.p95_m) << " | " << mm(err.rms_m) << " | "
     << mm(err.max_m) << " | " << mm(err.mean_sigma_m) << " |\n\n"
     << "Errors are |fused - true| over the cells both maps know. The largest sit in front of "
        "walls: depth noise along a ray that grazes a wall moves some of its points into the "
        "cell before it, which then keeps the highest of them (mixed pixels, as with a real "
        "depth camera).\n";
  return md.str();
}

}  // namespace

void MappingRunOptions::validate() const {
  const char* cmd = "map";
  TERRANAV_REQUIRE(scans >= 1 && scans <= 10000, cmd, "--scans", "must be between 1 and 10000",
                   toText(scans));
  // The help promises an existing folder; the cloud writer would otherwise create it.
  std::error_code ec;
  TERRANAV_REQUIRE(clouds_dir.empty() || std::filesystem::is_directory(clouds_dir, ec), cmd,
                   "--save-clouds", "must be an existing folder", clouds_dir);
  TERRANAV_REQUIRE(std::isfinite(camera_height_m) && camera_height_m > 0.0, cmd, "--camera-height",
                   "must be positive", toText(camera_height_m));
  TERRANAV_REQUIRE(std::isfinite(camera_pitch_rad) && std::abs(camera_pitch_rad) < M_PI / 2, cmd,
                   "--camera-pitch", "must be in (-pi/2, pi/2)", toText(camera_pitch_rad));
  TERRANAV_REQUIRE(std::isfinite(motion_sigma_m) && motion_sigma_m >= 0.0, cmd, "--motion-sigma",
                   "must be zero or positive", toText(motion_sigma_m));
}

void runMapping(const MappingRunOptions& o, std::ostream& out) {
  o.validate();
  if (!o.png.empty()) viz::requirePngPath(o.png, "map", "--png");
  const Scenario scenario = loadInput(o.input, o.authors_data);
  const ElevationMap& truth = scenario.map;
  Pose2 start, goal;
  resolveLine(o, scenario, start, goal);
  MappingOutcome m;
  m.name = displayName(scenario, o.input);
  m.a = start.position();
  m.b = goal.position();
  for (const auto& [name, p] : {std::pair{"--start", m.a}, std::pair{"--goal", m.b}})
    TERRANAV_REQUIRE(truth.heightAt(p).has_value(), o.input, name,
                     "is off the map or over unknown cells", toText(p.x()) + "," + toText(p.y()));
  ElevationMapper mapper(truth.geometry(), o.mapper_params.empty()
                                               ? ElevationMapperParams{}
                                               : loadElevationMapperParams(o.mapper_params));
  out << m.name << ": " << o.scans << " scans from (" << m.a.x() << ", " << m.a.y() << ") to ("
      << m.b.x() << ", " << m.b.y() << ")\n";
  m.scan_poses = scanLine(o, truth, m.a, m.b, mapper, out);
  const ElevationMap& fused = mapper.map();
  m.error = compare(fused, truth);
  m.known_pct = 100.0 * static_cast<double>(fused.knownCount()) /
                static_cast<double>(fused.geometry().cellCount());
  std::ostringstream result;
  result << std::fixed << std::setprecision(1) << "known cells " << fused.knownCount() << " ("
         << m.known_pct << " % of the map); height error against the ground truth: median "
         << mm(m.error.median_m) << ", 95th percentile " << mm(m.error.p95_m) << ", RMS "
         << mm(m.error.rms_m) << ", max " << mm(m.error.max_m) << "; mean estimated sigma "
         << mm(m.error.mean_sigma_m);
  out << result.str() << "\n";
  if (!o.output.empty()) {
    ElevationMap written = fused;  // in the truth's frame: its CRS too (GeoTIFF output)
    written.setGeoreference(truth.georeference());
    saveElevationMap(written, o.output);
    out << "wrote " << o.output << "\n";
  }
  if (!o.png.empty()) {
    writeFigure(o, m, fused, truth);
    out << "wrote " << o.png << "\n";
  }
  if (!o.summary.empty()) {
    writeFileAtomically(o.summary, summaryMarkdown(o, m, fused));
    out << "wrote " << o.summary << "\n";
  }
}

}  // namespace terranav
