#pragma once
// What the terrain analysis' algorithm files share (not installed).

#include <limits>
#include <vector>

#include "terranav/terrain/terrain_analysis.hpp"

namespace terranav::analysis_detail {

/// NaN as a layer value: unknown.
constexpr float kNaNf = std::numeric_limits<float>::quiet_NaN();

/// InputError unless the elevation layer has the map geometry's size.
void requireLayerMatchesGeometry(const ElevationMap& map, const char* source);

/// The footprint disk's half-widths in cells, capped at the map's larger size.
std::vector<int> mapDiskHalfWidths(const ElevationMap& map, const TerrainAnalysisParams& params);

}  // namespace terranav::analysis_detail
