#include "terranav/planners/global/terrain_planning.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "terranav/core/error.hpp"
#include "terranav/costs/terrain_cost_model.hpp"

namespace terranav {

TerrainPlanningContext::TerrainPlanningContext(ElevationMap elevation, const TerrainSetup& setup)
    : model_(std::move(elevation), setup) {
  search_grid_ = terrainCostGrid(validity(), costModel());
  eval_grid_ = search_grid_;
  eval_grid_.free = validity().baseMask();
  for (int iy = 0; iy < map().sizeY(); ++iy)
    for (int ix = 0; ix < map().sizeX(); ++ix) {
      const Eigen::Vector2d c = map().geometry().cellCenter({ix, iy});
      if (costModel().stateCost(c.x(), c.y()).collision) eval_grid_.free(ix, iy) = 0;
    }
}

TerrainPlanningContext::TerrainPlanningContext(ElevationMap elevation, const TerrainSetup& setup,
                                               const MaskLayer& unseen, double unseen_cost_per_m)
    : TerrainPlanningContext(std::move(elevation), setup) {
  TERRANAV_REQUIRE(std::isfinite(unseen_cost_per_m) && unseen_cost_per_m >= 0.0, "planning",
                   "unseen_cost_per_m", "must be finite and >= 0", toText(unseen_cost_per_m));
  TERRANAV_REQUIRE(unseen.rows() == map().sizeX() && unseen.cols() == map().sizeY(), "planning",
                   "unseen", "must match the map's size",
                   toText(unseen.rows()) + " x " + toText(unseen.cols()));
  const float extra = static_cast<float>(unseen_cost_per_m);
  // The known cells are the unseen mask's zeros, which the distance transform runs to.
  const Eigen::MatrixXf to_known = distanceToBlocked(unseen, map().resolution());
  guessed_ = (to_known.array() > static_cast<float>(model_.robot().footprint_radius_m))
                 .cast<std::uint8_t>();
  const float flat = static_cast<float>(TerrainCostModel::minCostPerMetre());
  for (CostGrid* grid : {&search_grid_, &eval_grid_})
    for (int iy = 0; iy < map().sizeY(); ++iy)
      for (int ix = 0; ix < map().sizeX(); ++ix) {
        if (!unseen(ix, iy)) continue;
        if (guessed_(ix, iy)) {
          grid->free(ix, iy) = 1;
          grid->cost_per_m(ix, iy) = flat;
        }
        grid->cost_per_m(ix, iy) += extra;
      }
}

bool TerrainPlanningContext::onGuessedGround(const Eigen::Vector2d& p) const {
  if (guessed_.size() == 0) return false;
  const std::optional<CellIndex> cell = map().geometry().cellAt(p);
  return cell && guessed_(cell->ix, cell->iy);
}

bool TerrainPlanningContext::isValid(const Pose2& pose) const {
  return onGuessedGround(pose.position()) || validity().isValid(pose);
}

TerrainPlanningContext::~TerrainPlanningContext() = default;

PathMetrics TerrainPlanningContext::evaluate(const Path& path) const {
  PathMetrics m;
  m.min_clearance_m = std::numeric_limits<double>::infinity();
  if (path.empty()) return m;
  std::vector<Eigen::Vector2d> points;
  for (const Pose2& p : path) points.push_back(p.position());
  m.cost = polylineCost(eval_grid_, points);
  m.valid = std::isfinite(m.cost);
  const double step = 0.25 * map().resolution();
  const auto sample = [&](const Pose2& q) {
    const PoseFault f = onGuessedGround(q.position()) ? PoseFault::kNone : validity().check(q);
    if (f != PoseFault::kNone && m.first_fault == PoseFault::kNone) m.first_fault = f;
    m.min_clearance_m = std::min(m.min_clearance_m, validity().clearance(q.position()));
    const double s = validity().slope(q.position());
    if (std::isfinite(s)) m.max_slope_rad = std::max(m.max_slope_rad, s);
  };
  sample(path.front());
  for (size_t i = 1; i < path.size(); ++i) {
    const Pose2& a = path[i - 1];
    const Pose2& b = path[i];
    const double len = distance(a, b);
    m.length_m += len;
    const int n = std::max(1, static_cast<int>(std::ceil(len / step)));
    const double dyaw = wrapAngle(b.yaw - a.yaw);
    for (int k = 1; k <= n; ++k) {
      const double t = static_cast<double>(k) / n;
      sample({a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), wrapAngle(a.yaw + t * dyaw)});
    }
  }
  if (m.first_fault != PoseFault::kNone) m.valid = false;
  return m;
}

Path polylineToPath(const std::vector<Eigen::Vector2d>& points, double final_yaw) {
  Path path;
  for (size_t i = 0; i < points.size(); ++i) {
    double yaw = 0.0;
    if (i + 1 < points.size()) {
      const Eigen::Vector2d d = points[i + 1] - points[i];
      yaw = std::atan2(d.y(), d.x());
    } else if (std::isfinite(final_yaw)) {
      yaw = final_yaw;
    } else if (!path.empty()) {
      yaw = path.back().yaw;
    }
    path.push_back({points[i].x(), points[i].y(), yaw});
  }
  return path;
}

}  // namespace terranav
