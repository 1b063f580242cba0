#pragma once
// MovingAI grid benchmark files (Sturtevant 2012, movingai.com/benchmarks): a `.map` (header
// "type octile", "height H", "width W", "map", then H rows of W characters; '.', 'G', 'S' are
// passable, '@', 'O', 'T', 'W' are not) and a `.scen` ("version 1", then one line per problem:
// bucket, map, width, height, start x, start y, goal x, goal y, optimal octile length).
// MovingAI's x is the column and y the row from the top; here cell (x, y) becomes grid cell
// (ix, iy) = (x, H - 1 - y), so y points up as in the map frame, with 1 m cells from (0, 0).

#include <string>
#include <vector>

#include <Eigen/Core>

#include "terranav/core/grid_geometry.hpp"
#include "terranav/terrain/elevation_map.hpp"
#include "terranav/terrain/terrain_analysis.hpp"

namespace terranav {

/// A MovingAI map as a passability mask over a 1 m grid.
struct MovingAiMap {
  GridGeometry geometry;  ///< origin (0, 0), resolution 1, size width x height
  MaskLayer passable;     ///< 1 = passable
};

/// One MovingAI problem.
struct MovingAiProblem {
  int bucket = 0;
  std::string map;
  int start_x = 0, start_y = 0, goal_x = 0, goal_y = 0;  ///< MovingAI column / row from top
  double optimal_length = 0.0;                           ///< octile length, cells
};

/// Reads a .map file; InputError names the file, line and bad value.
MovingAiMap loadMovingAiMap(const std::string& path);
/// Reads a .scen file; InputError names the file, line and bad value.
std::vector<MovingAiProblem> loadMovingAiScenario(const std::string& path);

/// Map-frame centre of MovingAI cell (x, y).
Eigen::Vector2d movingAiCellCenter(const MovingAiMap& map, int x, int y);

/// The map as binary terrain: passable cells at height 0, blocked cells obstacle_height_m.
ElevationMap movingAiElevation(const MovingAiMap& map, double obstacle_height_m = 1.0);

}  // namespace terranav
