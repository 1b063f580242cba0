#include "terranav/mapping/point_cloud.hpp"

#include <cmath>

#include "terranav/core/error.hpp"

namespace terranav {

void RangeNoiseModel::validate(const char* source) const {
  TERRANAV_REQUIRE(std::isfinite(sigma_min_m) && sigma_min_m >= 0.0, source, "noise.sigma_min_m",
                   "must be zero or positive", toText(sigma_min_m));
  TERRANAV_REQUIRE(std::isfinite(sigma_per_m2) && sigma_per_m2 >= 0.0, source, "noise.sigma_per_m2",
                   "must be zero or positive", toText(sigma_per_m2));
}

}  // namespace terranav
