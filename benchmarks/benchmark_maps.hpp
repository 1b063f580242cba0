#pragma once
// Synthetic maps shared by the benchmark programs: hills and ridges with uniform noise, every
// cell known, 5 cm cells.

#include <cmath>

#include "terranav/core/random.hpp"
#include "terranav/terrain/elevation_map.hpp"

namespace terranav {

/// Amplitudes (m) of the three parts of a wavy benchmark map.
struct WavyMapAmplitudes {
  double hills_m = 0.25;   ///< 0.9 / 0.6 rad per metre sine-cosine hills
  double ridges_m = 0.03;  ///< short diagonal ridges
  double noise_m = 0.005;  ///< uniform noise per cell, drawn from `rng`
};

/// size x size cells at 5 cm with the origin at (0, 0); draws the noise from `rng`.
inline ElevationMap wavyBenchmarkMap(int size, const WavyMapAmplitudes& a, RandomEngine& rng) {
  GridGeometry g;
  g.resolution = 0.05;
  g.size_x = size;
  g.size_y = size;
  ElevationMap map(g);
  for (int iy = 0; iy < size; ++iy)
    for (int ix = 0; ix < size; ++ix) {
      const Eigen::Vector2d p = g.cellCenter({ix, iy});
      map.at(ix, iy) = static_cast<float>(
          a.hills_m * std::sin(0.9 * p.x()) * std::cos(0.6 * p.y()) +
          a.ridges_m * std::sin(3.1 * p.x() + 2.3 * p.y()) + a.noise_m * rng.uniform());
    }
  return map;
}

}  // namespace terranav
