#include "terranav/terrain/terrain_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "terranav/core/error.hpp"
#include "terranav/core/random.hpp"
#include "test_support.hpp"

namespace terranav {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Smooth hills plus uniform noise, every cell known.
ElevationMap roughMap(int nx, int ny, double res, std::uint64_t seed) {
  RandomEngine rng(seed);
  return makeMap(nx, ny, res, {-0.73, 1.21}, [&](double x, double y) {
    return 0.2 * x + 0.3 * std::sin(1.3 * x) * std::cos(0.7 * y) + 0.05 * rng.uniform();
  });
}

// A few unknown cells (every 97th), so no disk of radius >= 1 cell is all unknown.
ElevationMap withHoles(ElevationMap map) {
  for (long i = 0; i < map.elevation().size(); i += 97)
    map.elevation().data()[i] = std::numeric_limits<float>::quiet_NaN();
  return map;
}

TerrainAnalysisParams paramsWithRadius(double radius_m) {
  TerrainAnalysisParams p;
  p.footprint_radius_m = radius_m;
  return p;
}

// Distance from a cell centre to the nearest blocked centre, by trying every cell.
double bruteForceDistance(const MaskLayer& mask, double res, int ix, int iy) {
  double best = std::numeric_limits<double>::infinity();
  for (int jy = 0; jy < mask.cols(); ++jy)
    for (int jx = 0; jx < mask.rows(); ++jx)
      if (mask(jx, jy) == 0) best = std::min(best, res * std::hypot(jx - ix, jy - iy));
  return best;
}

TEST(TerrainAnalysis, TiltedPlaneGivesExactSlopeAndZeroRoughnessEverywhere) {
  const double a = 0.3, b = -0.12;
  const auto map =
      makeMap(60, 40, 0.05, {-1.3, 0.7}, [&](double x, double y) { return a * x + b * y + 0.4; });
  const double expected = std::atan(std::hypot(a, b));
  // 1e6 m: every disk is the whole map.
  for (const double radius : {0.3, 0.17, 1e6}) {
    Eigen::MatrixXf slope, rough;
    computePlaneFitLayers(map, paramsWithRadius(radius), slope, rough);
    for (int iy = 0; iy < map.sizeY(); ++iy)
      for (int ix = 0; ix < map.sizeX(); ++ix) {  // border cells (truncated disks) included
        ASSERT_NEAR(slope(ix, iy), expected, 1e-5) << radius << " " << ix << "," << iy;
        ASSERT_NEAR(rough(ix, iy), 0.0, 1e-5) << radius << " " << ix << "," << iy;
      }
  }
}

TEST(TerrainAnalysis, SockSeparatesTheXAndYDifferences) {
  // Slope only 0.3 along x and 0.1 along y: a transposed S_h / S_v gives other values.
  const auto map =
      makeMap(30, 20, 0.05, {0.0, 0.0}, [](double x, double y) { return 0.3 * x + 0.1 * y; });
  for (const double alpha : {1.0, 0.0, 0.25}) {
    TerrainAnalysisParams p;
    p.sock_alpha = alpha;
    Eigen::MatrixXf s, prob;
    MaskLayer free;
    computeSockLayers(map, p, s, prob, free);
    const double expected = alpha * 0.3 + (1.0 - alpha) * 0.1;
    // A plane has the same one-sided differences at the border.
    for (int iy = 0; iy < map.sizeY(); ++iy)
      for (int ix = 0; ix < map.sizeX(); ++ix) {
        ASSERT_NEAR(s(ix, iy), expected, 1e-4) << "alpha " << alpha << " at " << ix << "," << iy;
        ASSERT_NEAR(prob(ix, iy), std::exp(-p.sock_lambda * expected), 1e-4);
      }
  }
}

TEST(TerrainAnalysis, SockUsesDeltaCellsAroundTheCell) {
  // Step of 0.2 m at ix = 10 (x = 0.5 m). With Delta = 3 cells only ix in [7, 12] see it along x.
  const double h = 0.2;
  const auto map =
      makeMap(24, 9, 0.05, {0.0, 0.0}, [&](double x, double) { return x > 0.5 ? h : 0.0; });
  TerrainAnalysisParams p;
  p.sock_delta_m = 0.15;
  ASSERT_EQ(p.sockDeltaCells(0.05), 3);
  p.sock_alpha = 0.5;
  Eigen::MatrixXf s, prob;
  MaskLayer free;
  computeSockLayers(map, p, s, prob, free);
  for (int ix = 0; ix < map.sizeX(); ++ix) {
    const double expected = (ix >= 7 && ix <= 12) ? 0.5 * h / (2 * 3 * 0.05) : 0.0;
    EXPECT_NEAR(s(ix, 4), expected, 1e-5) << ix;
  }
  TerrainAnalysisParams tiny;
  tiny.sock_delta_m = 0.01;
  EXPECT_EQ(tiny.sockDeltaCells(0.05), 1);
}

TEST(TerrainAnalysis, TraversableExactlyWhenScoreBelowLn2OverLambda) {
  TerrainAnalysisParams p;
  p.sock_lambda = 3.0;
  p.sock_alpha = 0.5;
  const double threshold = std::log(2.0) / p.sock_lambda;
  for (const double factor : {1.0 - 1e-3, 1.0 + 1e-3, 0.5, 2.0}) {
    const double target_s = threshold * factor;
    // Slope g along x only: S = alpha g.
    const double g = target_s / p.sock_alpha;
    const auto map = makeMap(16, 12, 0.05, {0.0, 0.0}, [&](double x, double) { return g * x; });
    Eigen::MatrixXf s, prob;
    MaskLayer free;
    computeSockLayers(map, p, s, prob, free);
    for (int iy = 0; iy < map.sizeY(); ++iy)
      for (int ix = 0; ix < map.sizeX(); ++ix) {
        ASSERT_NEAR(s(ix, iy), target_s, 1e-5 * target_s);
        const bool below = factor < 1.0;
        ASSERT_EQ(free(ix, iy), below ? 1 : 0) << "factor " << factor;
        ASSERT_EQ(prob(ix, iy) > 0.5f, below) << "factor " << factor;
      }
  }
}

TEST(TerrainAnalysis, SinusoidRoughnessMatchesTheAnalyticFitResidual) {
  // z = A sin(k x): over a disk of radius r the plane absorbs the constant and linear parts; the
  // quadratic part A k^2 sin(k x0) u^2 / 2 leaves an RMS residual of A k^2 r^2 |sin(k x0)| / 8
  // (std of u^2 over a disk is r^2 / 4). Higher orders are below (k r)^2 / 12 ~ 0.5 % here
  // and the 113-cell disk's std of u^2 differs from the continuous one by 1.2 %: 3 % tolerance.
  const double wavelength = 8.0, r = 0.3;
  const double k = 2.0 * kPi / wavelength;
  double previous_peak = 0.0;
  for (const double amplitude : {0.05, 0.1, 0.2}) {
    const auto map = makeMap(200, 30, 0.05, {0.0, 0.0},
                             [&](double x, double) { return amplitude * std::sin(k * x); });
    Eigen::MatrixXf slope, rough;
    computePlaneFitLayers(map, paramsWithRadius(r), slope, rough);
    const double peak = amplitude * k * k * r * r / 8.0;
    double measured_peak = 0.0;
    int checked = 0;
    for (int ix = 0; ix < map.sizeX(); ++ix) {
      const double x0 = map.geometry().cellCenter({ix, 15}).x();
      measured_peak = std::max(measured_peak, static_cast<double>(rough(ix, 15)));
      if (ix < 6 || ix >= map.sizeX() - 6) continue;  // full disks only
      const double g = amplitude * k * std::cos(k * x0);
      const double expected = peak * std::abs(std::sin(k * x0)) / std::sqrt(1.0 + g * g);
      EXPECT_NEAR(rough(ix, 15), expected, 0.03 * peak) << "A " << amplitude << " ix " << ix;
      if (std::abs(std::sin(k * x0)) > 0.999) {
        EXPECT_NEAR(rough(ix, 15), peak, 0.03 * peak);
        ++checked;
      }
    }
    EXPECT_GT(checked, 0);
    EXPECT_GT(measured_peak, 1.8 * previous_peak) << "roughness must grow with the amplitude";
    previous_peak = measured_peak;
  }
}

TEST(TerrainAnalysis, ConeFlankSlopeIsHeightOverRun) {
  // Truncated cone of the paper's map 1: base diameter 7 m, top 3 m, height 2.5 m.
  const double h = 2.5, r_top = 1.5, r_base = 3.5;
  const auto map = makeMap(200, 200, 0.05, {-5.0, -5.0}, [&](double x, double y) {
    const double rho = std::hypot(x, y);
    return rho <= r_top ? h : (rho >= r_base ? 0.0 : h * (r_base - rho) / (r_base - r_top));
  });
  const double radius = 0.3;
  Eigen::MatrixXf slope, rough;
  computePlaneFitLayers(map, paramsWithRadius(radius), slope, rough);
  const double expected = std::atan(h / (r_base - r_top));
  int checked = 0;
  for (int iy = 0; iy < map.sizeY(); ++iy)
    for (int ix = 0; ix < map.sizeX(); ++ix) {
      const double rho = map.geometry().cellCenter({ix, iy}).norm();
      if (rho < r_top + radius + 0.1 || rho > r_base - radius - 0.1) continue;
      // The iso-lines' curvature changes the fitted gradient by about r^2 / (8 rho^2) < 0.3 %.
      ASSERT_NEAR(slope(ix, iy), expected, 5e-3) << ix << "," << iy;
      ++checked;
    }
  EXPECT_GT(checked, 1000);
  // Flat top and flat ground far from the edges.
  EXPECT_NEAR(slope(100, 100), 0.0, 1e-6);
  EXPECT_NEAR(slope(5, 5), 0.0, 1e-6);
}

TEST(TerrainAnalysis, StepGivesRoughnessAroundTheEdgeAndStepHeight) {
  const double h = 0.12;
  // Edge between ix = 19 and ix = 20 (x = 1.0 m); the disk has a radius of 6 cells.
  const auto map =
      makeMap(40, 30, 0.05, {0.0, 0.0}, [&](double x, double) { return x > 1.0 ? h : 0.0; });
  const TerrainLayers layers = analyzeTerrain(map, paramsWithRadius(0.3));
  for (const int iy : {0, 15, 29}) {
    const auto rough = [&](int ix) { return static_cast<double>(layers.roughness_m(ix, iy)); };
    int argmax = 0;
    for (int ix = 0; ix < map.sizeX(); ++ix) {
      if (rough(ix) > rough(argmax)) argmax = ix;
      const bool straddles = ix >= 20 - 6 && ix <= 19 + 6;
      // Only disks that reach the edge see anything but a flat plane.
      if (straddles)
        EXPECT_GT(rough(ix), 0.004) << ix;
      else
        EXPECT_NEAR(rough(ix), 0.0, 1e-6) << ix;
      EXPECT_NEAR(layers.step_height_m(ix, iy), straddles ? h : 0.0, 1e-6) << ix;
    }
    // The fitted plane tilts into the step, so the RMS residual peaks about r / 2 either side of
    // the edge (a linear fit of a step centred in the disk explains most of it), symmetric.
    const double edge_distance = std::abs(argmax + 0.5 - 20.0);
    EXPECT_GE(edge_distance, 1.5) << argmax;
    EXPECT_LE(edge_distance, 4.5) << argmax;
    EXPECT_GT(rough(argmax), 0.02);
    EXPECT_GT(rough(argmax), rough(19) + 1e-3);
    for (int k = 0; k <= 6; ++k) EXPECT_NEAR(rough(19 - k), rough(20 + k), 1e-6) << k;
  }
}

TEST(TerrainAnalysis, StepHeightEqualsBruteForceOverTheDisk) {
  // 1e6 m on 70x65 cells and 1.5 m (30 cells) on 300x61 take the large-disk path (van Herk /
  // Gil-Werman per disk row);
  // unknown cells are left out of max and min.
  for (const auto& [map, radius] :
       {std::pair{roughMap(23, 17, 0.05, 7), 0.3}, std::pair{roughMap(23, 17, 0.05, 7), 0.17},
        std::pair{roughMap(23, 17, 0.05, 7), 0.04}, std::pair{roughMap(70, 65, 0.05, 8), 1e6},
        std::pair{roughMap(70, 65, 0.05, 8), 0.9},
        std::pair{withHoles(roughMap(70, 65, 0.05, 9)), 1e6},
        std::pair{withHoles(roughMap(70, 65, 0.05, 9)), 0.3},
        std::pair{withHoles(roughMap(300, 61, 0.05, 10)), 1.5}}) {
    Eigen::MatrixXf step;
    computeStepHeightLayer(map, paramsWithRadius(radius), step);
    const double limit = radius * radius * (1.0 + kDiskRadiusSlack);
    for (int iy = 0; iy < map.sizeY(); ++iy)
      for (int ix = 0; ix < map.sizeX(); ++ix) {
        float lo = std::numeric_limits<float>::infinity(), hi = -lo;
        const Eigen::Vector2d c = map.geometry().cellCenter({ix, iy});
        const int reach = static_cast<int>(std::min(radius / map.resolution() + 1.0, 1e4));
        for (int jy = std::max(0, iy - reach); jy < std::min(map.sizeY(), iy + reach + 1); ++jy)
          for (int jx = std::max(0, ix - reach); jx < std::min(map.sizeX(), ix + reach + 1); ++jx)
            if ((map.geometry().cellCenter({jx, jy}) - c).squaredNorm() <= limit) {
              lo = std::min(lo, map.at(jx, jy));
              hi = std::max(hi, map.at(jx, jy));
            }
        ASSERT_FLOAT_EQ(step(ix, iy), hi - lo) << "r " << radius << " at " << ix << "," << iy;
      }
  }
}

TEST(TerrainAnalysis, PrefixSumFitEqualsReferenceOnEveryCell) {
  const auto map = roughMap(41, 29, 0.05, 11);
  for (const double radius : {0.3, 0.17, 0.06, 0.7}) {
    Eigen::MatrixXf slope, rough;
    computePlaneFitLayers(map, paramsWithRadius(radius), slope, rough);
    for (int iy = 0; iy < map.sizeY(); ++iy)
      for (int ix = 0; ix < map.sizeX(); ++ix) {
        const PlaneFit ref = referencePlaneFit(map, map.geometry().cellCenter({ix, iy}), radius);
        ASSERT_TRUE(ref.valid);
        ASSERT_NEAR(slope(ix, iy), ref.slope_rad, 1e-5) << "r " << radius << " " << ix << "," << iy;
        ASSERT_NEAR(rough(ix, iy), ref.roughness_m, 1e-5)
            << "r " << radius << " " << ix << "," << iy;
      }
  }
}

TEST(TerrainAnalysis, ReferenceFitRecoversThePlaneCoefficients) {
  const auto map = makeMap(20, 20, 0.05, {0.0, 0.0},
                           [](double x, double y) { return 0.25 * x - 0.5 * y + 1.0; });
  const Eigen::Vector2d c(0.51, 0.47);
  const PlaneFit fit = referencePlaneFit(map, c, 0.2);
  ASSERT_TRUE(fit.valid);
  EXPECT_NEAR(fit.a, 0.25, 1e-5);
  EXPECT_NEAR(fit.b, -0.5, 1e-5);
  EXPECT_NEAR(fit.c, 0.25 * c.x() - 0.5 * c.y() + 1.0, 1e-5);
  EXPECT_GT(fit.point_count, 40);
  // A disk smaller than one cell holds one point: no plane.
  EXPECT_FALSE(referencePlaneFit(map, map.geometry().cellCenter({5, 5}), 0.01).valid);
}

TEST(TerrainAnalysis, UnknownCellsFollowTheSetting) {
  ElevationMap map = roughMap(37, 26, 0.05, 3);
  map.at(18, 12) = std::numeric_limits<float>::quiet_NaN();
  map.at(0, 0) = std::numeric_limits<float>::quiet_NaN();
  map.at(30, 25) = std::numeric_limits<float>::quiet_NaN();
  for (const bool allow : {false, true}) {
    TerrainAnalysisParams p = paramsWithRadius(0.3);
    p.unknown_is_traversable = allow;
    const TerrainLayers layers = analyzeTerrain(map, p);
    for (int iy = 0; iy < map.sizeY(); ++iy)
      for (int ix = 0; ix < map.sizeX(); ++ix) {
        const PlaneFit ref =
            referencePlaneFit(map, map.geometry().cellCenter({ix, iy}), 0.3, allow);
        ASSERT_EQ(std::isnan(layers.slope_rad(ix, iy)), !ref.valid) << ix << "," << iy;
        ASSERT_EQ(std::isnan(layers.roughness_m(ix, iy)), !ref.valid) << ix << "," << iy;
        if (ref.valid) {
          ASSERT_NEAR(layers.slope_rad(ix, iy), ref.slope_rad, 1e-5) << ix << "," << iy;
          ASSERT_NEAR(layers.roughness_m(ix, iy), ref.roughness_m, 1e-5) << ix << "," << iy;
        }
      }
    // Disk holding the unknown cell 6 cells away: NaN unless fitting the known cells.
    EXPECT_EQ(std::isnan(layers.slope_rad(24, 12)), !allow);
    EXPECT_FALSE(std::isnan(layers.slope_rad(25, 12)));
    // Sock: the cell itself or a neighbour at Delta = 3 cells unknown.
    for (const CellIndex c : {CellIndex{18, 12}, CellIndex{15, 12}, CellIndex{18, 9}}) {
      EXPECT_TRUE(std::isnan(layers.sock_score(c.ix, c.iy)));
      EXPECT_TRUE(std::isnan(layers.traversability(c.ix, c.iy)));
      EXPECT_EQ(layers.traversable(c.ix, c.iy), allow ? 1 : 0);
    }
    EXPECT_FALSE(std::isnan(layers.sock_score(16, 12)));
    // Distance: an unknown cell is blocked unless allowed.
    if (!allow) {
      EXPECT_EQ(layers.distance_to_untraversable_m(18, 12), 0.0f);
    }
    // Step height always from the known cells.
    EXPECT_FALSE(std::isnan(layers.step_height_m(18, 12)));
  }
  // Fewer than 3 known cells: NaN even when unknown cells are allowed.
  ElevationMap sparse(map.geometry());
  sparse.at(5, 5) = 1.0f;
  sparse.at(6, 5) = 1.0f;
  TerrainAnalysisParams p;
  p.unknown_is_traversable = true;
  Eigen::MatrixXf slope, rough, step;
  computePlaneFitLayers(sparse, p, slope, rough);
  EXPECT_TRUE(std::isnan(slope(5, 5)));
  computeStepHeightLayer(sparse, p, step);
  EXPECT_FLOAT_EQ(step(5, 5), 0.0f);
  EXPECT_TRUE(std::isnan(step(30, 20)));
}

TEST(TerrainAnalysis, DistanceTransformEqualsBruteForce) {
  const double res = 0.05;
  const int sizes[][2] = {{1, 1}, {1, 17}, {23, 1}, {37, 23}, {64, 64}, {5, 90}};
  for (std::uint64_t seed = 1; seed <= 4; ++seed)
    for (const auto& size : sizes)
      for (const double density : {0.02, 0.2}) {
        RandomEngine rng(seed);
        MaskLayer mask(size[0], size[1]);
        for (int iy = 0; iy < size[1]; ++iy)
          for (int ix = 0; ix < size[0]; ++ix) mask(ix, iy) = rng.uniform() < density ? 0 : 1;
        GridGeometry g;
        g.origin = {2.0, -3.0};
        g.resolution = res;
        g.size_x = size[0];
        g.size_y = size[1];
        const Eigen::MatrixXf dist = distanceToBlocked(mask, res);
        for (int iy = 0; iy < size[1]; ++iy)
          for (int ix = 0; ix < size[0]; ++ix) {
            const double brute = bruteForceDistance(mask, res, ix, iy);
            const double ring = referenceDistanceToBlocked(mask, g, g.cellCenter({ix, iy}));
            if (std::isinf(brute)) {
              ASSERT_TRUE(std::isinf(dist(ix, iy)));
              ASSERT_TRUE(std::isinf(ring));
              continue;
            }
            ASSERT_NEAR(dist(ix, iy), brute, 1e-5 * (1.0 + brute))
                << "seed " << seed << " size " << size[0] << "x" << size[1] << " at " << ix << ","
                << iy;
            ASSERT_NEAR(ring, brute, 1e-9);
          }
      }
  // All free: +inf; all blocked: 0.
  const MaskLayer free_mask = MaskLayer::Ones(8, 5);
  EXPECT_TRUE(distanceToBlocked(free_mask, res).array().isInf().all());
  const MaskLayer blocked = MaskLayer::Zero(8, 5);
  EXPECT_EQ(distanceToBlocked(blocked, res).maxCoeff(), 0.0f);
}

TEST(TerrainAnalysis, ReferenceDistanceFromAnOffCentrePoint) {
  MaskLayer mask = MaskLayer::Ones(10, 6);
  mask(7, 4) = 0;
  GridGeometry g;
  g.resolution = 0.1;
  g.size_x = 10;
  g.size_y = 6;
  const Eigen::Vector2d p(0.12, 0.33);
  EXPECT_NEAR(referenceDistanceToBlocked(mask, g, p), (g.cellCenter({7, 4}) - p).norm(), 1e-12);
}

TEST(TerrainAnalysis, AnalyzeTerrainDistanceUsesTheTraversableMask) {
  // Steep ramp in the middle third (not traversable), flat elsewhere.
  const auto map = makeMap(30, 10, 0.05, {0.0, 0.0},
                           [](double x, double) { return std::clamp(x - 0.5, 0.0, 0.5) * 3.0; });
  const TerrainLayers layers = analyzeTerrain(map, TerrainAnalysisParams{});
  EXPECT_EQ(layers.geometry.size_x, 30);
  EXPECT_GT((layers.traversable.array() == 0).count(), 0);
  EXPECT_GT((layers.traversable.array() == 1).count(), 0);
  const Eigen::MatrixXf expected = distanceToBlocked(layers.traversable, 0.05);
  EXPECT_TRUE(layers.distance_to_untraversable_m.isApprox(expected));
  EXPECT_EQ(layers.distance_to_untraversable_m(15, 5), 0.0f);
  EXPECT_GT(layers.distance_to_untraversable_m(0, 5), 0.0f);
}

TEST(TerrainAnalysis, InvalidParamsThrowNamingTheKey) {
  const auto map = makeMap(5, 5, 0.05, {0.0, 0.0}, [](double, double) { return 0.0; });
  const double nan = std::numeric_limits<double>::quiet_NaN();
  struct Case {
    const char* key;
    std::function<void(TerrainAnalysisParams&)> spoil;
  };
  const Case cases[] = {
      {"footprint_radius_m", [](TerrainAnalysisParams& p) { p.footprint_radius_m = 0.0; }},
      {"footprint_radius_m", [&](TerrainAnalysisParams& p) { p.footprint_radius_m = nan; }},
      {"sock_delta_m", [](TerrainAnalysisParams& p) { p.sock_delta_m = -0.1; }},
      {"sock_lambda", [](TerrainAnalysisParams& p) { p.sock_lambda = 0.0; }},
      {"sock_alpha", [](TerrainAnalysisParams& p) { p.sock_alpha = 1.5; }},
      {"sock_alpha", [](TerrainAnalysisParams& p) { p.sock_alpha = -0.01; }},
  };
  for (const Case& c : cases) {
    TerrainAnalysisParams p;
    c.spoil(p);
    try {
      analyzeTerrain(map, p);
      FAIL() << "no error for " << c.key;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(c.key), std::string::npos) << e.what();
    }
    EXPECT_THROW(p.validate(), InputError);
  }
  EXPECT_NO_THROW(TerrainAnalysisParams{}.validate());
}

}  // namespace
}  // namespace terranav
