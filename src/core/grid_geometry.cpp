#include "terranav/core/grid_geometry.hpp"

#include "terranav/core/checked.hpp"
#include "terranav/core/error.hpp"

namespace terranav {

void GridGeometry::checkSize(double nx, double ny, const std::string& source,
                             const std::string& key) {
  // The budget first: it names the option that raises it, and refuses inf and NaN too.
  SizeBudget::require(nx * ny, sizeBudget().cells, "cells", source, key);
  checkedInteger(nx, 1, std::numeric_limits<int>::max(), source, key + " (cells along x)");
  checkedInteger(ny, 1, std::numeric_limits<int>::max(), source, key + " (cells along y)");
}

void GridGeometry::validate(const std::string& source) const {
  TERRANAV_REQUIRE(
      std::isfinite(resolution) && resolution >= kMinResolutionM && resolution <= kMaxResolutionM,
      source, "resolution",
      "must be a number of metres from " + toText(kMinResolutionM) + " to " +
          toText(kMaxResolutionM),
      toText(resolution));
  TERRANAV_REQUIRE(size_x > 0, source, "size_x", "must be a positive number of cells",
                   toText(size_x));
  TERRANAV_REQUIRE(size_y > 0, source, "size_y", "must be a positive number of cells",
                   toText(size_y));
  checkSize(size_x, size_y, source, "size");
  const Eigen::Vector2d far = maxCorner();
  TERRANAV_REQUIRE(origin.allFinite() && origin.cwiseAbs().maxCoeff() <= kMaxExtentM &&
                       far.cwiseAbs().maxCoeff() <= kMaxExtentM,
                   source, "origin",
                   "the map must lie within " + toText(kMaxExtentM) + " m of the origin",
                   toText(origin.x()) + "," + toText(origin.y()));
}

}  // namespace terranav
