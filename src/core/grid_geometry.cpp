#include "terranav/core/grid_geometry.hpp"

#include "terranav/core/error.hpp"

namespace terranav {

void GridGeometry::validate(const char* source) const {
  TERRANAV_REQUIRE(std::isfinite(resolution) && resolution > 0.0, source, "resolution",
                   "must be a positive number of metres", toText(resolution));
  TERRANAV_REQUIRE(size_x > 0, source, "size_x", "must be a positive number of cells",
                   toText(size_x));
  TERRANAV_REQUIRE(size_y > 0, source, "size_y", "must be a positive number of cells",
                   toText(size_y));
  TERRANAV_REQUIRE(origin.allFinite(), source, "origin", "must be finite",
                   toText(origin.x()) + "," + toText(origin.y()));
}

}  // namespace terranav
