#include "terranav/mapping/elevation_mapper.hpp"

#include <algorithm>
#include <cmath>

#include "terranav/core/error.hpp"
#include "terranav/core/yaml_config.hpp"

namespace terranav {

void ElevationMapperParams::validate(const std::string& source) const {
  noise.validate(source.c_str());
  TERRANAV_REQUIRE(noise.sigma_min_m > 0.0, source, "noise.sigma_min_m",
                   "must be positive (a measurement of zero variance would freeze its cell)",
                   toText(noise.sigma_min_m));
  TERRANAV_REQUIRE(std::isfinite(min_range_m) && min_range_m >= 0.0, source, "min_range_m",
                   "must be zero or positive", toText(min_range_m));
  TERRANAV_REQUIRE(std::isfinite(max_range_m) && max_range_m > min_range_m, source, "max_range_m",
                   "must be finite and above min_range_m", toText(max_range_m));
  TERRANAV_REQUIRE(std::isfinite(mahalanobis_threshold) && mahalanobis_threshold > 0.0, source,
                   "mahalanobis_threshold", "must be positive", toText(mahalanobis_threshold));
  TERRANAV_REQUIRE(std::isfinite(min_variance_m2) && min_variance_m2 > 0.0, source,
                   "min_variance_m2", "must be positive", toText(min_variance_m2));
  TERRANAV_REQUIRE(std::isfinite(max_variance_m2) && max_variance_m2 > min_variance_m2, source,
                   "max_variance_m2", "must be finite and above min_variance_m2",
                   toText(max_variance_m2));
}

ElevationMapperParams loadElevationMapperParams(const std::string& path) {
  const ConfigNode node = ConfigNode::loadFile(path);
  node.allowOnly({"noise", "min_range_m", "max_range_m", "mahalanobis_threshold", "min_variance_m2",
                  "max_variance_m2"});
  ElevationMapperParams p;
  if (node.has("noise")) {
    const ConfigNode noise = node.child("noise");
    noise.allowOnly({"sigma_min_m", "sigma_per_m2"});
    noise.read("sigma_min_m", p.noise.sigma_min_m);
    noise.read("sigma_per_m2", p.noise.sigma_per_m2);
  }
  node.read("min_range_m", p.min_range_m);
  node.read("max_range_m", p.max_range_m);
  node.read("mahalanobis_threshold", p.mahalanobis_threshold);
  node.read("min_variance_m2", p.min_variance_m2);
  node.read("max_variance_m2", p.max_variance_m2);
  p.validate(path);
  return p;
}

std::string IntegrationSummary::toString() const {
  return std::to_string(points) + " points: " + std::to_string(fused) + " fused, " +
         std::to_string(initialised) + " initialised, " + std::to_string(replaced) +
         " replaced (above), " + std::to_string(dropped_below) + " dropped (below), " +
         std::to_string(invalid) + " invalid, " + std::to_string(out_of_range) + " out of range, " +
         std::to_string(off_map) + " off the map";
}

ElevationMapper::ElevationMapper(const GridGeometry& geometry, ElevationMapperParams params)
    : params_(std::move(params)) {
  params_.validate();
  map_ = ElevationMap(geometry);  // validates the geometry
}

IntegrationSummary ElevationMapper::integrate(const PointCloud& cloud) {
  IntegrationSummary s;
  s.points = cloud.size();
  const GridGeometry& g = map_.geometry();
  Eigen::MatrixXf& height = map_.elevation();
  Eigen::MatrixXf& variance = map_.variance();
  const double threshold2 = params_.mahalanobis_threshold * params_.mahalanobis_threshold;
  for (long i = 0; i < s.points; ++i) {
    const Eigen::Vector3d p = cloud.points.col(i).cast<double>();
    if (!p.allFinite()) {
      ++s.invalid;
      continue;
    }
    const double range = (p - cloud.origin).norm();
    if (!(range >= params_.min_range_m && range <= params_.max_range_m)) {
      ++s.out_of_range;
      continue;
    }
    const auto cell = g.cellAt(p.head<2>());
    if (!cell) {
      ++s.off_map;
      continue;
    }
    float& h = height(cell->ix, cell->iy);
    float& var = variance(cell->ix, cell->iy);
    const double sigma = params_.noise.sigma(range);
    const double var_z = std::max(sigma * sigma, params_.min_variance_m2);
    const double z = p.z();
    if (std::isnan(h)) {
      h = static_cast<float>(z);
      var = static_cast<float>(var_z);
      ++s.initialised;
      continue;
    }
    const double d = z - h, var_h = var;
    if (d * d <= threshold2 * (var_h + var_z)) {
      // One-dimensional Kalman update of the cell height by the measurement z.
      const double gain = var_h / (var_h + var_z);
      h = static_cast<float>(h + gain * d);
      var = static_cast<float>(std::max((1.0 - gain) * var_h, params_.min_variance_m2));
      ++s.fused;
    } else if (d > 0.0) {
      h = static_cast<float>(z);
      var = static_cast<float>(var_z);
      ++s.replaced;
    } else {
      ++s.dropped_below;
    }
  }
  return s;
}

void ElevationMapper::addMotionVariance(double variance_m2) {
  TERRANAV_REQUIRE(std::isfinite(variance_m2) && variance_m2 >= 0.0, "elevation mapper",
                   "motion variance", "must be zero or positive", toText(variance_m2));
  const float cap = static_cast<float>(params_.max_variance_m2);
  const float add = static_cast<float>(variance_m2);
  Eigen::MatrixXf& variance = map_.variance();
  const Eigen::MatrixXf& height = map_.elevation();
  for (Eigen::Index i = 0; i < variance.size(); ++i)
    if (!std::isnan(height(i))) variance(i) = std::min(variance(i) + add, cap);
}

}  // namespace terranav
