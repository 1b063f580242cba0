// The optional footprint-disk maxima of the terrain analysis: the neighbour step layer and the
// height standard deviation layer equal their literal per-cell versions on rough maps with
// holes and on disks larger than the map, and give the closed-form values on a ledge, a tilted
// plane and a single uncertain cell.

#include <cmath>
#include <functional>
#include <iterator>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include "terranav/core/random.hpp"
#include "terranav/terrain/terrain_analysis.hpp"
#include "test_support.hpp"

namespace terranav {
namespace {

constexpr float kNaNf = std::numeric_limits<float>::quiet_NaN();

// nx x ny cells of 5 cm from (-0.4, 0.9).
ElevationMap cellMap(int nx, int ny, const std::function<double(double, double)>& f) {
  return makeMap(nx, ny, 0.05, {-0.4, 0.9}, f);
}

// Hills and 5 cm of noise, every 61st cell unknown, variances in [0, 0.01) m^2.
ElevationMap roughMapWithHoles(int nx, int ny, std::uint64_t seed) {
  RandomEngine rng(seed);
  ElevationMap map = cellMap(nx, ny, [&](double x, double y) {
    return 0.3 * std::sin(1.3 * x) * std::cos(0.7 * y) + 0.05 * rng.uniform();
  });
  for (long i = 0; i < map.elevation().size(); ++i) {
    map.variance().data()[i] = static_cast<float>(0.01 * rng.uniform());
    if (i % 61 == 5) map.elevation().data()[i] = kNaNf;
  }
  return map;
}

TerrainAnalysisParams withRadius(double radius_m) {
  TerrainAnalysisParams p;
  p.footprint_radius_m = radius_m;
  return p;
}

// Expects layer(ix, iy) == reference at the cell centre (both NaN counts as equal) on every
// `stride`-th cell.
void expectEqualsReference(const ElevationMap& map, const Eigen::MatrixXf& layer, double radius,
                           int stride,
                           double (*reference)(const ElevationMap&, const Eigen::Vector2d&,
                                               double)) {
  ASSERT_EQ(layer.rows(), map.sizeX());
  ASSERT_EQ(layer.cols(), map.sizeY());
  long i = 0;
  for (int iy = 0; iy < map.sizeY(); ++iy)
    for (int ix = 0; ix < map.sizeX(); ++ix, ++i) {
      if (i % stride != 0) continue;
      const float ref =
          static_cast<float>(reference(map, map.geometry().cellCenter({ix, iy}), radius));
      if (std::isnan(ref))
        ASSERT_TRUE(std::isnan(layer(ix, iy))) << "r " << radius << " at " << ix << "," << iy;
      else
        ASSERT_EQ(layer(ix, iy), ref) << "r " << radius << " at " << ix << "," << iy;
    }
}

// Same size and the same value or NaN in every cell.
bool sameLayer(const Eigen::MatrixXf& a, const Eigen::MatrixXf& b) {
  if (a.rows() != b.rows() || a.cols() != b.cols()) return false;
  for (Eigen::Index i = 0; i < a.size(); ++i)
    if (!(a.data()[i] == b.data()[i] || (std::isnan(a.data()[i]) && std::isnan(b.data()[i]))))
      return false;
  return true;
}

struct Case {
  int nx, ny;
  double radius;
  int stride;
};

// Small and large disks, maps one cell wide, and disks larger than the map. The last case's
// tables of 2r + 1 rows would exceed the filter's ring budget for the four pair directions, so
// the neighbour step takes the row-by-row path there (the deviation layer, one input, does so
// in the extra case of its test).
const Case kCases[] = {{23, 17, 0.3, 1},    {23, 17, 0.17, 1},  {23, 17, 0.06, 1},
                       {1, 30, 0.2, 1},     {30, 1, 0.2, 1},    {41, 29, 1e6, 1},
                       {70, 65, 0.9, 3},    {300, 61, 1.5, 17}, {37, 26, 0.04, 1},
                       {240, 240, 1e6, 577}};

TEST(DiskMaxFilters, NeighbourStepEqualsTheLiteralPairSearch) {
  std::uint64_t seed = 1;
  for (const Case& c : kCases) {
    const ElevationMap map = roughMapWithHoles(c.nx, c.ny, ++seed);
    Eigen::MatrixXf step;
    computeNeighbourStepLayer(map, withRadius(c.radius), step);
    expectEqualsReference(map, step, c.radius, c.stride, &referenceNeighbourStep);
  }
  // A disk of one cell holds no pair.
  Eigen::MatrixXf step;
  computeNeighbourStepLayer(roughMapWithHoles(9, 9, 3), withRadius(0.04), step);
  EXPECT_TRUE(step.array().isNaN().all());
}

TEST(DiskMaxFilters, HeightStdEqualsTheLiteralDiskMaximum) {
  std::uint64_t seed = 100;
  std::vector<Case> cases(std::begin(kCases), std::end(kCases));
  cases.push_back({380, 380, 1e6, 1447});
  for (const Case& c : cases) {
    const ElevationMap map = roughMapWithHoles(c.nx, c.ny, ++seed);
    Eigen::MatrixXf sd;
    computeHeightStdLayer(map, withRadius(c.radius), sd);
    expectEqualsReference(map, sd, c.radius, c.stride, &referenceMaxHeightStd);
  }
}

TEST(DiskMaxFilters, NeighbourStepOnALedgeIsTheLedgeHeightWhereTheDiskHoldsBothSides) {
  const float h = 0.07f;
  // Ledge between ix = 19 and 20; the disk has a radius of 6 cells.
  ElevationMap map = cellMap(40, 30, [](double, double) { return 0.0; });
  for (int iy = 0; iy < 30; ++iy)
    for (int ix = 20; ix < 40; ++ix) map.at(ix, iy) = h;
  Eigen::MatrixXf step;
  computeNeighbourStepLayer(map, withRadius(0.3), step);
  for (int iy : {0, 14, 29})
    for (int ix = 0; ix < 40; ++ix) {
      const bool both_sides = ix >= 20 - 6 && ix <= 19 + 6;
      EXPECT_EQ(step(ix, iy), both_sides ? h : 0.0f) << ix << "," << iy;
    }
}

TEST(DiskMaxFilters, NeighbourStepOnATiltedPlaneIsTheDiagonalRise) {
  // z = a x + b y: the largest pair difference is the diagonal's, res (|a| + |b|).
  const double a = 0.12, b = -0.05;
  const ElevationMap map = cellMap(30, 25, [&](double x, double y) { return a * x + b * y; });
  Eigen::MatrixXf step;
  computeNeighbourStepLayer(map, withRadius(0.3), step);
  for (int iy = 0; iy < 25; ++iy)
    for (int ix = 0; ix < 30; ++ix)
      ASSERT_NEAR(step(ix, iy), 0.05 * (std::abs(a) + std::abs(b)), 1e-6) << ix << "," << iy;
}

TEST(DiskMaxFilters, HeightStdIsTheRootOfTheLargestVarianceInTheDisk) {
  ElevationMap map = cellMap(30, 30, [](double, double) { return 0.0; });
  map.variance()(10, 10) = 0.04f;  // 0.2 m
  Eigen::MatrixXf sd;
  computeHeightStdLayer(map, withRadius(0.3), sd);
  for (int iy = 0; iy < 30; ++iy)
    for (int ix = 0; ix < 30; ++ix) {
      const bool reaches = std::hypot(ix - 10, iy - 10) <= 6.0;
      ASSERT_EQ(sd(ix, iy), reaches ? 0.2f : 0.0f) << ix << "," << iy;
    }
  // An unknown cell's variance does not count; a known cell without a valid variance is +inf.
  map.at(10, 10) = kNaNf;
  map.variance()(20, 20) = kNaNf;
  computeHeightStdLayer(map, withRadius(0.3), sd);
  EXPECT_EQ(sd(10, 10), 0.0f);
  EXPECT_TRUE(std::isinf(sd(20, 22)));
  // No known cell in the disk: NaN.
  ElevationMap unknown(map.geometry());
  computeHeightStdLayer(unknown, withRadius(0.3), sd);
  EXPECT_TRUE(sd.array().isNaN().all());
}

TEST(DiskMaxFilters, AnalyzeTerrainComputesTheOptionalLayersOnRequestOnly) {
  const ElevationMap map = roughMapWithHoles(25, 20, 7);
  TerrainAnalysisParams p = withRadius(0.3);
  TerrainLayers layers = analyzeTerrain(map, p);
  EXPECT_EQ(layers.max_neighbour_step_m.size(), 0);
  EXPECT_EQ(layers.max_height_std_m.size(), 0);
  p.neighbour_step_layer = p.height_std_layer = true;
  analyzeTerrain(map, p, layers);
  Eigen::MatrixXf step, sd;
  computeNeighbourStepLayer(map, p, step);
  computeHeightStdLayer(map, p, sd);
  EXPECT_TRUE(sameLayer(layers.max_neighbour_step_m, step));
  EXPECT_TRUE(sameLayer(layers.max_height_std_m, sd));
  // Reused without the request: emptied, not left from the earlier map.
  p.neighbour_step_layer = p.height_std_layer = false;
  analyzeTerrain(map, p, layers);
  EXPECT_EQ(layers.max_neighbour_step_m.size(), 0);
  EXPECT_EQ(layers.max_height_std_m.size(), 0);
}

}  // namespace
}  // namespace terranav
