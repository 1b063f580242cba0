#pragma once
// Fixtures of the Bullet tests: the paper's robot read from its preset file, and planes.

#include <string>

#include "terranav/robot/robot_params.hpp"
#include "terranav/terrain/elevation_map.hpp"

namespace terranav::test {

/// scenarios/robots/sim_robot.yaml, the paper's simulated robot.
inline RobotParams simRobot() {
  return loadRobotParams(std::string(TERRANAV_SOURCE_DIR) + "/scenarios/robots/sim_robot.yaml");
}

/// Square map of `cells` x `cells` at `resolution` centred on the origin, height
/// base + gx x + gy y at the cell centres.
inline ElevationMap planeMap(double gx, double gy, double base = 0.0, int cells = 60,
                             double resolution = 0.05) {
  GridGeometry g;
  g.resolution = resolution;
  g.size_x = g.size_y = cells;
  g.origin = Eigen::Vector2d::Constant(-0.5 * cells * resolution);
  ElevationMap map(g);
  for (int iy = 0; iy < g.size_y; ++iy)
    for (int ix = 0; ix < g.size_x; ++ix) {
      const Eigen::Vector2d c = g.cellCenter({ix, iy});
      map.at(ix, iy) = static_cast<float>(base + gx * c.x() + gy * c.y());
    }
  return map;
}

}  // namespace terranav::test
