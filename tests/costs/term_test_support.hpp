#pragma once
// Shared by the footprint term tests: analytic maps at 5 cm cells and a terrain model with one
// general terrain term enabled (method none, so the paper's terrain terms stay out).

#include <cmath>
#include <functional>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "../terrain/test_support.hpp"

#include "terranav/costs/terrain_cost_model.hpp"
#include "terranav/costs/terrain_model.hpp"

namespace terranav {

/// nx x ny cells of 0.05 m with the origin at (0, 0); cell (ix, iy) holds f(x, y) at its centre.
inline ElevationMap analyticMap(int nx, int ny, const std::function<double(double, double)>& f) {
  return makeMap(nx, ny, 0.05, Eigen::Vector2d::Zero(), f);
}

/// The default setup (the built-in robot) with method none and only `term` enabled among the
/// terrain terms; `configure` may change the term's settings and the robot.
inline TerrainSetup singleTermSetup(const std::string& term,
                                    const std::function<void(TerrainSetup&)>& configure = {}) {
  TerrainSetup s;
  s.costs.method = TerrainMethod::kNone;
  s.costs.term(term).enabled = true;
  if (configure) configure(s);
  return s;
}

/// Centre of cell (ix, iy) of a model's map.
inline Eigen::Vector2d centreOf(const TerrainModel& model, int ix, int iy) {
  return model.map().geometry().cellCenter({ix, iy});
}

/// The term's precomputed value at the centre of cell (ix, iy).
inline float valueAt(const TerrainModel& model, const std::string& term, int ix, int iy) {
  const Eigen::Vector2d c = centreOf(model, ix, iy);
  return model.costModel().termValue(term, c.x(), c.y());
}

/// Whether the state at the centre of cell (ix, iy) is a collision.
inline bool collisionAt(const TerrainModel& model, int ix, int iy) {
  const Eigen::Vector2d c = centreOf(model, ix, iy);
  return model.costModel().stateAt(c.x(), c.y()).collision;
}

/// Expects the precomputed and the reference evaluation to give the same values (within
/// `tolerance`: float rounding of distances and fits) and collision at the centre of every cell
/// (the disks then coincide).
inline void expectReferenceAgreesAtCellCentres(const TerrainModel& model, float tolerance = 0.0f) {
  const TerrainCostModel& costs = model.costModel();
  int values = 0;
  for (int iy = 0; iy < model.map().sizeY(); ++iy)
    for (int ix = 0; ix < model.map().sizeX(); ++ix) {
      const Eigen::Vector2d c = centreOf(model, ix, iy);
      const TerrainState a = costs.stateAt(c.x(), c.y(), TerrainEvaluation::kPrecomputed);
      const TerrainState b = costs.stateAt(c.x(), c.y(), TerrainEvaluation::kReference);
      ASSERT_EQ(a.collision, b.collision) << ix << "," << iy;
      ASSERT_EQ(a.value_count, b.value_count);
      for (int j = 0; j < a.value_count; ++j) {
        if (std::isnan(a.values[j]) && std::isnan(b.values[j])) continue;
        ASSERT_NEAR(a.values[j], b.values[j], tolerance)
            << "term " << j << " at " << ix << "," << iy;
        ++values;
      }
    }
  EXPECT_GT(values, 0);
}

}  // namespace terranav
