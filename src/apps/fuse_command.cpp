// terranav fuse: builds an elevation map from point cloud files (.xyz or ASCII .pcd, map frame)
// with ElevationMapper, over the clouds' bounding box at the given resolution.

#include <cmath>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cli_common.hpp"
#include "commands.hpp"
#include "terranav/core/error.hpp"
#include "terranav/mapping/elevation_mapper.hpp"
#include "terranav/mapping/point_cloud_io.hpp"
#include "terranav/terrain/map_io.hpp"
#include "terranav/viz/map_figure.hpp"

namespace terranav::apps {
namespace {

struct FuseCommandOptions {
  std::vector<std::string> clouds;
  std::string output;
  std::string png;
  std::string sensor;
  double resolution_m = 0.05;
  std::string mapper_params;
  double max_range_m = -1.0;  ///< negative: from the parameters
  long max_points = 50'000'000;
};

/// Larger maps are refused: at 8 bytes a cell this is 800 MB.
constexpr long kMaxCells = 100'000'000;

// Cells covering every finite point of the clouds, aligned to multiples of the resolution.
GridGeometry boundingGeometry(const std::vector<PointCloud>& clouds, double resolution) {
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector2d hi = -lo;
  for (const PointCloud& c : clouds)
    for (long i = 0; i < c.size(); ++i) {
      const Eigen::Vector3d p = c.points.col(i).cast<double>();
      if (!p.allFinite()) continue;
      lo = lo.cwiseMin(p.head<2>());
      hi = hi.cwiseMax(p.head<2>());
    }
  TERRANAV_REQUIRE(lo.allFinite(), "fuse", "CLOUD", "no cloud holds a finite point", "");
  GridGeometry g;
  g.resolution = resolution;
  g.origin = (lo / resolution).array().floor().matrix() * resolution;
  const Eigen::Vector2d cells = ((hi - g.origin) / resolution).array().floor() + 1.0;
  TERRANAV_REQUIRE(cells.x() * cells.y() <= static_cast<double>(kMaxCells), "fuse", "--resolution",
                   "the clouds span " + toText(cells.x()) + " x " + toText(cells.y()) +
                       " cells, more than " + toText(kMaxCells) + "; use coarser cells",
                   toText(resolution));
  g.size_x = static_cast<int>(cells.x());
  g.size_y = static_cast<int>(cells.y());
  return g;
}

void runFuse(const FuseCommandOptions& o) {
  TERRANAV_REQUIRE(std::isfinite(o.resolution_m) && o.resolution_m > 0.0, "fuse", "--resolution",
                   "must be positive", toText(o.resolution_m));
  TERRANAV_REQUIRE(o.max_points > 0, "fuse", "--max-points", "must be positive",
                   toText(o.max_points));
  std::optional<Eigen::Vector3d> sensor;
  if (!o.sensor.empty()) {
    const std::vector<double> v =
        parseNumberList(o.sensor, "fuse", "--sensor", {3}, "expected x,y,z in metres");
    sensor = Eigen::Vector3d(v[0], v[1], v[2]);
  }
  std::vector<PointCloud> clouds;
  for (const std::string& path : o.clouds) {
    clouds.push_back(loadPointCloud(path, o.max_points));
    TERRANAV_REQUIRE(sensor || pointCloudFormatHasOrigin(path), path, "--sensor",
                     "this format carries no sensor position; give --sensor x,y,z", "");
    if (sensor) clouds.back().origin = *sensor;
  }
  ElevationMapperParams params;
  if (!o.mapper_params.empty()) params = loadElevationMapperParams(o.mapper_params);
  if (o.max_range_m >= 0.0) {
    params.max_range_m = o.max_range_m;
    params.validate("--max-range");
  }
  ElevationMapper mapper(boundingGeometry(clouds, o.resolution_m), params);
  const GridGeometry& g = mapper.map().geometry();
  std::cout << "map " << g.size_x << " x " << g.size_y << " cells at " << g.resolution
            << " m from (" << g.origin.x() << ", " << g.origin.y() << ")\n";
  for (std::size_t i = 0; i < clouds.size(); ++i)
    std::cout << o.clouds[i] << ": " << mapper.integrate(clouds[i]).toString() << "\n";
  std::cout << "known cells " << mapper.map().knownCount() << " of " << g.cellCount() << "\n";
  saveElevationMap(mapper.map(), o.output);
  std::cout << "wrote " << o.output << "\n";
  if (!o.png.empty()) {
    viz::LayerFigureSpec spec;
    spec.title = "elevation fused from " + std::to_string(clouds.size()) + " point clouds";
    spec.colour_bar_label = "elevation [m]";
    viz::elevationFigure(mapper.map(), spec).writePng(o.png);
    std::cout << "wrote " << o.png << "\n";
  }
}

}  // namespace

void addFuseCommand(CLI::App& app) {
  auto o = std::make_shared<FuseCommandOptions>();
  CLI::App* cmd = app.add_subcommand(
      "fuse", "Build an elevation map from point cloud files (.xyz or ASCII .pcd, map frame)");
  cmd->add_option("CLOUD", o->clouds, "Point cloud files, fused in this order")->required();
  cmd->add_option("--output,-o", o->output, "Map file to write (.asc, .png + .yaml or .xml)")
      ->required();
  cmd->add_option("--resolution", o->resolution_m, "Cell size, m")->capture_default_str();
  cmd->add_option("--sensor", o->sensor,
                  "Sensor position x,y,z for every cloud (needed for .xyz; overrides a PCD "
                  "VIEWPOINT)");
  cmd->add_option(
      "--mapper-params", o->mapper_params,
      "YAML file of mapper parameters (noise, ranges, thresholds; src/mapping/README.md)");
  cmd->add_option("--max-range", o->max_range_m,
                  "Farthest point kept, m (default: the parameters' max_range_m, 4 m)");
  cmd->add_option("--max-points", o->max_points, "Refuse clouds with more points than this")
      ->capture_default_str();
  cmd->add_option("--png", o->png, "Render the fused map into this PNG");
  cmd->callback([o] { runFuse(*o); });
}

}  // namespace terranav::apps
