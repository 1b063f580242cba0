#include "terranav/terrain/terrain_builder.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "terranav/core/checked.hpp"
#include "terranav/core/error.hpp"

namespace terranav {
namespace {

float combined(float z, double f, HeightCombine combine) {
  switch (combine) {
    case HeightCombine::kAdd:
      return static_cast<float>(z + f);
    case HeightCombine::kMax:
      return std::isnan(z) ? static_cast<float>(f) : static_cast<float>(std::max<double>(z, f));
    case HeightCombine::kMin:
      return std::isnan(z) ? static_cast<float>(f) : static_cast<float>(std::min<double>(z, f));
    case HeightCombine::kSet:
      break;
  }
  return static_cast<float>(f);
}

// Calls visit(ix, iy, centre) for every cell whose centre lies in the box (clipped to the map).
template <typename Visit>
void forCellsIn(const ElevationMap& map, const Box2& box, Visit&& visit) {
  const GridGeometry& g = map.geometry();
  // Clamped in double before the cast: a box reaching 1e9 m must not overflow int.
  const auto first = [&](double lo, double origin, int size) {
    return clampedIndex(std::ceil((lo - origin) / g.resolution - 0.5 - 1e-9), 0, size);
  };
  const auto last = [&](double hi, double origin, int size) {
    return clampedIndex(std::floor((hi - origin) / g.resolution - 0.5 + 1e-9), -1, size - 1);
  };
  const int x0 = first(box.min.x(), g.origin.x(), g.size_x);
  const int x1 = last(box.max.x(), g.origin.x(), g.size_x);
  const int y0 = first(box.min.y(), g.origin.y(), g.size_y);
  const int y1 = last(box.max.y(), g.origin.y(), g.size_y);
  for (int iy = y0; iy <= y1; ++iy)
    for (int ix = x0; ix <= x1; ++ix) visit(ix, iy, g.cellCenter({ix, iy}));
}

Box2 wholeMap(const ElevationMap& map) {
  return {map.geometry().origin, map.geometry().maxCorner()};
}

double smoothstep(double t) { return t * t * (3.0 - 2.0 * t); }

}  // namespace

ElevationMap makeFlatMap(const GridGeometry& geometry, double height_m) {
  return ElevationMap(geometry, Eigen::MatrixXf::Constant(geometry.size_x, geometry.size_y,
                                                          static_cast<float>(height_m)));
}

void drawPlane(ElevationMap& map, double a, double b, double c, HeightCombine combine) {
  forCellsIn(map, wholeMap(map), [&](int ix, int iy, const Eigen::Vector2d& p) {
    map.at(ix, iy) = combined(map.at(ix, iy), c + a * p.x() + b * p.y(), combine);
  });
}

void drawCone(ElevationMap& map, const Eigen::Vector2d& center, double base_diameter_m,
              double top_diameter_m, double height_m, HeightCombine combine) {
  const double rb = 0.5 * base_diameter_m;
  const double rt = 0.5 * top_diameter_m;
  TERRANAV_REQUIRE(rb > rt && rt >= 0.0, "cone", "base_diameter", "must exceed top_diameter >= 0",
                   toText(base_diameter_m));
  const Box2 bounds{center - Eigen::Vector2d::Constant(rb), center + Eigen::Vector2d::Constant(rb)};
  forCellsIn(map, bounds, [&](int ix, int iy, const Eigen::Vector2d& p) {
    const double r = (p - center).norm();
    if (r > rb) return;
    const double f = height_m * std::clamp((rb - r) / (rb - rt), 0.0, 1.0);
    map.at(ix, iy) = combined(map.at(ix, iy), f, combine);
  });
}

void drawRamp(ElevationMap& map, const Eigen::Vector2d& from, const Eigen::Vector2d& to,
              double width_m, double base_m, double rise_m, HeightCombine combine) {
  const Eigen::Vector2d axis = to - from;
  const double length = axis.norm();
  TERRANAV_REQUIRE(length > 0.0, "ramp", "to", "must differ from `from`", "");
  TERRANAV_REQUIRE(width_m > 0.0, "ramp", "width", "must be positive", toText(width_m));
  const Eigen::Vector2d u = axis / length;
  const Eigen::Vector2d n(-u.y(), u.x());
  const double half = 0.5 * width_m;
  const Eigen::Vector2d corner_a = from + half * n, corner_b = from - half * n;
  const Eigen::Vector2d corner_c = to + half * n, corner_d = to - half * n;
  const Box2 bounds{corner_a.cwiseMin(corner_b).cwiseMin(corner_c).cwiseMin(corner_d),
                    corner_a.cwiseMax(corner_b).cwiseMax(corner_c).cwiseMax(corner_d)};
  forCellsIn(map, bounds, [&](int ix, int iy, const Eigen::Vector2d& p) {
    const Eigen::Vector2d d = p - from;
    const double t = d.dot(u) / length;
    if (t < 0.0 || t > 1.0 || std::abs(d.dot(n)) > half) return;
    map.at(ix, iy) = combined(map.at(ix, iy), base_m + rise_m * t, combine);
  });
}

void drawBox(ElevationMap& map, const Box2& box, double value_m, HeightCombine combine) {
  forCellsIn(map, box, [&](int ix, int iy, const Eigen::Vector2d&) {
    map.at(ix, iy) = combined(map.at(ix, iy), value_m, combine);
  });
}

std::optional<std::pair<double, double>> heightRangeIn(const ElevationMap& map, const Box2& box) {
  std::optional<std::pair<double, double>> range;
  forCellsIn(map, box, [&](int ix, int iy, const Eigen::Vector2d&) {
    const double h = map.at(ix, iy);
    if (std::isnan(h)) return;
    if (!range) range.emplace(h, h);
    range->first = std::min(range->first, h);
    range->second = std::max(range->second, h);
  });
  return range;
}

std::optional<SolidBox> solidOfBox(const ElevationMap& map, const Box2& box,
                                   const std::pair<double, double>& ground, double min_face_m) {
  const auto now = heightRangeIn(map, box);
  if (!now || now->first < ground.second + min_face_m) return std::nullopt;
  // The bottom reaches below the ground so no seam opens between the box and the heightfield.
  return SolidBox{box, ground.first - 0.05, now->first};
}

void drawBumps(ElevationMap& map, int count, double amplitude_min, double amplitude_max,
               double sigma_min_m, double sigma_max_m, const Box2& region, RandomEngine& rng,
               HeightCombine combine) {
  TERRANAV_REQUIRE(count >= 0, "bumps", "count", "must not be negative", toText(count));
  TERRANAV_REQUIRE(sigma_min_m > 0.0 && sigma_max_m >= sigma_min_m, "bumps", "radius",
                   "expected 0 < min <= max", toText(sigma_min_m) + ", " + toText(sigma_max_m));
  const auto lerp = [](double a, double b, double t) { return a + (b - a) * t; };
  Eigen::MatrixXd field = Eigen::MatrixXd::Zero(map.sizeX(), map.sizeY());
  for (int k = 0; k < count; ++k) {
    // Fixed draw order (centre x, centre y, amplitude, sigma) keeps a seed's map stable.
    const Eigen::Vector2d c(lerp(region.min.x(), region.max.x(), rng.uniform()),
                            lerp(region.min.y(), region.max.y(), rng.uniform()));
    const double a = lerp(amplitude_min, amplitude_max, rng.uniform());
    const double s = lerp(sigma_min_m, sigma_max_m, rng.uniform());
    // Beyond 4 sigma a bump is below 3.4e-4 of its amplitude: cut there.
    const Box2 bounds{c - Eigen::Vector2d::Constant(4 * s), c + Eigen::Vector2d::Constant(4 * s)};
    forCellsIn(map, bounds, [&](int ix, int iy, const Eigen::Vector2d& p) {
      field(ix, iy) += a * std::exp(-(p - c).squaredNorm() / (2.0 * s * s));
    });
  }
  forCellsIn(map, wholeMap(map), [&](int ix, int iy, const Eigen::Vector2d&) {
    map.at(ix, iy) = combined(map.at(ix, iy), field(ix, iy), combine);
  });
}

void drawNoise(ElevationMap& map, double amplitude_m, double cell_m, const Box2& region,
               RandomEngine& rng, HeightCombine combine) {
  TERRANAV_REQUIRE(amplitude_m >= 0.0, "noise", "amplitude", "must not be negative",
                   toText(amplitude_m));
  const GridGeometry& g = map.geometry();
  if (cell_m <= g.resolution) {
    forCellsIn(map, region, [&](int ix, int iy, const Eigen::Vector2d&) {
      const double f = amplitude_m * (2.0 * rng.uniform() - 1.0);
      map.at(ix, iy) = combined(map.at(ix, iy), f, combine);
    });
    return;
  }
  // Value noise: lattice over the whole map (so a region cut does not shift the pattern).
  const int nx = static_cast<int>(std::ceil(g.lengthX() / cell_m)) + 2;
  const int ny = static_cast<int>(std::ceil(g.lengthY() / cell_m)) + 2;
  Eigen::MatrixXd lattice(nx, ny);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) lattice(i, j) = 2.0 * rng.uniform() - 1.0;
  forCellsIn(map, region, [&](int ix, int iy, const Eigen::Vector2d& p) {
    const double qx = (p.x() - g.origin.x()) / cell_m;
    const double qy = (p.y() - g.origin.y()) / cell_m;
    const int i = std::min(static_cast<int>(qx), nx - 2);
    const int j = std::min(static_cast<int>(qy), ny - 2);
    const double tx = smoothstep(qx - i), ty = smoothstep(qy - j);
    const double v = (1 - ty) * ((1 - tx) * lattice(i, j) + tx * lattice(i + 1, j)) +
                     ty * ((1 - tx) * lattice(i, j + 1) + tx * lattice(i + 1, j + 1));
    map.at(ix, iy) = combined(map.at(ix, iy), amplitude_m * v, combine);
  });
}

}  // namespace terranav
