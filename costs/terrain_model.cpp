#include "terranav/costs/terrain_model.hpp"

#include <iomanip>
#include <sstream>

#include "terranav/costs/terrain_cost_model.hpp"

namespace terranav {

TerrainSetup TerrainSetup::resolved() const {
  TerrainSetup s = *this;
  s.robot.validate(robot.origin());
  s.analysis.footprint_radius_m = robot.footprint_radius_m;
  s.costs.footprint_radius_m = robot.footprint_radius_m;
  s.costs.slope_crit_rad = robot.max_slope_rad;
  s.costs.roughness_crit_m = robot.max_roughness_m;
  s.costs.half_track_m = 0.5 * robot.track_width_m;
  s.costs.half_wheel_base_m = 0.5 * robot.wheel_base_m;
  s.costs.com_height_m = robot.com_height_m;
  // The optional analysis layers that the active terms read.
  const unsigned needs = terrainNeeds(s.costs);
  s.analysis.neighbour_step_layer |= (needs & kNeedsNeighbourStep) != 0;
  s.analysis.height_std_layer |= (needs & kNeedsHeightStd) != 0;
  s.analysis.known_only_layers |= (needs & kNeedsKnownOnly) != 0;
  s.analysis.validate("terrain analysis");
  s.validity.validate("validity");
  return s;
}

std::string TerrainSetup::describeRobot() const {
  std::ostringstream o;
  o << robot.name << " (" << robot.origin() << "; footprint radius " << robot.footprint_radius_m
    << " m; overrides: " << describeOverrides(overrides) << ")";
  return o.str();
}

TerrainModel::TerrainModel(ElevationMap map, const TerrainSetup& setup) : setup_(setup.resolved()) {
  map_ = std::make_unique<ElevationMap>(std::move(map));
  layers_ = std::make_unique<TerrainLayers>(analyzeTerrain(*map_, setup_.analysis));
  validity_ = std::make_unique<PoseValidity>(*map_, *layers_, setup_.robot, setup_.validity);
  costs_ = std::make_unique<TerrainCostModel>(*map_, *layers_, setup_.costs);
}

TerrainModel::~TerrainModel() = default;

}  // namespace terranav
