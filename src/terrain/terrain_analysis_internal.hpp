#pragma once
// What the terrain analysis' algorithm files share (not installed).

#include <functional>
#include <limits>
#include <vector>

#include "terranav/terrain/terrain_analysis.hpp"

namespace terranav::analysis_detail {

/// NaN as a layer value: unknown.
constexpr float kNaNf = std::numeric_limits<float>::quiet_NaN();
/// The identities of max and min filters (no value yet).
constexpr float kLowest = -std::numeric_limits<float>::infinity();
constexpr float kHighest = std::numeric_limits<float>::infinity();

/// InputError unless the elevation layer has the map geometry's size.
void requireLayerMatchesGeometry(const ElevationMap& map, const char* source);

/// The footprint disk's half-widths in cells, capped at the map's larger size.
std::vector<int> mapDiskHalfWidths(const ElevationMap& map, const TerrainAnalysisParams& params);

/// One input of rowIntervalMax: fill(iy, row) writes the input's values of map row iy into
/// row[0 .. nx) (-inf = no value); in disk row dy (index dy + r, dy in [-r, r]) it contributes
/// its cells at x-offsets [lo, hi] (none when lo > hi).
struct IntervalInput {
  std::function<void(int, float*)> fill;
  std::vector<int> lo, hi;
};

/// out(ix, iy) = max over the inputs, dy and dx in [lo, hi] of input(ix + dx, iy + dy), cells off
/// the map left out; -inf where nothing contributes. Each input row is filled once, then a
/// sparse table of it (O(log r) levels) answers each interval with two reads.
void rowIntervalMax(const std::vector<IntervalInput>& inputs, int nx, int ny, Eigen::MatrixXf& out);

}  // namespace terranav::analysis_detail
