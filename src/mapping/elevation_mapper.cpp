#include "terranav/mapping/elevation_mapper.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>

#include "map_fusion.hpp"
#include "terranav/core/error.hpp"

namespace terranav {
namespace {

constexpr auto kUnknown = static_cast<std::uint8_t>(CellSource::kUnknown);
constexpr auto kMeasured = static_cast<std::uint8_t>(CellSource::kMeasured);
constexpr auto kFilled = static_cast<std::uint8_t>(CellSource::kFilled);
constexpr auto kCleared = static_cast<std::uint8_t>(CellSource::kCleared);

// One point of a cloud, ready to be measured: in the map frame, its height variance, and (for
// visibility clearing only) the sigma of its position along its ray (how far it may lie beyond
// the true surface).
struct PointMeasurement {
  Eigen::Vector3d p;
  double variance = 0.0;
  double sigma_along_m = 0.0;
};
enum class PointFate { kUsable, kInvalid, kOutOfRange };

// Parameter interval [t0, t1] of the segment a + t (b - a), t in [0, 1], inside the box
// [0, nx) x [0, ny) (cell units; Liang and Barsky); false when it misses the box.
bool clipToGrid(const Eigen::Vector2d& a, const Eigen::Vector2d& b, int nx, int ny, double& t0,
                double& t1) {
  t0 = 0.0;
  t1 = 1.0;
  const Eigen::Vector2d d = b - a;
  const double lo[2] = {0.0, 0.0}, hi[2] = {static_cast<double>(nx), static_cast<double>(ny)};
  for (int k = 0; k < 2; ++k) {
    if (d[k] == 0.0) {
      if (a[k] < lo[k] || a[k] >= hi[k]) return false;
      continue;
    }
    double ta = (lo[k] - a[k]) / d[k], tb = (hi[k] - a[k]) / d[k];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  return t0 < t1;
}

// The standard normal's 99 % quantile: the scatter test's false-alarm rate is 1 %.
constexpr double kScatterQuantileZ = 2.3263;

}  // namespace

double CellScatter::excessVariance(Eigen::Index k) const {
  const double jump2 = moments(kJump, k);
  const double n = moments(kCount, k);
  if (n < 2.0) return jump2;
  // Chi-square(n - 1) 99 % quantile by Wilson and Hilferty's cube approximation.
  const double dof = n - 1.0, c = 2.0 / (9.0 * dof);
  const double root = 1.0 - c + kScatterQuantileZ * std::sqrt(c);
  const double m2 = moments(kM2, k);
  if (m2 <= dof * root * root * root) return jump2;
  return std::max(jump2, (m2 - dof) / moments(kWeight, k) * (n / dof));
}

void CellScatter::reset(Eigen::Index k, double z, double var_z) {
  moments.col(k) << static_cast<float>(1.0 / var_z), 1.0f, static_cast<float>(z), 0.0f, 0.0f;
}

void CellScatter::replace(Eigen::Index k, double z, double var_z, double jump) {
  const float jump2 = moments(kJump, k);
  reset(k, z, var_z);
  moments(kJump, k) = jump2;
  seeJump(k, jump);
}

void CellScatter::seeJump(Eigen::Index k, double jump) {
  moments(kJump, k) = std::max(moments(kJump, k), static_cast<float>(0.25 * jump * jump));
}

void CellScatter::add(Eigen::Index k, double z, double var_z) {
  auto m = moments.col(k);
  const double w = 1.0 / var_z, weight = m(kWeight) + w;
  const double mean = m(kMean), d = z - mean, new_mean = mean + d * (w / weight);
  m(kWeight) = static_cast<float>(weight);
  m(kCount) += 1.0f;
  m(kMean) = static_cast<float>(new_mean);
  m(kM2) = static_cast<float>(m(kM2) + w * d * (z - new_mean));
}

struct ElevationMapper::Scratch {
  mapping_detail::FusionScratch fusion;
};

std::string IntegrationSummary::toString() const {
  return std::to_string(points) + " points: " + std::to_string(fused) + " fused, " +
         std::to_string(initialised) + " initialised, " + std::to_string(replaced) +
         " replaced (above), " + std::to_string(dropped_below) + " dropped (below), " +
         std::to_string(invalid) + " invalid, " + std::to_string(out_of_range) + " out of range, " +
         std::to_string(off_map) + " off the map; " + std::to_string(cleared) + " cells cleared";
}

ElevationMapper::ElevationMapper(const GridGeometry& geometry, ElevationMapperParams params)
    : params_(std::move(params)), scratch_(std::make_unique<Scratch>()) {
  params_.validate();
  raw_.map = ElevationMap(geometry);  // validates the geometry
  const double min_sigma = params_.min_horizontal_sigma_cells * geometry.resolution;
  min_hvar_ = static_cast<float>(min_sigma * min_sigma);
  raw_.hvar_xx = raw_.hvar_yy =
      Eigen::MatrixXf::Constant(geometry.size_x, geometry.size_y, min_hvar_);
  raw_.hvar_xy = Eigen::MatrixXf::Zero(geometry.size_x, geometry.size_y);
  raw_.source = CellSourceLayer::Constant(geometry.size_x, geometry.size_y, kUnknown);
  raw_.scatter.moments = Eigen::Matrix<float, 5, Eigen::Dynamic>::Zero(5, geometry.cellCount());
}

ElevationMapper::~ElevationMapper() = default;
ElevationMapper::ElevationMapper(ElevationMapper&&) noexcept = default;
ElevationMapper& ElevationMapper::operator=(ElevationMapper&&) noexcept = default;

inline void ElevationMapper::measure(Eigen::Index k, double z, double var_z,
                                     IntegrationSummary& s) {
  // Every layer has the same size: one linear index for all of them.
  float& h = raw_.map.elevation()(k);
  float& var = raw_.map.variance()(k);
  std::uint8_t& source = raw_.source(k);
  const auto fresh = [&] {  // a new measurement: its horizontal position is within its cell
    raw_.hvar_xx(k) = raw_.hvar_yy(k) = min_hvar_;
    raw_.hvar_xy(k) = 0.0f;
  };
  if (source != kMeasured) {
    // Unknown, filled or cleared: the first real measurement replaces it.
    h = static_cast<float>(z);
    var = static_cast<float>(var_z);
    source = kMeasured;
    fresh();
    raw_.scatter.reset(k, z, var_z);
    ++s.initialised;
    return;
  }
  const double threshold = params_.mahalanobis_threshold;
  const double d = z - h, var_h = var;
  if (d * d <= threshold * threshold * (var_h + var_z)) {
    // One-dimensional Kalman update of the cell height by the measurement z.
    const double gain = var_h / (var_h + var_z);
    h = static_cast<float>(h + gain * d);
    var = static_cast<float>(std::max((1.0 - gain) * var_h, params_.min_variance_m2));
    fresh();
    raw_.scatter.add(k, z, var_z);
    ++s.fused;
    return;
  }
  // Outside the gate: the cell holds two surfaces |d| apart.
  if (d > 0.0) {
    raw_.scatter.replace(k, z, var_z, d);
    h = static_cast<float>(z);
    var = static_cast<float>(var_z);
    fresh();
    ++s.replaced;
  } else {
    raw_.scatter.seeJump(k, d);
    ++s.dropped_below;
  }
}

long ElevationMapper::clearAlongRay(const Eigen::Vector3d& from, const Eigen::Vector3d& to,
                                    double var_ray) {
  const GridGeometry& g = raw_.map.geometry();
  const double res = g.resolution;
  // In cell units: cell (ix, iy) is the square [ix, ix + 1) x [iy, iy + 1).
  const Eigen::Vector2d a = (from.head<2>() - g.origin) / res;
  const Eigen::Vector2d b = (to.head<2>() - g.origin) / res;
  double t0 = 0.0, t1 = 1.0;
  if (!clipToGrid(a, b, g.size_x, g.size_y, t0, t1)) return 0;
  const Eigen::Vector2d d = b - a;
  const double dz = to.z() - from.z();
  const Eigen::Vector2d start = a + t0 * d;
  int ix = std::clamp(static_cast<int>(std::floor(start.x())), 0, g.size_x - 1);
  int iy = std::clamp(static_cast<int>(std::floor(start.y())), 0, g.size_y - 1);
  const double inf = std::numeric_limits<double>::infinity();
  const int step_x = d.x() > 0.0 ? 1 : -1, step_y = d.y() > 0.0 ? 1 : -1;
  const double delta_x = d.x() != 0.0 ? 1.0 / std::abs(d.x()) : inf;
  const double delta_y = d.y() != 0.0 ? 1.0 / std::abs(d.y()) : inf;
  double next_x = d.x() != 0.0 ? (ix + (d.x() > 0.0 ? 1.0 : 0.0) - a.x()) / d.x() : inf;
  double next_y = d.y() != 0.0 ? (iy + (d.y() > 0.0 ? 1.0 : 0.0) - a.y()) / d.y() : inf;
  const double threshold2 = params_.mahalanobis_threshold * params_.mahalanobis_threshold;
  const float cap = static_cast<float>(params_.max_variance_m2);
  Eigen::MatrixXf& height = raw_.map.elevation();
  Eigen::MatrixXf& variance = raw_.map.variance();
  long cleared = 0;
  double t = t0;
  for (;;) {
    const double t_exit = std::min({next_x, next_y, t1});
    // The ray's lowest point over this cell (z is linear in t).
    const double z_low = from.z() + dz * (dz < 0.0 ? t_exit : t);
    const int sx = raw_.storageX(ix), sy = raw_.storageY(iy);
    float& h = height(sx, sy);
    if (!std::isnan(h)) {
      const double above = h - z_low;
      if (above > 0.0 && above * above > threshold2 * (variance(sx, sy) + var_ray)) {
        // The ray passed through where the map has ground: the ground is at most this high.
        float& v = variance(sx, sy);
        v = std::min(std::max(v, static_cast<float>(above * above)), cap);
        h = static_cast<float>(z_low);
        raw_.source(sx, sy) = kCleared;
        raw_.scatter.clear(sx + static_cast<Eigen::Index>(sy) * g.size_x);
        ++cleared;
      }
    }
    if (t_exit >= t1) break;
    if (next_x < next_y) {
      ix += step_x;
      t = next_x;
      next_x += delta_x;
      if (ix < 0 || ix >= g.size_x) break;
    } else {
      iy += step_y;
      t = next_y;
      next_y += delta_y;
      if (iy < 0 || iy >= g.size_y) break;
    }
  }
  return cleared;
}

// Both integrate() overloads: `prepare(i, m, along)` turns point i into a measurement (with
// m.sigma_along_m when `along`). Visibility clearing runs first over every usable ray, so the
// points of this scan then re-measure the cells they hit (a cleared cell is replaced by its
// first measurement).
template <typename Prepare>
IntegrationSummary ElevationMapper::integratePoints(long count, const Eigen::Vector3d& sensor,
                                                    Prepare&& prepare) {
  IntegrationSummary s;
  s.points = count;
  PointMeasurement m;
  if (params_.visibility_clearing) {
    const double margin = 1.5 * raw_.map.resolution();
    for (long i = 0; i < count; ++i) {
      if (prepare(i, m, true) != PointFate::kUsable) continue;
      // Stop short of the point, horizontally: its own cell and the next are the measurement's
      // (a point below its cell's height is handled there), and three sigma of its noise along
      // the ray (a range error moves the end of the ray under the true surface).
      const Eigen::Vector3d ray = m.p - sensor;
      const double length = ray.norm(), across = ray.head<2>().norm();
      const double stop = across - 3.0 * m.sigma_along_m * across / length - margin;
      if (stop > 0.0)
        s.cleared += clearAlongRay(sensor, sensor + (stop / across) * ray, m.variance);
    }
  }
  const GridGeometry& g = raw_.map.geometry();
  const double inv_res = 1.0 / g.resolution;
  for (long i = 0; i < count; ++i) {
    switch (prepare(i, m, false)) {
      case PointFate::kInvalid:
        ++s.invalid;
        continue;
      case PointFate::kOutOfRange:
        ++s.out_of_range;
        continue;
      case PointFate::kUsable:
        break;
    }
    // The cell containing the point: GridGeometry::cellAt with a multiplication by 1 / res for
    // its division (they can differ only within a rounding error of a cell's edge).
    const double qx = (m.p.x() - g.origin.x()) * inv_res;
    const double qy = (m.p.y() - g.origin.y()) * inv_res;
    if (!(qx >= 0.0 && qy >= 0.0 && qx < g.size_x && qy < g.size_y)) {
      ++s.off_map;
      continue;
    }
    measure(raw_.storageX(static_cast<int>(qx)) +
                static_cast<Eigen::Index>(raw_.storageY(static_cast<int>(qy))) * g.size_x,
            m.p.z(), m.variance, s);
  }
  return s;
}

IntegrationSummary ElevationMapper::integrate(const PointCloud& cloud) {
  const double min_range = params_.min_range_m, max_range = params_.max_range_m;
  const double min_variance = params_.min_variance_m2;
  const DepthNoiseModel& noise = params_.noise;
  return integratePoints(cloud.size(), cloud.origin, [&](long i, PointMeasurement& m, bool) {
    m.p = cloud.points.col(i).cast<double>();
    if (!m.p.allFinite()) return PointFate::kInvalid;
    const double range = (m.p - cloud.origin).norm();
    if (!(range >= min_range && range <= max_range)) return PointFate::kOutOfRange;
    const double sigma = noise.axialSigma(range);
    m.variance = std::max(sigma * sigma, min_variance);
    m.sigma_along_m = sigma;
    return PointFate::kUsable;
  });
}

IntegrationSummary ElevationMapper::integrate(const PointCloud& cloud_in_sensor,
                                              const Eigen::Isometry3d& sensor_in_map,
                                              const PoseCovariance& sensor_pose_covariance) {
  TERRANAV_REQUIRE(sensor_in_map.matrix().allFinite() && sensor_pose_covariance.allFinite(),
                   "elevation mapper", "integrate",
                   "the sensor pose and its covariance must be finite", "");
  const Eigen::Matrix3d R = sensor_in_map.linear();
  const Eigen::Vector3d t = sensor_in_map.translation();
  const DepthNoiseModel& noise = params_.noise;
  // Pose part J Sigma J^T with J = (0, 0, 1, a_y, -a_x, 0): only z and the rotations about
  // the map's x and y axes move a point's height (dh = dz + a_y d theta_x - a_x d theta_y);
  // written out, var_pose = zz + 2 a_y z1 - 2 a_x z2 + a_y^2 s11 - 2 a_x a_y s12 + a_x^2 s22.
  const PoseCovariance& c = sensor_pose_covariance;
  const double zz = c(2, 2), z1 = 2.0 * c(2, 3), z2 = -2.0 * c(2, 4);
  const double s11 = c(3, 3), s12 = -2.0 * c(3, 4), s22 = c(4, 4);
  const double axis_z = R(2, 0);
  const double min_range = params_.min_range_m, max_range = params_.max_range_m;
  const double min_range2 = min_range * min_range, max_range2 = max_range * max_range;
  const double min_variance = params_.min_variance_m2;
  const bool along_range = noise.kind == DepthNoiseKind::kRange;
  return integratePoints(cloud_in_sensor.size(), t, [&](long i, PointMeasurement& m, bool along) {
    const Eigen::Vector3d q = cloud_in_sensor.points.col(i).cast<double>();
    if (!q.allFinite()) return PointFate::kInvalid;
    // The squared range against the squared limits: depth sensors need no square root here.
    const double range2 = q.squaredNorm();
    if (!(range2 >= min_range2 && range2 <= max_range2)) return PointFate::kOutOfRange;
    const double d = along_range ? std::sqrt(range2) : q.x();  // noise.distance(q)
    if (!(d > 0.0)) return PointFate::kInvalid;                // behind a depth sensor
    const Eigen::Vector3d a = R * q;  // the point relative to the sensor, map axes
    m.p = a + t;
    const double var_pose =
        zz + a.y() * (z1 + a.y() * s11) + a.x() * (z2 + a.y() * s12 + a.x() * s22);
    m.variance = std::max(noise.heightVariance(d, a.z(), axis_z) + var_pose, min_variance);
    if (along) m.sigma_along_m = noise.axialSigma(d) * std::sqrt(range2) / d;
    return PointFate::kUsable;
  });
}

bool ElevationMapper::standsOnFootprint(const Eigen::Isometry3d& base_in_map) {
  return base_in_map.translation().allFinite() &&
         base_in_map.linear().col(2).normalized().z() > std::cos(80.0 * M_PI / 180.0);
}

long ElevationMapper::fillFootprint(const Eigen::Isometry3d& base_in_map) {
  // Support plane: through the base origin o, normal n = the base's z axis;
  // h(x, y) = o_z - (n_x (x - o_x) + n_y (y - o_y)) / n_z.
  const Eigen::Vector3d o = base_in_map.translation();
  const Eigen::Vector3d n = base_in_map.linear().col(2).normalized();
  TERRANAV_REQUIRE(standsOnFootprint(base_in_map), "elevation mapper", "fillFootprint",
                   "needs a finite base pose tilted by at most 80 degrees (its support plane as "
                   "a height map)",
                   toText(std::acos(std::clamp(n.z(), -1.0, 1.0))) + " rad");
  const FootprintFillParams& f = params_.footprint_fill;
  const double radius = fills_++ == 0 ? f.startup_radius_m : f.radius_m;
  if (!f.enabled || radius <= 0.0) return 0;
  const Eigen::Vector2d grad = -n.head<2>() / n.z();  // dz/dx, dz/dy
  const GridGeometry& g = raw_.map.geometry();
  const double res = g.resolution;
  // Cells whose centres can lie within the radius (clamped in double before the cast: the
  // base may stand far off the map).
  const auto cell = [&](double at, double origin, int size) {
    return static_cast<int>(
        std::clamp(std::floor((at - origin) / res - 0.5), -1.0, static_cast<double>(size)));
  };
  const int ix0 = std::max(0, cell(o.x() - radius, g.origin.x(), g.size_x));
  const int iy0 = std::max(0, cell(o.y() - radius, g.origin.y(), g.size_y));
  const int ix1 = std::min(g.size_x - 1, cell(o.x() + radius, g.origin.x(), g.size_x) + 1);
  const int iy1 = std::min(g.size_y - 1, cell(o.y() + radius, g.origin.y(), g.size_y) + 1);
  const float var = static_cast<float>(f.variance_m2);
  long filled = 0;
  for (int iy = iy0; iy <= iy1; ++iy)
    for (int ix = ix0; ix <= ix1; ++ix) {
      const Eigen::Vector2d r = g.cellCenter({ix, iy}) - o.head<2>();
      if (r.squaredNorm() > radius * radius) continue;
      const int sx = raw_.storageX(ix), sy = raw_.storageY(iy);
      if (raw_.source(sx, sy) != kUnknown) continue;
      raw_.map.elevation()(sx, sy) = static_cast<float>(o.z() + grad.dot(r));
      raw_.map.variance()(sx, sy) = var;
      raw_.hvar_xx(sx, sy) = raw_.hvar_yy(sx, sy) = min_hvar_;
      raw_.hvar_xy(sx, sy) = 0.0f;
      raw_.source(sx, sy) = kFilled;
      raw_.scatter.clear(sx + static_cast<Eigen::Index>(sy) * g.size_x);
      ++filled;
    }
  return filled;
}

void ElevationMapper::addMotionVariance(double variance_m2) {
  TERRANAV_REQUIRE(std::isfinite(variance_m2) && variance_m2 >= 0.0, "elevation mapper",
                   "motion variance", "must be zero or positive", toText(variance_m2));
  const float cap = static_cast<float>(params_.max_variance_m2);
  const float add = static_cast<float>(variance_m2);
  Eigen::MatrixXf& variance = raw_.map.variance();
  const Eigen::MatrixXf& height = raw_.map.elevation();
  for (Eigen::Index i = 0; i < variance.size(); ++i)
    if (!std::isnan(height(i))) variance(i) = std::min(variance(i) + add, cap);
}

void ElevationMapper::predictMotion(const Eigen::Vector2d& robot_xy,
                                    const PoseCovariance& motion_covariance) {
  const PoseCovariance& c = motion_covariance;
  TERRANAV_REQUIRE(robot_xy.allFinite() && c.allFinite() && c(0, 0) >= 0.0 && c(1, 1) >= 0.0 &&
                       c(2, 2) >= 0.0 && c(5, 5) >= 0.0,
                   "elevation mapper", "predictMotion",
                   "needs a finite robot position and a covariance with non-negative variances",
                   "");
  // Over (x, y, yaw): a cell at c moves by d t + d psi e_z x (c - r), so
  // J = [[1, 0, -(c - r)_y], [0, 1, (c - r)_x]] and its horizontal covariance grows by
  // J Sigma J^T; its height by the z variance.
  const double xx = c(0, 0), yy = c(1, 1), xy = c(0, 1), xw = c(0, 5), yw = c(1, 5), ww = c(5, 5);
  const float add_z = static_cast<float>(c(2, 2));
  const float cap = static_cast<float>(params_.max_variance_m2);
  // Never below a fresh measurement's variance (coarse cells).
  const float hcap = std::max(static_cast<float>(params_.max_horizontal_variance_m2), min_hvar_);
  const GridGeometry& g = raw_.map.geometry();
  Eigen::MatrixXf& height = raw_.map.elevation();
  Eigen::MatrixXf& variance = raw_.map.variance();
  for (int iy = 0; iy < g.size_y; ++iy) {
    const int sy = raw_.storageY(iy);
    const double ry = g.origin.y() + (iy + 0.5) * g.resolution - robot_xy.y();
    for (int ix = 0; ix < g.size_x; ++ix) {
      const int sx = raw_.storageX(ix);
      if (std::isnan(height(sx, sy))) continue;
      const double rx = g.origin.x() + (ix + 0.5) * g.resolution - robot_xy.x();
      variance(sx, sy) = std::min(variance(sx, sy) + add_z, cap);
      float& hxx = raw_.hvar_xx(sx, sy);
      float& hyy = raw_.hvar_yy(sx, sy);
      float& hxy = raw_.hvar_xy(sx, sy);
      hxx = std::min(static_cast<float>(hxx + xx - 2.0 * ry * xw + ry * ry * ww), hcap);
      hyy = std::min(static_cast<float>(hyy + yy + 2.0 * rx * yw + rx * rx * ww), hcap);
      // Keep the capped covariance positive semi-definite.
      const double limit = std::sqrt(static_cast<double>(hxx) * hyy);
      hxy = static_cast<float>(
          std::clamp(hxy + xy + rx * xw - ry * yw - rx * ry * ww, -limit, limit));
    }
  }
}

bool ElevationMapper::moveTo(const Eigen::Vector2d& center) {
  if (!params_.robot_centric) return false;
  TERRANAV_REQUIRE(center.allFinite(), "elevation mapper", "moveTo", "needs a finite position",
                   toText(center.x()) + "," + toText(center.y()));
  const GridGeometry& g = raw_.map.geometry();
  const int nx = g.size_x, ny = g.size_y;
  // Whole cells to shift so that `center` falls into cell (nx / 2, ny / 2).
  const double fx = std::floor((center.x() - g.origin.x()) / g.resolution) - nx / 2;
  const double fy = std::floor((center.y() - g.origin.y()) / g.resolution) - ny / 2;
  TERRANAV_REQUIRE(std::abs(fx) < 1e9 && std::abs(fy) < 1e9, "elevation mapper", "moveTo",
                   "the position is too far from the window", toText(fx) + "," + toText(fy));
  const int shift_x = static_cast<int>(fx), shift_y = static_cast<int>(fy);
  if (shift_x == 0 && shift_y == 0) return false;
  // The new frame first: it throws (leaving the map as it was) when it is out of bounds.
  raw_.map.setOrigin(g.origin + g.resolution * Eigen::Vector2d(shift_x, shift_y));
  // The cells that leave the window become the ones that enter it on the other side: clear
  // them in place and move the start index (grid_map's circular buffer).
  const auto clearCell = [&](int sx, int sy) {
    raw_.map.elevation()(sx, sy) = std::numeric_limits<float>::quiet_NaN();
    raw_.map.variance()(sx, sy) = 0.0f;
    raw_.hvar_xx(sx, sy) = raw_.hvar_yy(sx, sy) = min_hvar_;
    raw_.hvar_xy(sx, sy) = 0.0f;
    raw_.source(sx, sy) = kUnknown;
    raw_.scatter.clear(sx + static_cast<Eigen::Index>(sy) * nx);
  };
  // Leaving: window columns [0, cols) when moving towards +x, [nx - cols, nx) towards -x.
  const int cols = std::min(std::abs(shift_x), nx), rows = std::min(std::abs(shift_y), ny);
  for (int k = 0; k < cols; ++k) {
    const int sx = raw_.storageX(shift_x > 0 ? k : nx - cols + k);
    for (int sy = 0; sy < ny; ++sy) clearCell(sx, sy);
  }
  for (int k = 0; k < rows; ++k) {
    const int sy = raw_.storageY(shift_y > 0 ? k : ny - rows + k);
    for (int sx = 0; sx < nx; ++sx) clearCell(sx, sy);
  }
  const auto wrap = [](long value, int n) { return static_cast<int>(((value % n) + n) % n); };
  raw_.start.ix = wrap(static_cast<long>(raw_.start.ix) + shift_x, nx);
  raw_.start.iy = wrap(static_cast<long>(raw_.start.iy) + shift_y, ny);
  return true;
}

const ElevationMap& ElevationMapper::map() {
  if (raw_.start.ix != 0 || raw_.start.iy != 0) {
    // Reorder every layer into window order once (grid_map: convertToDefaultStartIndex).
    const auto reorder = [&](auto& layer) {
      std::remove_reference_t<decltype(layer)> ordered(layer.rows(), layer.cols());
      for (int iy = 0; iy < layer.cols(); ++iy)
        for (int ix = 0; ix < layer.rows(); ++ix)
          ordered(ix, iy) = layer(raw_.storageX(ix), raw_.storageY(iy));
      layer.swap(ordered);
    };
    reorder(raw_.map.elevation());
    reorder(raw_.map.variance());
    reorder(raw_.hvar_xx);
    reorder(raw_.hvar_yy);
    reorder(raw_.hvar_xy);
    reorder(raw_.source);
    const int nx = raw_.map.sizeX(), ny = raw_.map.sizeY();
    Eigen::Matrix<float, 5, Eigen::Dynamic> ordered(5, raw_.scatter.moments.cols());
    for (int iy = 0; iy < ny; ++iy)
      for (int ix = 0; ix < nx; ++ix)
        ordered.col(ix + static_cast<Eigen::Index>(iy) * nx) = raw_.scatter.moments.col(
            raw_.storageX(ix) + static_cast<Eigen::Index>(raw_.storageY(iy)) * nx);
    raw_.scatter.moments.swap(ordered);
    raw_.start = {0, 0};
  }
  window_map_ = raw_.map;
  Eigen::MatrixXf& variance = window_map_.variance();
  for (Eigen::Index k = 0; k < variance.size(); ++k) variance(k) = raw_.heightVariance(k);
  return window_map_;
}

const FusedElevationMap& ElevationMapper::fuse() {
  mapping_detail::fuseLayers(raw_, params_.min_variance_m2, scratch_->fusion, fused_);
  return fused_;
}

}  // namespace terranav
