#include <algorithm>
#include <cmath>
#include <limits>

#include "terranav/costs/terrain_cost_model.hpp"
#include "terranav/planners/global/grid/cost_grid.hpp"
#include "terranav/robot/pose_validity.hpp"

namespace terranav {

CostGrid terrainCostGrid(const PoseValidity& validity, const TerrainCostModel& costs) {
  const GridGeometry& geometry = validity.map().geometry();
  CostGrid grid;
  grid.geometry = geometry;
  grid.free = validity.allYawsMask();
  grid.cost_per_m.resize(geometry.size_x, geometry.size_y);
  const double base = TerrainCostModel::minCostPerMetre();
  double least_free = std::numeric_limits<double>::infinity();
  for (int iy = 0; iy < geometry.size_y; ++iy)
    for (int ix = 0; ix < geometry.size_x; ++ix) {
      const Eigen::Vector2d c = geometry.cellCenter({ix, iy});
      const StateCost s = costs.stateCost(c.x(), c.y());
      if (s.collision) grid.free(ix, iy) = 0;
      // Per metre: 1 for the length plus the weighted terrain terms (paper, Path Following).
      grid.cost_per_m(ix, iy) = static_cast<float>(base + s.cost);
      if (grid.free(ix, iy))
        least_free = std::min(least_free, static_cast<double>(grid.cost_per_m(ix, iy)));
    }
  grid.c_min = std::isfinite(least_free) ? least_free : base;
  grid.validate("terrain cost grid");
  return grid;
}

}  // namespace terranav
