#pragma once
// Geometry of a regular grid in the map frame. Cell (ix, iy) has its centre at
// origin + ((ix + 0.5) res, (iy + 0.5) res); origin is the grid's minimum corner.

#include <cmath>
#include <optional>
#include <string>

#include <Eigen/Core>

namespace terranav {

/// Integer cell index along x (ix) and y (iy).
struct CellIndex {
  int ix = 0;
  int iy = 0;
  bool operator==(const CellIndex& other) const { return ix == other.ix && iy == other.iy; }
};

/// Finest and coarsest resolution accepted, m (below 1e-4 m the cell count explodes; above
/// 1e4 m a cell is larger than any terrain this models).
constexpr double kMinResolutionM = 1e-4;
/// Coarsest resolution accepted, m.
constexpr double kMaxResolutionM = 1e4;
/// Largest coordinate of a map corner and largest height, m: keeps squares of distances and
/// height differences finite in float.
constexpr double kMaxExtentM = 1e7;

/// Origin (minimum corner), resolution and size of a grid; validate() rejects impossible values.
struct GridGeometry {
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();
  double resolution = 0.05;  ///< cell edge length, m
  int size_x = 0;            ///< number of cells along x
  int size_y = 0;            ///< number of cells along y

  /// Throws InputError (naming source) unless resolution is in [kMinResolutionM,
  /// kMaxResolutionM], the sizes are positive and within the cell budget, and the grid lies
  /// within kMaxExtentM of the frame's origin.
  void validate(const std::string& source = "grid") const;
  /// Throws InputError naming source and key unless nx and ny are whole numbers >= 1 whose
  /// product fits the size budget's cells; call it before allocating a grid.
  static void checkSize(double nx, double ny, const std::string& source, const std::string& key);

  double lengthX() const { return size_x * resolution; }
  double lengthY() const { return size_y * resolution; }
  Eigen::Vector2d maxCorner() const { return origin + Eigen::Vector2d(lengthX(), lengthY()); }
  Eigen::Vector2d center() const { return origin + 0.5 * Eigen::Vector2d(lengthX(), lengthY()); }
  long cellCount() const { return static_cast<long>(size_x) * size_y; }

  bool contains(const CellIndex& c) const {
    return c.ix >= 0 && c.iy >= 0 && c.ix < size_x && c.iy < size_y;
  }
  /// True if the point lies inside the grid's rectangle (max edges excluded).
  bool contains(const Eigen::Vector2d& p) const {
    const Eigen::Vector2d q = (p - origin) / resolution;
    return q.x() >= 0.0 && q.y() >= 0.0 && q.x() < size_x && q.y() < size_y;
  }
  /// Centre of a cell in the map frame.
  Eigen::Vector2d cellCenter(const CellIndex& c) const {
    return origin + resolution * Eigen::Vector2d(c.ix + 0.5, c.iy + 0.5);
  }
  /// Cell containing a point, or nullopt when the point is off the grid.
  std::optional<CellIndex> cellAt(const Eigen::Vector2d& p) const {
    if (!contains(p)) return std::nullopt;
    const Eigen::Vector2d q = (p - origin) / resolution;
    return CellIndex{static_cast<int>(std::floor(q.x())), static_cast<int>(std::floor(q.y()))};
  }
};

}  // namespace terranav
