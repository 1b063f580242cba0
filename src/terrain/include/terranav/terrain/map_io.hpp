#pragma once
// Elevation map readers and writers, chosen by file extension:
//   .xml  the reference paper's authors' maps (grid_map indexing, converted at the border; see
//         ../shared/reference/authors-experiments/README.md, "Geometry convention")
//   .asc  ESRI ASCII grid (ncols, nrows, xllcorner|xllcenter, yllcorner|yllcenter, cellsize,
//         NODATA_value; first data row is the northernmost, i.e. largest y)
//   .png  16-bit greyscale heightmap with a YAML sidecar (<name>.yaml: resolution, origin,
//         min_height, max_height); grey 0 = min_height, 65535 = max_height; image row 0 = max y
// Every reader throws InputError naming the file, the line or key and the bad value.

#include <string>
#include <vector>

#include "terranav/core/pose.hpp"
#include "terranav/terrain/elevation_map.hpp"

namespace terranav {

/// Reads a map; the format is chosen by extension (.xml, .asc, .png).
ElevationMap loadElevationMap(const std::string& path);
/// Writes a map; the format is chosen by extension (.asc, .png with sidecar .yaml).
void saveElevationMap(const ElevationMap& map, const std::string& path);

ElevationMap loadAuthorsXmlMap(const std::string& path);
ElevationMap loadAsciiGrid(const std::string& path);
void saveAsciiGrid(const ElevationMap& map, const std::string& path);
/// Writes any float layer with the map's geometry as .asc (NaN -> NODATA).
void saveAsciiGridLayer(const Eigen::MatrixXf& layer, const GridGeometry& geometry,
                        const std::string& path);
ElevationMap loadPngHeightmap(const std::string& path);
void savePngHeightmap(const ElevationMap& map, const std::string& path);

/// A navigation task: start and goal poses.
struct NavTask {
  int id = 0;
  Pose2 start;
  Pose2 goal;
};

/// Reads the authors' task file (tasks_map_N.xml): <task id><start pos_x pos_y q_z q_w/><goal/>.
std::vector<NavTask> loadAuthorsTasks(const std::string& path);

}  // namespace terranav
