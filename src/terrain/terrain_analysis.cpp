#include "terranav/terrain/terrain_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <vector>

#include <Eigen/LU>

#include "terranav/core/error.hpp"

namespace terranav {
namespace {

constexpr float kNaNf = std::numeric_limits<float>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// Largest integer k >= 0 with k * k <= limit (limit >= 0), exact despite sqrt rounding.
int floorSqrt(double limit) {
  int k = static_cast<int>(std::floor(std::sqrt(limit)));
  while (static_cast<double>(k + 1) * (k + 1) <= limit) ++k;
  while (k > 0 && static_cast<double>(k) * k > limit) --k;
  return k;
}

// Exact disk of cell centres: row offset dy (|dy| <= R) holds the offsets |dx| <= half[|dy|],
// i.e. dx^2 + dy^2 <= (r / res)^2 (with kDiskRadiusSlack). half.size() == R + 1.
std::vector<int> diskHalfWidths(double radius_cells) {
  const double limit = radius_cells * radius_cells * (1.0 + kDiskRadiusSlack);
  const int r = floorSqrt(limit);
  std::vector<int> half(r + 1);
  for (int dy = 0; dy <= r; ++dy) half[dy] = floorSqrt(limit - static_cast<double>(dy) * dy);
  return half;
}

void requireLayerMatchesGeometry(const ElevationMap& map, const char* source) {
  map.geometry().validate(source);
  TERRANAV_REQUIRE(map.elevation().rows() == map.sizeX() && map.elevation().cols() == map.sizeY(),
                   source, "elevation", "layer size differs from the map geometry",
                   toText(map.elevation().rows()) + "x" + toText(map.elevation().cols()));
}

// Sums over the cells of one disk, coordinates u = ix' - ix, v = iy' - iy in cells.
struct DiskMoments {
  double n = 0, su = 0, sv = 0, suu = 0, suv = 0, svv = 0, sz = 0, suz = 0, svz = 0, szz = 0;
};

// Least-squares plane z = a u + b v + c from the moments (u, v in cells; centred normal
// equations). Returns false for fewer than 3 points or collinear points.
bool fitFromMoments(const DiskMoments& m, double resolution, double& slope_rad,
                    double& roughness_m) {
  if (m.n < 3.0) return false;
  const double inv_n = 1.0 / m.n;
  const double cuu = m.suu - m.su * m.su * inv_n;
  const double cvv = m.svv - m.sv * m.sv * inv_n;
  const double cuv = m.suv - m.su * m.sv * inv_n;
  const double cuz = m.suz - m.su * m.sz * inv_n;
  const double cvz = m.svz - m.sv * m.sz * inv_n;
  const double czz = m.szz - m.sz * m.sz * inv_n;
  const double det = cuu * cvv - cuv * cuv;
  // Integer coordinates: n^2 det is an integer, so non-collinear points give n^2 det >= 1.
  if (det * m.n * m.n < 0.5) return false;
  const double a = (cvv * cuz - cuv * cvz) / det;
  const double b = (cuu * cvz - cuv * cuz) / det;
  const double sse = std::max(0.0, czz - a * cuz - b * cvz);
  // Paper, Slope-Roughness: slope = arccos(1 / sqrt(a^2 + b^2 + 1)) = atan(|(a, b)|) with a, b
  // per metre; sigma^2 = 1/|B| sum (a x + b y + c - z)^2 / (a^2 + b^2 + 1).
  const double g2 = (a * a + b * b) / (resolution * resolution);
  slope_rad = std::atan(std::sqrt(g2));
  roughness_m = std::sqrt(sse * inv_n / (1.0 + g2));
  return true;
}

// Per-row prefix sums (row iy at offset iy * (nx + 1), entry 0 is 0) of the moments of the known
// cells; z is offset by z_ref so the z^2 sums stay small.
struct RowPrefixSums {
  int nx = 0, ny = 0;
  std::vector<double> z, xz, zz;  // z, ix z, z^2
  std::vector<double> n, x, xx;   // known count, ix, ix^2 (only with known_moments)
  std::vector<int> unknown;       // unknown count (only when the map has unknown cells)
  bool known_moments = false;
  bool has_unknown = false;

  void build(const Eigen::MatrixXf& elevation, double z_ref, bool with_unknown,
             bool with_known_moments) {
    nx = static_cast<int>(elevation.rows());
    ny = static_cast<int>(elevation.cols());
    has_unknown = with_unknown;
    known_moments = with_known_moments;
    const std::size_t size = static_cast<std::size_t>(nx + 1) * ny;
    z.assign(size, 0.0);
    xz.assign(size, 0.0);
    zz.assign(size, 0.0);
    n.assign(known_moments ? size : 0, 0.0);
    x.assign(known_moments ? size : 0, 0.0);
    xx.assign(known_moments ? size : 0, 0.0);
    unknown.assign(has_unknown ? size : 0, 0);
    for (int iy = 0; iy < ny; ++iy) {
      const float* row = elevation.data() + static_cast<std::size_t>(iy) * nx;
      const std::size_t base = static_cast<std::size_t>(iy) * (nx + 1);
      double sz = 0, sxz = 0, szz = 0, sn = 0, sx = 0, sxx = 0;
      int su = 0;
      for (int ix = 0; ix < nx; ++ix) {
        const float value = row[ix];
        if (std::isnan(value)) {
          ++su;
        } else {
          const double dz = static_cast<double>(value) - z_ref;
          sz += dz;
          sxz += ix * dz;
          szz += dz * dz;
          sn += 1.0;
          sx += ix;
          sxx += static_cast<double>(ix) * ix;
        }
        const std::size_t k = base + ix + 1;
        z[k] = sz;
        xz[k] = sxz;
        zz[k] = szz;
        if (known_moments) {
          n[k] = sn;
          x[k] = sx;
          xx[k] = sxx;
        }
        if (has_unknown) unknown[k] = su;
      }
    }
  }

  // Unknown cells in the disk around (ix, iy).
  int unknownInDisk(int ix, int iy, const std::vector<int>& half) const {
    if (!has_unknown) return 0;
    const int r = static_cast<int>(half.size()) - 1;
    int count = 0;
    for (int dy = std::max(-r, -iy); dy <= std::min(r, ny - 1 - iy); ++dy) {
      const int w = half[std::abs(dy)];
      const std::size_t base = static_cast<std::size_t>(iy + dy) * (nx + 1);
      count += unknown[base + std::min(ix + w, nx - 1) + 1] - unknown[base + std::max(ix - w, 0)];
    }
    return count;
  }

  // Moments of the disk around (ix, iy), clipped to the map. Without known_moments every cell of
  // the disk is known (the caller checked), so the x moments follow from the segment bounds.
  DiskMoments momentsInDisk(int ix, int iy, const std::vector<int>& half) const {
    const int r = static_cast<int>(half.size()) - 1;
    double sn = 0, sx = 0, sxx = 0, sv = 0, svv = 0, sxv = 0, sz = 0, sxz = 0, szz = 0, svz = 0;
    for (int dy = std::max(-r, -iy); dy <= std::min(r, ny - 1 - iy); ++dy) {
      const int w = half[std::abs(dy)];
      const int s = std::max(ix - w, 0);
      const int e = std::min(ix + w, nx - 1) + 1;  // segment [s, e)
      const std::size_t base = static_cast<std::size_t>(iy + dy) * (nx + 1);
      double rn, rx, rxx;
      if (known_moments) {
        rn = n[base + e] - n[base + s];
        rx = x[base + e] - x[base + s];
        rxx = xx[base + e] - xx[base + s];
      } else {
        // sum_{k=s}^{e-1} k and k^2 in closed form.
        const auto squares = [](double k) { return k * (k + 1.0) * (2.0 * k + 1.0) / 6.0; };
        rn = e - s;
        rx = 0.5 * (s + e - 1.0) * (e - s);
        rxx = squares(e - 1.0) - squares(s - 1.0);
      }
      const double rz = z[base + e] - z[base + s];
      sn += rn;
      sx += rx;
      sxx += rxx;
      sv += dy * rn;
      svv += static_cast<double>(dy) * dy * rn;
      sxv += dy * rx;
      sz += rz;
      sxz += xz[base + e] - xz[base + s];
      szz += zz[base + e] - zz[base + s];
      svz += dy * rz;
    }
    // Shift x from map indices to u = ix' - ix.
    DiskMoments m;
    m.n = sn;
    m.su = sx - ix * sn;
    m.suu = sxx - 2.0 * ix * sx + static_cast<double>(ix) * ix * sn;
    m.sv = sv;
    m.svv = svv;
    m.suv = sxv - ix * sv;
    m.sz = sz;
    m.suz = sxz - ix * sz;
    m.svz = svz;
    m.szz = szz;
    return m;
  }
};

}  // namespace

void TerrainAnalysisParams::validate(const char* source) const {
  TERRANAV_REQUIRE(std::isfinite(footprint_radius_m) && footprint_radius_m > 0.0, source,
                   "footprint_radius_m", "must be a positive number of metres",
                   toText(footprint_radius_m));
  TERRANAV_REQUIRE(std::isfinite(sock_delta_m) && sock_delta_m > 0.0, source, "sock_delta_m",
                   "must be a positive number of metres", toText(sock_delta_m));
  TERRANAV_REQUIRE(std::isfinite(sock_lambda) && sock_lambda > 0.0, source, "sock_lambda",
                   "must be a positive finite number", toText(sock_lambda));
  TERRANAV_REQUIRE(std::isfinite(sock_alpha) && sock_alpha >= 0.0 && sock_alpha <= 1.0, source,
                   "sock_alpha", "must lie in [0, 1]", toText(sock_alpha));
}

int TerrainAnalysisParams::sockDeltaCells(double resolution) const {
  return std::max(1, static_cast<int>(std::lround(sock_delta_m / resolution)));
}

void computePlaneFitLayers(const ElevationMap& map, const TerrainAnalysisParams& params,
                           Eigen::MatrixXf& slope_rad, Eigen::MatrixXf& roughness_m) {
  params.validate();
  requireLayerMatchesGeometry(map, "plane fit");
  const int nx = map.sizeX();
  const int ny = map.sizeY();
  const double res = map.resolution();
  slope_rad.setConstant(nx, ny, kNaNf);
  roughness_m.setConstant(nx, ny, kNaNf);
  const auto range = map.heightRange();
  if (!range) return;

  const std::vector<int> half = diskHalfWidths(params.radiusCells(res));
  const int r = static_cast<int>(half.size()) - 1;
  const bool has_unknown = map.knownCount() < map.geometry().cellCount();
  const bool allow_unknown = params.unknown_is_traversable;
  RowPrefixSums prefix;
  prefix.build(map.elevation(), 0.5 * (static_cast<double>(range->first) + range->second),
               has_unknown, has_unknown && allow_unknown);

  // Full-disk constants: with u, v relative to the centre, sum u = sum v = sum u v = 0 and
  // sum u^2 = sum v^2 = q, so the normal equations decouple: a = sum u z / q, b = sum v z / q,
  // c = sum z / n, and the residual sum of squares is sum z^2 - a sum u z - b sum v z - c sum z.
  double disk_n = 0.0, disk_q = 0.0;
  for (int dy = -r; dy <= r; ++dy)
    for (int dx = -half[std::abs(dy)]; dx <= half[std::abs(dy)]; ++dx) {
      disk_n += 1.0;
      disk_q += static_cast<double>(dx) * dx;
    }
  const bool fast_disk = disk_n >= 3.0 && disk_q > 0.0;
  const double inv_q = fast_disk ? 1.0 / disk_q : 0.0;
  const double inv_n = 1.0 / disk_n;
  const double inv_res2 = 1.0 / (res * res);

  // Cells whose disk lies inside the map in x: [r, nx - r); accumulators for one output row.
  const int mid_begin = r;
  const int mid_end = std::max(r, nx - r);
  std::vector<double> acc_z(nx), acc_xz(nx), acc_zz(nx), acc_vz(nx);
  std::vector<int> acc_unknown(has_unknown ? nx : 0);

  const auto fitGeneric = [&](int ix, int iy) {
    if (has_unknown && !allow_unknown && prefix.unknownInDisk(ix, iy, half) > 0) return;
    double slope = 0.0, rough = 0.0;
    if (fitFromMoments(prefix.momentsInDisk(ix, iy, half), res, slope, rough)) {
      slope_rad(ix, iy) = static_cast<float>(slope);
      roughness_m(ix, iy) = static_cast<float>(rough);
    }
  };

  for (int iy = 0; iy < ny; ++iy) {
    const bool full_rows = fast_disk && iy >= r && iy + r < ny && mid_end > mid_begin;
    if (!full_rows) {
      for (int ix = 0; ix < nx; ++ix) fitGeneric(ix, iy);
      continue;
    }
    for (int ix = 0; ix < mid_begin; ++ix) fitGeneric(ix, iy);
    for (int ix = mid_end; ix < nx; ++ix) fitGeneric(ix, iy);

    // Sum the disk's row segments [ix - w, ix + w] for all interior ix at once (contiguous,
    // vectorisable): O(r) prefix-sum differences per cell, no loop over the disk's cells.
    double* az = acc_z.data();
    double* axz = acc_xz.data();
    double* azz = acc_zz.data();
    double* avz = acc_vz.data();
    std::fill(az + mid_begin, az + mid_end, 0.0);
    std::fill(axz + mid_begin, axz + mid_end, 0.0);
    std::fill(azz + mid_begin, azz + mid_end, 0.0);
    std::fill(avz + mid_begin, avz + mid_end, 0.0);
    if (has_unknown) std::fill(acc_unknown.begin() + mid_begin, acc_unknown.begin() + mid_end, 0);
    for (int dy = -r; dy <= r; ++dy) {
      const int w = half[std::abs(dy)];
      const std::size_t base = static_cast<std::size_t>(iy + dy) * (nx + 1);
      const double* pz = prefix.z.data() + base;
      const double* pxz = prefix.xz.data() + base;
      const double* pzz = prefix.zz.data() + base;
      const double fdy = dy;
      for (int ix = mid_begin; ix < mid_end; ++ix) {
        const double rz = pz[ix + w + 1] - pz[ix - w];
        az[ix] += rz;
        avz[ix] += fdy * rz;
        axz[ix] += pxz[ix + w + 1] - pxz[ix - w];
        azz[ix] += pzz[ix + w + 1] - pzz[ix - w];
      }
      if (has_unknown) {
        const int* pu = prefix.unknown.data() + base;
        int* au = acc_unknown.data();
        for (int ix = mid_begin; ix < mid_end; ++ix) au[ix] += pu[ix + w + 1] - pu[ix - w];
      }
    }
    float* slope_col = slope_rad.data() + static_cast<std::size_t>(iy) * nx;
    float* rough_col = roughness_m.data() + static_cast<std::size_t>(iy) * nx;
    for (int ix = mid_begin; ix < mid_end; ++ix) {
      const double sz = az[ix];
      const double suz = axz[ix] - ix * sz;
      const double svz = avz[ix];
      const double a = suz * inv_q;
      const double b = svz * inv_q;
      const double sse = std::max(0.0, azz[ix] - a * suz - b * svz - sz * sz * inv_n);
      const double g2 = (a * a + b * b) * inv_res2;
      slope_col[ix] = static_cast<float>(std::atan(std::sqrt(g2)));
      rough_col[ix] = static_cast<float>(std::sqrt(sse * inv_n / (1.0 + g2)));
    }
    if (has_unknown) {
      // Disks holding unknown cells: NaN, or a fit over their known cells only.
      for (int ix = mid_begin; ix < mid_end; ++ix) {
        if (acc_unknown[ix] == 0) continue;
        slope_col[ix] = kNaNf;
        rough_col[ix] = kNaNf;
        if (allow_unknown) fitGeneric(ix, iy);
      }
    }
  }
}

void computeSockLayers(const ElevationMap& map, const TerrainAnalysisParams& params,
                       Eigen::MatrixXf& sock_score, Eigen::MatrixXf& traversability,
                       MaskLayer& traversable) {
  params.validate();
  requireLayerMatchesGeometry(map, "Sock traversability");
  const int nx = map.sizeX();
  const int ny = map.sizeY();
  const double res = map.resolution();
  const int delta = params.sockDeltaCells(res);
  const double alpha = params.sock_alpha;
  const double lambda = params.sock_lambda;
  const std::uint8_t unknown_value = params.unknown_is_traversable ? 1 : 0;
  sock_score.resize(nx, ny);
  traversability.resize(nx, ny);
  traversable.resize(nx, ny);
  const Eigen::MatrixXf& z = map.elevation();
  const float just_above_half = std::nextafter(0.5f, 1.0f);
  for (int iy = 0; iy < ny; ++iy) {
    const int y_lo = std::max(iy - delta, 0);
    const int y_hi = std::min(iy + delta, ny - 1);
    for (int ix = 0; ix < nx; ++ix) {
      const int x_lo = std::max(ix - delta, 0);
      const int x_hi = std::min(ix + delta, nx - 1);
      const float z_c = z(ix, iy);
      const float z_l = z(x_lo, iy), z_r = z(x_hi, iy);
      const float z_d = z(ix, y_lo), z_u = z(ix, y_hi);
      if (std::isnan(z_c) || std::isnan(z_l) || std::isnan(z_r) || std::isnan(z_d) ||
          std::isnan(z_u)) {
        sock_score(ix, iy) = kNaNf;
        traversability(ix, iy) = kNaNf;
        traversable(ix, iy) = unknown_value;
        continue;
      }
      // Paper: S_h = |z(i, j + D) - z(i, j - D)| / (2 D eps), S_v likewise along the other
      // axis; here the denominator is the actual distance (one-sided at the border) and a map
      // one cell wide along an axis has no difference along it (0).
      const double s_h =
          x_hi > x_lo ? std::abs(static_cast<double>(z_r) - z_l) / ((x_hi - x_lo) * res) : 0.0;
      const double s_v =
          y_hi > y_lo ? std::abs(static_cast<double>(z_u) - z_d) / ((y_hi - y_lo) * res) : 0.0;
      const double s = alpha * s_h + (1.0 - alpha) * s_v;
      const double p = std::exp(-lambda * s);
      const bool free = p > 0.5;
      // Keep the stored float p on the same side of 0.5 as the mask.
      float p_f = static_cast<float>(p);
      p_f = free ? std::max(p_f, just_above_half) : std::min(p_f, 0.5f);
      sock_score(ix, iy) = static_cast<float>(s);
      traversability(ix, iy) = p_f;
      traversable(ix, iy) = free ? 1 : 0;
    }
  }
}

void computeStepHeightLayer(const ElevationMap& map, const TerrainAnalysisParams& params,
                            Eigen::MatrixXf& step_height_m) {
  params.validate();
  requireLayerMatchesGeometry(map, "step height");
  const int nx = map.sizeX();
  const int ny = map.sizeY();
  step_height_m.resize(nx, ny);
  const std::vector<int> half = diskHalfWidths(params.radiusCells(map.resolution()));
  const int r = static_cast<int>(half.size()) - 1;
  const int widths = half[0] + 1;  // half-widths 0..half[0] (half[0] = r)
  const float lowest = -std::numeric_limits<float>::infinity();
  const float highest = std::numeric_limits<float>::infinity();

  // Ring of the 2r + 1 input rows an output row needs; for each, the sliding max and min over
  // [ix - w, ix + w] (clipped) for every half-width w, built as
  // M_w[ix] = max(M_{w-1}[ix - 1], M_{w-1}[ix + 1]) (indices clamped to the row): one max per
  // width and cell. Unknown cells enter as -inf (max) and +inf (min).
  const int slots = 2 * r + 1;
  const std::size_t row_stride = static_cast<std::size_t>(nx) * widths;
  std::vector<float> ring_max(row_stride * slots), ring_min(row_stride * slots);
  std::vector<float> out_max(nx), out_min(nx);
  const auto buildRow = [&](int iy) {
    float* mx = ring_max.data() + row_stride * (iy % slots);
    float* mn = ring_min.data() + row_stride * (iy % slots);
    const float* z = map.elevation().data() + static_cast<std::size_t>(iy) * nx;
    for (int ix = 0; ix < nx; ++ix) {
      const bool known = !std::isnan(z[ix]);
      mx[ix] = known ? z[ix] : lowest;
      mn[ix] = known ? z[ix] : highest;
    }
    for (int w = 1; w < widths; ++w) {
      const float* pmx = mx + static_cast<std::size_t>(w - 1) * nx;
      const float* pmn = mn + static_cast<std::size_t>(w - 1) * nx;
      float* cmx = mx + static_cast<std::size_t>(w) * nx;
      float* cmn = mn + static_cast<std::size_t>(w) * nx;
      if (nx == 1) {
        cmx[0] = pmx[0];
        cmn[0] = pmn[0];
        continue;
      }
      // The centre term matters for w == 1 only (M_0 is the row itself); for w >= 2 it is a
      // subset of the two neighbours' windows.
      cmx[0] = std::max(pmx[0], pmx[1]);
      cmn[0] = std::min(pmn[0], pmn[1]);
      for (int ix = 1; ix + 1 < nx; ++ix) {
        cmx[ix] = std::max(std::max(pmx[ix - 1], pmx[ix]), pmx[ix + 1]);
        cmn[ix] = std::min(std::min(pmn[ix - 1], pmn[ix]), pmn[ix + 1]);
      }
      cmx[nx - 1] = std::max(pmx[nx - 2], pmx[nx - 1]);
      cmn[nx - 1] = std::min(pmn[nx - 2], pmn[nx - 1]);
    }
  };

  int built = 0;  // rows [0, built) are in the ring
  for (int iy = 0; iy < ny; ++iy) {
    for (; built <= std::min(iy + r, ny - 1); ++built) buildRow(built);
    std::fill(out_max.begin(), out_max.end(), lowest);
    std::fill(out_min.begin(), out_min.end(), highest);
    for (int dy = std::max(-r, -iy); dy <= std::min(r, ny - 1 - iy); ++dy) {
      const std::size_t offset =
          row_stride * ((iy + dy) % slots) + static_cast<std::size_t>(half[std::abs(dy)]) * nx;
      const float* mx = ring_max.data() + offset;
      const float* mn = ring_min.data() + offset;
      float* omx = out_max.data();
      float* omn = out_min.data();
      for (int ix = 0; ix < nx; ++ix) {
        omx[ix] = std::max(omx[ix], mx[ix]);
        omn[ix] = std::min(omn[ix], mn[ix]);
      }
    }
    float* col = step_height_m.data() + static_cast<std::size_t>(iy) * nx;
    for (int ix = 0; ix < nx; ++ix)
      col[ix] = out_max[ix] == lowest ? kNaNf : out_max[ix] - out_min[ix];
  }
}

Eigen::MatrixXf distanceToBlocked(const MaskLayer& free_mask, double resolution) {
  TERRANAV_REQUIRE(std::isfinite(resolution) && resolution > 0.0, "distance transform",
                   "resolution", "must be a positive number of metres", toText(resolution));
  const int nx = static_cast<int>(free_mask.rows());
  const int ny = static_cast<int>(free_mask.cols());
  Eigen::MatrixXf out(nx, ny);
  if (nx == 0 || ny == 0) return out;

  // Pass 1, along y for all columns at once (memory runs along x): g = |iy - nearest blocked
  // iy'| in the same column, kFar when the column has none.
  const int k_far = nx + ny + 2;
  std::vector<int> g(static_cast<std::size_t>(nx) * ny);
  const std::uint8_t* mask = free_mask.data();
  for (int ix = 0; ix < nx; ++ix) g[ix] = mask[ix] == 0 ? 0 : k_far;
  for (int iy = 1; iy < ny; ++iy) {
    const std::uint8_t* m = mask + static_cast<std::size_t>(iy) * nx;
    const int* prev = g.data() + static_cast<std::size_t>(iy - 1) * nx;
    int* cur = g.data() + static_cast<std::size_t>(iy) * nx;
    for (int ix = 0; ix < nx; ++ix) cur[ix] = m[ix] == 0 ? 0 : std::min(prev[ix] + 1, k_far);
  }
  for (int iy = ny - 2; iy >= 0; --iy) {
    const int* next = g.data() + static_cast<std::size_t>(iy + 1) * nx;
    int* cur = g.data() + static_cast<std::size_t>(iy) * nx;
    for (int ix = 0; ix < nx; ++ix) cur[ix] = std::min(cur[ix], next[ix] + 1);
  }

  // Pass 2, along x per row: lower envelope of the parabolas (ix - q)^2 + g(q)^2
  // (Felzenszwalb and Huttenlocher 2012), linear in the row length.
  std::vector<double> f(nx), bound(nx + 1);
  std::vector<int> vertex(nx);
  for (int iy = 0; iy < ny; ++iy) {
    const int* grow = g.data() + static_cast<std::size_t>(iy) * nx;
    float* orow = out.data() + static_cast<std::size_t>(iy) * nx;
    int k = -1;
    for (int q = 0; q < nx; ++q) {
      if (grow[q] >= k_far) continue;  // no parabola: nothing blocked in this column
      f[q] = static_cast<double>(grow[q]) * grow[q];
      if (k < 0) {
        k = 0;
        vertex[0] = q;
        bound[0] = -kInf;
        bound[1] = kInf;
        continue;
      }
      double s;
      while (true) {
        const int v = vertex[k];
        s = ((f[q] + static_cast<double>(q) * q) - (f[v] + static_cast<double>(v) * v)) /
            (2.0 * (q - v));
        if (s > bound[k]) break;
        --k;  // bound[0] is -inf, so k stays >= 0
      }
      ++k;
      vertex[k] = q;
      bound[k] = s;
      bound[k + 1] = kInf;
    }
    if (k < 0) {
      std::fill(orow, orow + nx, std::numeric_limits<float>::infinity());
      continue;
    }
    int j = 0;
    for (int q = 0; q < nx; ++q) {
      while (bound[j + 1] < q) ++j;
      const double dq = q - vertex[j];
      orow[q] = static_cast<float>(std::sqrt(dq * dq + f[vertex[j]]) * resolution);
    }
  }
  return out;
}

TerrainLayers analyzeTerrain(const ElevationMap& map, const TerrainAnalysisParams& params) {
  params.validate();
  requireLayerMatchesGeometry(map, "terrain analysis");
  TerrainLayers layers;
  layers.geometry = map.geometry();
  layers.params = params;
  computePlaneFitLayers(map, params, layers.slope_rad, layers.roughness_m);
  computeSockLayers(map, params, layers.sock_score, layers.traversability, layers.traversable);
  layers.distance_to_untraversable_m = distanceToBlocked(layers.traversable, map.resolution());
  computeStepHeightLayer(map, params, layers.step_height_m);
  return layers;
}

PlaneFit referencePlaneFit(const ElevationMap& map, const Eigen::Vector2d& center, double radius_m,
                           bool allow_unknown) {
  PlaneFit fit;
  if (!(std::isfinite(radius_m) && radius_m > 0.0) || map.sizeX() == 0 || map.sizeY() == 0)
    return fit;
  const GridGeometry& geo = map.geometry();
  const double limit = radius_m * radius_m * (1.0 + kDiskRadiusSlack);
  // Bounding box of the disk in cells, clipped to the map.
  const Eigen::Vector2d q0 = (center - geo.origin) / geo.resolution;
  const double rc = radius_m / geo.resolution;
  const int x0 = std::max(0, static_cast<int>(std::floor(q0.x() - rc - 1.0)));
  const int x1 = std::min(geo.size_x - 1, static_cast<int>(std::ceil(q0.x() + rc + 1.0)));
  const int y0 = std::max(0, static_cast<int>(std::floor(q0.y() - rc - 1.0)));
  const int y1 = std::min(geo.size_y - 1, static_cast<int>(std::ceil(q0.y() + rc + 1.0)));

  // The points of B_r: (x, y) relative to the centre, z the cell's elevation.
  std::vector<Eigen::Vector3d> points;
  for (int iy = y0; iy <= y1; ++iy)
    for (int ix = x0; ix <= x1; ++ix) {
      const Eigen::Vector2d d = geo.cellCenter({ix, iy}) - center;
      if (d.squaredNorm() > limit) continue;
      if (!map.isKnown(ix, iy)) {
        if (!allow_unknown) return fit;
        continue;
      }
      points.emplace_back(d.x(), d.y(), map.at(ix, iy));
    }
  fit.point_count = static_cast<int>(points.size());
  if (points.size() < 3) return fit;

  // Least squares (LSM) through the normal equations A^T A (a, b, c) = A^T z, A rows (x, y, 1).
  Eigen::Matrix3d ata = Eigen::Matrix3d::Zero();
  Eigen::Vector3d atz = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : points) {
    const Eigen::Vector3d row(p.x(), p.y(), 1.0);
    ata += row * row.transpose();
    atz += row * p.z();
  }
  const Eigen::FullPivLU<Eigen::Matrix3d> lu(ata);
  if (lu.rank() < 3) return fit;
  const Eigen::Vector3d abc = lu.solve(atz);
  fit.a = abc.x();
  fit.b = abc.y();
  fit.c = abc.z();
  // Paper: slope = arccos((a, b, -1) / |(a, b, -1)| . (0, 0, 1)) taken as the angle between the
  // normal line and +z; sigma = sqrt(1/|B| sum (a x + b y + c - z)^2 / (a^2 + b^2 + 1)).
  const double norm2 = fit.a * fit.a + fit.b * fit.b + 1.0;
  fit.slope_rad = std::acos(1.0 / std::sqrt(norm2));
  double sum = 0.0;
  for (const Eigen::Vector3d& p : points) {
    const double e = fit.a * p.x() + fit.b * p.y() + fit.c - p.z();
    sum += e * e / norm2;
  }
  fit.roughness_m = std::sqrt(sum / static_cast<double>(points.size()));
  fit.valid = true;
  return fit;
}

double referenceDistanceToBlocked(const MaskLayer& free_mask, const GridGeometry& geometry,
                                  const Eigen::Vector2d& center) {
  const int nx = static_cast<int>(free_mask.rows());
  const int ny = static_cast<int>(free_mask.cols());
  if (nx == 0 || ny == 0) return kInf;
  // Start at the cell containing the centre (the nearest cell when it is off the map).
  const Eigen::Vector2d q = (center - geometry.origin) / geometry.resolution;
  const int cx = std::clamp(static_cast<int>(std::floor(q.x())), 0, nx - 1);
  const int cy = std::clamp(static_cast<int>(std::floor(q.y())), 0, ny - 1);
  const Eigen::Vector2d c0 = geometry.cellCenter({cx, cy});
  const double offset = (center - c0).cwiseAbs().maxCoeff();
  const int max_ring = std::max({cx, nx - 1 - cx, cy, ny - 1 - cy});
  double best = kInf;
  for (int k = 0; k <= max_ring; ++k) {
    // Every centre of ring k is k cells from c0 along some axis: at least k res - offset away.
    if (k * geometry.resolution - offset > best) break;
    for (int iy = cy - k; iy <= cy + k; ++iy) {
      if (iy < 0 || iy >= ny) continue;
      const bool edge_row = iy == cy - k || iy == cy + k;
      const int step = edge_row ? 1 : 2 * k;
      for (int ix = cx - k; ix <= cx + k; ix += std::max(step, 1)) {
        if (ix < 0 || ix >= nx || free_mask(ix, iy) != 0) continue;
        best = std::min(best, (geometry.cellCenter({ix, iy}) - center).norm());
      }
    }
  }
  return best;
}

}  // namespace terranav
