#include "terranav/costs/terrain_cost_model.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "terranav/core/error.hpp"

namespace terranav {

TerrainCostModel::TerrainCostModel(const ElevationMap& map, const TerrainLayers& layers,
                                   const CostParams& params)
    : map_(map), layers_(layers), params_(params) {
  params_.validate();
  const GridGeometry& g = map.geometry();
  const auto matches = [&](const auto& layer) {
    return layer.rows() == g.size_x && layer.cols() == g.size_y;
  };
  TERRANAV_REQUIRE(matches(layers.slope_rad) && matches(layers.roughness_m) &&
                       matches(layers.distance_to_untraversable_m),
                   "terrain cost model", "layers", "analysis layers do not match the map size",
                   toText(layers.slope_rad.rows()) + "x" + toText(layers.slope_rad.cols()));
  origin_x_ = static_cast<float>(g.origin.x());
  origin_y_ = static_cast<float>(g.origin.y());
  inv_resolution_ = static_cast<float>(1.0 / g.resolution);
  size_x_f_ = static_cast<float>(g.size_x);
  size_y_f_ = static_cast<float>(g.size_y);
  size_x_ = g.size_x;
  off_map_index_ = static_cast<std::int32_t>(g.cellCount());
  table_.resize(static_cast<std::size_t>(g.cellCount()) + 1);
  for (int iy = 0; iy < g.size_y; ++iy) {
    for (int ix = 0; ix < g.size_x; ++ix) {
      const TerrainState s =
          fromValues(layers.slope_rad(ix, iy), layers.roughness_m(ix, iy),
                     layers.distance_to_untraversable_m(ix, iy), map.isKnown(ix, iy));
      // Unknown values enter the table as 0 with the collision flag set, so sums stay finite.
      table_[static_cast<std::size_t>(ix + size_x_ * iy)] =
          Cell{std::isfinite(s.slope_rad) ? s.slope_rad : 0.0f,
               std::isfinite(s.roughness_m) ? s.roughness_m : 0.0f, s.st_value,
               s.collision ? 1.0f : 0.0f};
    }
  }
  table_.back() = Cell{0.0f, 0.0f, 1.0f, 1.0f};
}

float TerrainCostModel::slopeTraversabilityValue(float clearance_m) const {
  // Inversely proportional to the clearance d, shifted so it is 1 at d = r and 0 at d = R:
  // s(d) = (r/d - r/R) / (1 - r/R).
  const float r = static_cast<float>(params_.footprint_radius_m);
  const float big_r = static_cast<float>(params_.inflation_radius_m);
  if (!(clearance_m < big_r)) return 0.0f;
  if (clearance_m <= r) return 1.0f;
  return (r / clearance_m - r / big_r) / (1.0f - r / big_r);
}

TerrainState TerrainCostModel::fromValues(float slope, float rough, float clearance,
                                          bool known) const {
  TerrainState s;
  s.slope_rad = slope;
  s.roughness_m = rough;
  s.clearance_m = clearance;
  s.st_value = slopeTraversabilityValue(clearance);
  switch (params_.method) {
    case TerrainMethod::kNone:
      s.known = known;
      s.collision = !known;
      break;
    case TerrainMethod::kSlopeTraversability:
      s.known = known && !std::isnan(clearance);
      s.collision = !s.known || clearance < params_.footprint_radius_m;
      break;
    case TerrainMethod::kSlopeRoughness:
      s.known = known && std::isfinite(slope) && std::isfinite(rough);
      s.collision = !s.known || slope > params_.slope_crit_rad ||
                    rough > params_.roughness_crit_m ||
                    (params_.require_clearance && !(clearance >= params_.footprint_radius_m));
      break;
  }
  return s;
}

TerrainState TerrainCostModel::stateAt(double x, double y) const {
  return stateAt(x, y, params_.evaluation);
}

TerrainState TerrainCostModel::stateAt(double x, double y, TerrainEvaluation mode) const {
  const std::optional<CellIndex> cell = map_.geometry().cellAt({x, y});
  if (!cell) {
    TerrainState off;
    off.st_value = 1.0f;
    off.collision = true;
    off.slope_rad = off.roughness_m = std::numeric_limits<float>::quiet_NaN();
    return off;
  }
  const bool known = map_.isKnown(cell->ix, cell->iy);
  if (mode == TerrainEvaluation::kPrecomputed) {
    return fromValues(layers_.slope_rad(cell->ix, cell->iy),
                      layers_.roughness_m(cell->ix, cell->iy),
                      layers_.distance_to_untraversable_m(cell->ix, cell->iy), known);
  }
  // Reference mode: the paper's literal per-point formulas at the exact position.
  float slope = std::numeric_limits<float>::quiet_NaN(), rough = slope;
  if (params_.method != TerrainMethod::kSlopeTraversability) {
    const PlaneFit fit = referencePlaneFit(map_, {x, y}, params_.footprint_radius_m,
                                           layers_.params.unknown_is_traversable);
    if (fit.valid) {
      slope = static_cast<float>(fit.slope_rad);
      rough = static_cast<float>(fit.roughness_m);
    }
  }
  float clearance = layers_.distance_to_untraversable_m(cell->ix, cell->iy);
  if (params_.method != TerrainMethod::kSlopeRoughness || params_.require_clearance)
    clearance = static_cast<float>(
        referenceDistanceToBlocked(layers_.traversable, map_.geometry(), {x, y}));
  return fromValues(slope, rough, clearance, known);
}

StateCost TerrainCostModel::stateCost(double x, double y) const {
  const TerrainState s = stateAt(x, y);
  StateCost c;
  c.collision = s.collision;
  switch (params_.method) {
    case TerrainMethod::kNone:
      break;
    case TerrainMethod::kSlopeTraversability:
      c.cost = params_.slope_traversability.apply(s.st_value);
      break;
    case TerrainMethod::kSlopeRoughness:
      c.cost = params_.slope.apply(std::isfinite(s.slope_rad) ? s.slope_rad : 0.0) +
               params_.roughness.apply(std::isfinite(s.roughness_m) ? s.roughness_m : 0.0);
      break;
  }
  return c;
}

double TerrainCostModel::segmentCost(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const {
  const double length = (b - a).norm();
  const double step = 0.5 * map_.resolution();
  const int n = std::max(1, static_cast<int>(std::ceil(length / step)));
  // Trapezoidal rule over n + 1 samples of (1 + state cost).
  double sum = 0.0;
  for (int i = 0; i <= n; ++i) {
    const Eigen::Vector2d p = a + (b - a) * (static_cast<double>(i) / n);
    const StateCost c = stateCost(p.x(), p.y());
    if (c.collision) return std::numeric_limits<double>::infinity();
    const double weight = (i == 0 || i == n) ? 0.5 : 1.0;
    sum += weight * (1.0 + c.cost);
  }
  return sum * length / n;
}

}  // namespace terranav
