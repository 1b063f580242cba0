#include "terranav/terrain/terrain_analysis.hpp"

#include <algorithm>
#include <cmath>

#include "terrain_analysis_internal.hpp"
#include "terranav/core/checked.hpp"
#include "terranav/core/error.hpp"

// The analysis' parameters and the orchestration of its layers; each algorithm has its file:
// plane_fit.cpp, sock_traversability.cpp, distance_transform.cpp, step_height.cpp, the optional
// neighbour step and height deviation layers in disk_max_filters.cpp, and the per-cell reference
// versions in terrain_reference.cpp.

namespace terranav {

namespace analysis_detail {

void requireLayerMatchesGeometry(const ElevationMap& map, const char* source) {
  map.geometry().validate(source);
  TERRANAV_REQUIRE(map.elevation().rows() == map.sizeX() && map.elevation().cols() == map.sizeY(),
                   source, "elevation", "layer size differs from the map geometry",
                   toText(map.elevation().rows()) + "x" + toText(map.elevation().cols()));
}

std::vector<int> mapDiskHalfWidths(const ElevationMap& map, const TerrainAnalysisParams& params) {
  return diskHalfWidths(params.radiusCells(map.resolution()), std::max(map.sizeX(), map.sizeY()));
}

}  // namespace analysis_detail

void TerrainAnalysisParams::validate(const char* source) const {
  TERRANAV_REQUIRE(std::isfinite(footprint_radius_m) && footprint_radius_m > 0.0, source,
                   "footprint_radius_m", "must be a positive number of metres",
                   toText(footprint_radius_m));
  TERRANAV_REQUIRE(std::isfinite(sock_delta_m) && sock_delta_m > 0.0 && sock_delta_m <= kMaxExtentM,
                   source, "sock_delta_m",
                   "must be a positive number of metres up to " + toText(kMaxExtentM),
                   toText(sock_delta_m));
  TERRANAV_REQUIRE(std::isfinite(sock_lambda) && sock_lambda > 0.0, source, "sock_lambda",
                   "must be a positive finite number", toText(sock_lambda));
  TERRANAV_REQUIRE(std::isfinite(sock_alpha) && sock_alpha >= 0.0 && sock_alpha <= 1.0, source,
                   "sock_alpha", "must lie in [0, 1]", toText(sock_alpha));
}

int TerrainAnalysisParams::sockDeltaCells(double resolution) const {
  // Rounded and clamped in double: no map is 2^28 cells wide, and the cast cannot overflow.
  return clampedIndex(std::round(sock_delta_m / resolution), 1, 1 << 28);
}

void analyzeTerrain(const ElevationMap& map, const TerrainAnalysisParams& params,
                    TerrainLayers& layers) {
  params.validate();
  analysis_detail::requireLayerMatchesGeometry(map, "terrain analysis");
  layers.geometry = map.geometry();
  layers.params = params;
  computePlaneFitLayers(map, params, layers.slope_rad, layers.roughness_m);
  computeSockLayers(map, params, layers.sock_score, layers.traversability, layers.traversable);
  distanceToBlocked(layers.traversable, map.resolution(), layers.distance_to_untraversable_m);
  computeStepHeightLayer(map, params, layers.step_height_m);
  // Optional layers: computed on request, else emptied (a reused TerrainLayers must not keep
  // the layer of an earlier map).
  if (params.neighbour_step_layer)
    computeNeighbourStepLayer(map, params, layers.max_neighbour_step_m);
  else
    layers.max_neighbour_step_m.resize(0, 0);
  if (params.height_std_layer)
    computeHeightStdLayer(map, params, layers.max_height_std_m);
  else
    layers.max_height_std_m.resize(0, 0);
  TerrainLayers::KnownOnly& k = layers.known_only;
  if (params.known_only_layers && !params.unknown_is_traversable) {
    TerrainAnalysisParams lenient = params;
    lenient.unknown_is_traversable = true;
    computePlaneFitLayers(map, lenient, k.slope_rad, k.roughness_m);
    // Sock's undecided cells (S NaN) are exactly those the lenient mask frees.
    k.traversable = layers.traversable;
    for (Eigen::Index i = 0; i < k.traversable.size(); ++i)
      if (std::isnan(layers.sock_score.data()[i])) k.traversable.data()[i] = 1;
    distanceToBlocked(k.traversable, map.resolution(), k.distance_to_untraversable_m);
  } else {
    k.slope_rad.resize(0, 0);
    k.roughness_m.resize(0, 0);
    k.traversable.resize(0, 0);
    k.distance_to_untraversable_m.resize(0, 0);
  }
}

TerrainLayers analyzeTerrain(const ElevationMap& map, const TerrainAnalysisParams& params) {
  TerrainLayers layers;
  analyzeTerrain(map, params, layers);
  return layers;
}

}  // namespace terranav
