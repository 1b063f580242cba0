#pragma once
// 2.5D elevation map: a regular grid of heights (m) with a variance layer (m^2).
// Layers are Eigen::MatrixXf indexed (ix, iy), column-major so memory runs along x.
// NaN elevation means unknown.

#include <optional>
#include <string>
#include <utility>

#include <Eigen/Core>

#include "terranav/core/grid_geometry.hpp"
#include "terranav/terrain/georeference.hpp"

namespace terranav {

/// Elevation and variance layers over one grid geometry. NaN elevation = unknown cell.
class ElevationMap {
 public:
  ElevationMap() = default;
  /// All cells unknown (NaN), variance 0. Throws InputError for an invalid geometry.
  explicit ElevationMap(const GridGeometry& geometry);
  /// Takes an elevation layer of size (size_x, size_y); variance set to 0. Heights must be NaN
  /// (unknown) or within kMaxExtentM of zero; errors name `source` (the file read).
  ElevationMap(const GridGeometry& geometry, Eigen::MatrixXf elevation,
               const std::string& source = "elevation map");

  const GridGeometry& geometry() const { return geometry_; }
  /// Moves the grid's minimum corner to `origin`; the cells keep their values (a window that
  /// follows a robot). Throws InputError if the geometry becomes invalid.
  void setOrigin(const Eigen::Vector2d& origin);
  int sizeX() const { return geometry_.size_x; }
  int sizeY() const { return geometry_.size_y; }
  double resolution() const { return geometry_.resolution; }

  const Eigen::MatrixXf& elevation() const { return elevation_; }
  Eigen::MatrixXf& elevation() { return elevation_; }
  const Eigen::MatrixXf& variance() const { return variance_; }
  Eigen::MatrixXf& variance() { return variance_; }

  float at(int ix, int iy) const { return elevation_(ix, iy); }
  float& at(int ix, int iy) { return elevation_(ix, iy); }
  bool isKnown(int ix, int iy) const { return !std::isnan(elevation_(ix, iy)); }

  /// Bilinear height between cell centres; nullopt when the point is off the map or any of the
  /// cells it interpolates is unknown. Near the border it clamps to the outermost centres.
  std::optional<double> heightAt(const Eigen::Vector2d& p) const;
  /// The same bilinear surface with its gradient (dz/dx, dz/dy) at p; along an axis clamped to
  /// one row of centres the gradient is 0.
  struct SurfaceSample {
    double height = 0.0;
    Eigen::Vector2d gradient = Eigen::Vector2d::Zero();
  };
  std::optional<SurfaceSample> surfaceAt(const Eigen::Vector2d& p) const;
  /// Height of the cell containing p (nearest lookup); nullopt off the map or unknown.
  std::optional<double> cellHeightAt(const Eigen::Vector2d& p) const;

  /// Number of known cells.
  long knownCount() const;
  /// Minimum and maximum over known cells; nullopt if none is known.
  std::optional<std::pair<float, float>> heightRange() const;

  /// Where the map lies on the Earth (CRS, source raster), if it was read from or given one;
  /// map writers that can store it (GeoTIFF) write it back.
  const std::optional<Georeference>& georeference() const { return georeference_; }
  void setGeoreference(std::optional<Georeference> georeference) {
    georeference_ = std::move(georeference);
  }

  /// Copy of the cells [ix0, ix0 + nx) x [iy0, iy0 + ny), clipped to the map; geometry and
  /// georeference follow.
  ElevationMap submap(int ix0, int iy0, int nx, int ny) const;
  /// Copy of the cells whose centres lie in the axis-aligned box [min, max]; empty map if none.
  ElevationMap submap(const Eigen::Vector2d& min_corner, const Eigen::Vector2d& max_corner) const;

 private:
  GridGeometry geometry_;
  Eigen::MatrixXf elevation_;
  Eigen::MatrixXf variance_;
  std::optional<Georeference> georeference_;
};

}  // namespace terranav
