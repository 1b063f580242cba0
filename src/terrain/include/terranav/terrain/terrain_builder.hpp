#pragma once
// Procedural terrain: analytic primitives drawn onto an ElevationMap, evaluated at cell centres.
// Each primitive defines a height field f(x, y) over its support (a disk, a box, a strip or the
// whole map) and combines it with the existing height z there: add (z + f), max, min or set (f).
// Scenario files (scenarios/README.md) name these primitives; tests build fixtures with them.

#include <cstdint>
#include <optional>
#include <utility>

#include <Eigen/Core>

#include "terranav/core/grid_geometry.hpp"
#include "terranav/core/random.hpp"
#include "terranav/terrain/elevation_map.hpp"

namespace terranav {

/// How a primitive's height f combines with the existing height z inside its support.
enum class HeightCombine { kAdd, kMax, kMin, kSet };

/// Axis-aligned rectangle [min, max] in the map frame.
struct Box2 {
  Eigen::Vector2d min = Eigen::Vector2d::Zero();
  Eigen::Vector2d max = Eigen::Vector2d::Zero();
  bool contains(const Eigen::Vector2d& p) const {
    return p.x() >= min.x() && p.x() <= max.x() && p.y() >= min.y() && p.y() <= max.y();
  }
};

/// A static rigid box with vertical faces (a brick, a platform, a ledge) for rigid-body
/// simulation: a heightfield turns such a step into a ramp one cell wide.
struct SolidBox {
  Box2 footprint;
  double bottom_m = 0.0;
  double top_m = 0.0;
};

/// Lowest and highest known height of the cells whose centres lie in `box` (nullopt if none).
std::optional<std::pair<double, double>> heightRangeIn(const ElevationMap& map, const Box2& box);

/// The solid of a box drawn onto ground whose heights under it ranged over `ground`: its top
/// is the lowest height now inside the box (a later pit lowers it), its bottom below the
/// ground; nullopt when that top rises less than `min_face_m` above the highest ground.
std::optional<SolidBox> solidOfBox(const ElevationMap& map, const Box2& box,
                                   const std::pair<double, double>& ground, double min_face_m);

/// A map of constant height over the geometry.
ElevationMap makeFlatMap(const GridGeometry& geometry, double height_m);

/// Plane f = c + a x + b y over the whole map.
void drawPlane(ElevationMap& map, double a, double b, double c, HeightCombine combine);

/// Truncated cone: f = h clamp((R_base - r) / (R_base - R_top), 0, 1) on the disk r <= R_base.
void drawCone(ElevationMap& map, const Eigen::Vector2d& center, double base_diameter_m,
              double top_diameter_m, double height_m, HeightCombine combine);

/// Straight ramp on the strip of `width_m` centred on from -> to: f = base + rise t, t in [0, 1]
/// the fraction of the way from `from` to `to` (slope atan(rise / |to - from|)).
void drawRamp(ElevationMap& map, const Eigen::Vector2d& from, const Eigen::Vector2d& to,
              double width_m, double base_m, double rise_m, HeightCombine combine);

/// Constant f = value on the cells whose centres lie in the box (blocks, pits, plateaus).
void drawBox(ElevationMap& map, const Box2& box, double value_m, HeightCombine combine);

/// Seeded Gaussian bumps: f = sum_k a_k exp(-|p - c_k|^2 / (2 s_k^2)); centres uniform in
/// `region`, a_k uniform in [amplitude_min, amplitude_max], s_k uniform in [sigma_min, sigma_max].
void drawBumps(ElevationMap& map, int count, double amplitude_min, double amplitude_max,
               double sigma_min_m, double sigma_max_m, const Box2& region, RandomEngine& rng,
               HeightCombine combine);

/// Seeded noise on the cells inside `region`, uniform in [-amplitude, amplitude]. cell_m <= the
/// map resolution gives white noise (one draw per cell); larger values give value noise: draws on
/// a lattice of spacing cell_m, blended with smoothstep weights between lattice points.
void drawNoise(ElevationMap& map, double amplitude_m, double cell_m, const Box2& region,
               RandomEngine& rng, HeightCombine combine);

}  // namespace terranav
