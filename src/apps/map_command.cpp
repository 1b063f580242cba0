// terranav map: elevation mapping in simulation. A robot drives the straight line of a task (or
// --start/--goal) over the scenario's terrain and takes depth scans at evenly spaced poses with a
// simulated RGB-D camera; the scans are fused into an elevation map, which is compared with the
// ground truth, printed, and written as a map file, a figure and a Markdown summary.

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "cli_common.hpp"
#include "commands.hpp"
#include "terranav/core/atomic_file.hpp"
#include "terranav/core/error.hpp"
#include "terranav/mapping/depth_camera.hpp"
#include "terranav/mapping/elevation_mapper.hpp"
#include "terranav/mapping/point_cloud_io.hpp"
#include "terranav/viz/map_figure.hpp"

namespace terranav::apps {
namespace {

struct MapCommandOptions {
  std::string input;
  std::string authors_data;
  std::string start, goal;
  int task_id = -1;
  int scans = 12;
  double camera_height_m = 0.5;
  double camera_pitch_rad = 0.45;
  double motion_sigma_m = 0.002;
  std::uint64_t seed = 1;
  std::string output;
  std::string png;
  std::string summary;
  std::string clouds_dir;
  std::string mapper_params;
};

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

void runMap(const MapCommandOptions& o) {
  const char* cmd = "map";
  TERRANAV_REQUIRE(o.scans >= 1 && o.scans <= 10000, cmd, "--scans", "must be between 1 and 10000",
                   toText(o.scans));
  TERRANAV_REQUIRE(std::isfinite(o.camera_height_m) && o.camera_height_m > 0.0, cmd,
                   "--camera-height", "must be positive", toText(o.camera_height_m));
  TERRANAV_REQUIRE(std::isfinite(o.camera_pitch_rad) && std::abs(o.camera_pitch_rad) < M_PI / 2,
                   cmd, "--camera-pitch", "must be in (-pi/2, pi/2)", toText(o.camera_pitch_rad));
  TERRANAV_REQUIRE(std::isfinite(o.motion_sigma_m) && o.motion_sigma_m >= 0.0, cmd,
                   "--motion-sigma", "must be zero or positive", toText(o.motion_sigma_m));
  const Scenario scenario = loadInput(o.input, o.authors_data);
  const ElevationMap& truth = scenario.map;

  Pose2 start, goal;
  bool yaw_given = false;
  int task_id = -1;
  if (!o.start.empty() || !o.goal.empty()) {
    TERRANAV_REQUIRE(o.task_id < 0, cmd, "--task", "give either --task or --start/--goal",
                     toText(o.task_id));
    TERRANAV_REQUIRE(!o.start.empty() && !o.goal.empty(), cmd, "--start/--goal", "both are needed",
                     o.start + " " + o.goal);
    start = parsePose(o.start, cmd, "--start", yaw_given);
    goal = parsePose(o.goal, cmd, "--goal", yaw_given);
  } else {
    TERRANAV_REQUIRE(!scenario.tasks.empty(), o.input, "--task",
                     "the input has no tasks; give --start and --goal", "");
    const NavTask& task =
        o.task_id >= 0 ? findTask(scenario, o.input, o.task_id) : scenario.tasks.front();
    start = task.start;
    goal = task.goal;
    task_id = task.id;
  }
  const Eigen::Vector2d a = start.position(), b = goal.position();
  for (const auto& [name, p] : {std::pair{"--start", a}, std::pair{"--goal", b}})
    TERRANAV_REQUIRE(truth.heightAt(p).has_value(), o.input, name,
                     "is off the map or over unknown cells", toText(p.x()) + "," + toText(p.y()));
  const double yaw = (b - a).squaredNorm() > 0 ? std::atan2(b.y() - a.y(), b.x() - a.x()) : 0.0;

  const DepthCamera camera;
  ElevationMapper mapper(truth.geometry(), o.mapper_params.empty()
                                               ? ElevationMapperParams{}
                                               : loadElevationMapperParams(o.mapper_params));
  RandomEngine rng(o.seed);
  Path scan_poses;
  std::cout << displayName(scenario, o.input) << ": " << o.scans << " scans from (" << a.x() << ", "
            << a.y() << ") to (" << b.x() << ", " << b.y() << ")\n";
  for (int k = 0; k < o.scans; ++k) {
    const double s = o.scans == 1 ? 0.0 : static_cast<double>(k) / (o.scans - 1);
    const Eigen::Vector2d xy = a + s * (b - a);
    const auto ground = truth.heightAt(xy);
    TERRANAV_REQUIRE(ground.has_value(), o.input, "scan pose",
                     "the line from start to goal crosses unknown cells",
                     toText(xy.x()) + "," + toText(xy.y()));
    const Eigen::Isometry3d pose = DepthCamera::mountedPose(
        {xy.x(), xy.y(), *ground + o.camera_height_m}, yaw, o.camera_pitch_rad);
    if (k > 0) mapper.addMotionVariance(o.motion_sigma_m * o.motion_sigma_m);
    const PointCloud cloud = camera.capture(truth, pose, rng);
    if (!o.clouds_dir.empty() && cloud.size() > 0) {  // an empty cloud file is bad input
      std::ostringstream name;
      name << o.clouds_dir << "/scan_" << std::setw(3) << std::setfill('0') << k + 1 << ".pcd";
      savePointCloud(cloud, name.str());
    }
    const IntegrationSummary summary = mapper.integrate(cloud);
    std::cout << "scan " << k + 1 << "/" << o.scans << ": " << summary.toString() << "\n";
    scan_poses.push_back({xy.x(), xy.y(), yaw});
  }

  const ElevationMap& fused = mapper.map();
  const MapError err = compare(fused, truth);
  const double known_pct = 100.0 * static_cast<double>(fused.knownCount()) /
                           static_cast<double>(fused.geometry().cellCount());
  std::ostringstream result;
  result << std::fixed << std::setprecision(1) << "known cells " << fused.knownCount() << " ("
         << known_pct << " % of the map); height error against the ground truth: median "
         << mm(err.median_m) << ", 95th percentile " << mm(err.p95_m) << ", RMS " << mm(err.rms_m)
         << ", max " << mm(err.max_m) << "; mean estimated sigma " << mm(err.mean_sigma_m);
  std::cout << result.str() << "\n";

  if (!o.output.empty()) {
    saveElevationMap(fused, o.output);
    std::cout << "wrote " << o.output << "\n";
  }
  if (!o.png.empty()) {
    viz::LayerFigureSpec spec;
    spec.title = displayName(scenario, o.input) + ": elevation mapped from " +
                 std::to_string(o.scans) + " depth scans";
    spec.colour_bar_label = "elevation [m]";
    if (const auto range = truth.heightRange())
      spec.range = viz::ValueRange{range->first, range->second};
    viz::Figure figure = viz::elevationFigure(fused, spec);
    viz::LineStyle line;
    line.colour = {0.85, 0.1, 0.1, 1.0};
    line.width_px = 2.0;
    figure.drawPath(scan_poses, line);
    figure.addLegendEntry("robot's line, scans at its poses", line);
    viz::MarkerStyle marker = viz::startMarkerStyle();
    marker.radius_px = 3.0;
    for (const Pose2& p : scan_poses) figure.drawMarker(p.position(), marker);
    figure.writePng(o.png);
    std::cout << "wrote " << o.png << "\n";
  }
  if (!o.summary.empty()) {
    // The canonical command line of this run, for the summary's header.
    std::vector<std::string> args = {"terranav", "map", o.input};
    if (task_id >= 0)
      args.insert(args.end(), {"--task", std::to_string(task_id)});
    else
      args.insert(args.end(), {"--start", o.start, "--goal", o.goal});
    args.insert(args.end(),
                {"--scans", std::to_string(o.scans), "--camera-height", toText(o.camera_height_m),
                 "--camera-pitch", toText(o.camera_pitch_rad), "--motion-sigma",
                 toText(o.motion_sigma_m), "--seed", std::to_string(o.seed)});
    if (!o.mapper_params.empty()) args.insert(args.end(), {"--mapper-params", o.mapper_params});
    const RunInfo info = commandRunInfo(args, sourceDirDefault());
    std::ostringstream md;
    md << "# Elevation mapping: " << displayName(scenario, o.input) << "\n\n"
       << info.markdown() << "- scans: " << o.scans << " along (" << a.x() << ", " << a.y()
       << ") -> (" << b.x() << ", " << b.y() << "), camera " << o.camera_height_m
       << " m above the ground, pitched " << o.camera_pitch_rad
       << " rad down; motion sigma per scan " << o.motion_sigma_m << " m; seed " << o.seed << "\n\n"
       << "| known cells | % of the map | median error | 95th percentile | RMS error | max error "
          "| mean estimated sigma |\n|---|---|---|---|---|---|---|\n"
       << "| " << fused.knownCount() << " | " << std::fixed << std::setprecision(1) << known_pct
       << " | " << mm(err.median_m) << " | " << mm(err.p95_m) << " | " << mm(err.rms_m) << " | "
       << mm(err.max_m) << " | " << mm(err.mean_sigma_m) << " |\n\n"
       << "Errors are |fused - true| over the cells both maps know. The largest sit in front of "
          "walls: depth noise along a ray that grazes a wall moves some of its points into the "
          "cell before it, which then keeps the highest of them (mixed pixels, as with a real "
          "depth camera).\n";
    writeFileAtomically(o.summary, md.str());
    std::cout << "wrote " << o.summary << "\n";
  }
}

}  // namespace

void addMapCommand(CLI::App& app) {
  auto o = std::make_shared<MapCommandOptions>();
  CLI::App* cmd = app.add_subcommand(
      "map",
      "Map the terrain from simulated depth scans along a task's line and compare it "
      "with the ground truth");
  addInputArgument(*cmd, o->input);
  addAuthorsDataOption(*cmd, o->authors_data);
  cmd->add_option("--task", o->task_id, "Drive this task's line (default: the first task)");
  cmd->add_option("--start", o->start, "Start x,y instead of a task");
  cmd->add_option("--goal", o->goal, "Goal x,y instead of a task");
  cmd->add_option("--scans", o->scans, "Depth scans, evenly spaced from start to goal")
      ->capture_default_str();
  cmd->add_option("--camera-height", o->camera_height_m, "Camera height above the ground, m")
      ->capture_default_str();
  cmd->add_option("--camera-pitch", o->camera_pitch_rad, "Camera pitch, rad (positive: down)")
      ->capture_default_str();
  cmd->add_option("--motion-sigma", o->motion_sigma_m,
                  "Odometry height drift between scans (sigma), m")
      ->capture_default_str();
  cmd->add_option("--seed", o->seed, "Seed of the sensor noise")->capture_default_str();
  cmd->add_option("--output,-o", o->output, "Write the fused map (.asc, .png + .yaml or .xml)");
  cmd->add_option("--png", o->png, "Render the fused map into this PNG");
  cmd->add_option("--summary", o->summary, "Write a Markdown summary with provenance");
  cmd->add_option(
      "--mapper-params", o->mapper_params,
      "YAML file of mapper parameters (noise, ranges, thresholds; src/mapping/README.md)");
  cmd->add_option(
      "--save-clouds", o->clouds_dir,
      "Write each scan that saw something as DIR/scan_NNN.pcd (for terranav fuse); DIR must exist");
  cmd->callback([o] { runMap(*o); });
}

}  // namespace terranav::apps
