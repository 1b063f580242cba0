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

// The footprint disk's half-widths, capped at the map's larger size.
std::vector<int> mapDiskHalfWidths(const ElevationMap& map, const TerrainAnalysisParams& params) {
  return diskHalfWidths(params.radiusCells(map.resolution()), std::max(map.sizeX(), map.sizeY()));
}

void requireLayerMatchesGeometry(const ElevationMap& map, const char* source) {
  map.geometry().validate(source);
  TERRANAV_REQUIRE(map.elevation().rows() == map.sizeX() && map.elevation().cols() == map.sizeY(),
                   source, "elevation", "layer size differs from the map geometry",
                   toText(map.elevation().rows()) + "x" + toText(map.elevation().cols()));
}

// atan(x) for x >= 0 without a library call or a branch, so the loops that use it vectorise:
// atan(x) = pi/4 + atan((x - 1) / (x + 1)), the argument in [-1, 1), where the
// Abramowitz-Stegun 4.4.49 polynomial holds (|error| <= 2e-8 rad).
template <typename T>
T atanNonNegative(const T& x) {
  const T t = (x - 1.0) / (x + 1.0);
  const T t2 = t * t;
  T p = 0.0028662257 * t2 - 0.0161657367;
  p = p * t2 + 0.0429096138;
  p = p * t2 - 0.0752896400;
  p = p * t2 + 0.1065626393;
  p = p * t2 - 0.1420889944;
  p = p * t2 + 0.1999355085;
  p = p * t2 - 0.3333314528;
  p = p * t2 + 1.0;
  return 0.78539816339744830962 + t * p;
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
  slope_rad = atanNonNegative(std::sqrt(g2));
  roughness_m = std::sqrt(sse * inv_n / (1.0 + g2));
  return true;
}

// Per-row prefix sums of the moments of the known cells, kept for the 2r + 1 rows that one output
// row's disks cover (a ring indexed by row % slots). Entry k of a row is the sum over cells
// [0, k); each row is padded with r entries either side (0 on the left, the row total on the
// right), so a segment [ix - w, ix + w] clipped to the map is always P[ix + w + 1] - P[ix - w].
// z is offset by z_ref so the z^2 sums stay small.
class RowPrefixRing {
 public:
  RowPrefixRing(const Eigen::MatrixXf& elevation, int slots, int pad, double z_ref,
                bool has_unknown, bool known_moments)
      : elevation_(elevation),
        nx_(static_cast<int>(elevation.rows())),
        ny_(static_cast<int>(elevation.cols())),
        slots_(slots),
        pad_(pad),
        stride_(static_cast<std::size_t>(nx_) + 1 + 2 * static_cast<std::size_t>(pad)),
        z_ref_(z_ref),
        has_unknown_(has_unknown),
        known_moments_(known_moments) {
    const std::size_t size = stride_ * slots_;
    z_.resize(size);
    xz_.resize(size);
    zz_.resize(size);
    if (known_moments_) {
      n_.resize(size);
      x_.resize(size);
      xx_.resize(size);
    }
    if (has_unknown_) unknown_.resize(size);
  }

  // Fills row iy's slot (overwriting row iy - slots).
  void build(int iy) {
    const float* row = elevation_.data() + static_cast<std::size_t>(iy) * nx_;
    const std::size_t base = offset(iy);
    double* pz = z_.data() + base;
    double* pxz = xz_.data() + base;
    double* pzz = zz_.data() + base;
    double sz = 0, sxz = 0, szz = 0;
    if (!has_unknown_) {
      for (int ix = 0; ix < nx_; ++ix) {
        const double dz = static_cast<double>(row[ix]) - z_ref_;
        sz += dz;
        sxz += ix * dz;
        szz += dz * dz;
        pz[ix + 1] = sz;
        pxz[ix + 1] = sxz;
        pzz[ix + 1] = szz;
      }
    } else {
      int* pu = unknown_.data() + base;
      int su = 0;
      double sn = 0, sx = 0, sxx = 0;
      for (int ix = 0; ix < nx_; ++ix) {
        const bool known = !std::isnan(row[ix]);
        const double dz = known ? static_cast<double>(row[ix]) - z_ref_ : 0.0;
        su += known ? 0 : 1;
        sz += dz;
        sxz += ix * dz;
        szz += dz * dz;
        pz[ix + 1] = sz;
        pxz[ix + 1] = sxz;
        pzz[ix + 1] = szz;
        pu[ix + 1] = su;
        if (known_moments_) {
          sn += known ? 1.0 : 0.0;
          sx += known ? ix : 0.0;
          sxx += known ? static_cast<double>(ix) * ix : 0.0;
          n_[base + ix + 1] = sn;
          x_[base + ix + 1] = sx;
          xx_[base + ix + 1] = sxx;
        }
      }
      padRow(unknown_, base);
      if (known_moments_) {
        padRow(n_, base);
        padRow(x_, base);
        padRow(xx_, base);
      }
    }
    padRow(z_, base);
    padRow(xz_, base);
    padRow(zz_, base);
  }

  const double* z(int iy) const { return z_.data() + offset(iy); }
  const double* xz(int iy) const { return xz_.data() + offset(iy); }
  const double* zz(int iy) const { return zz_.data() + offset(iy); }
  const int* unknown(int iy) const { return unknown_.data() + offset(iy); }

  // Unknown cells in the disk around (ix, iy); its rows must be in the ring.
  int unknownInDisk(int ix, int iy, const std::vector<int>& half) const {
    if (!has_unknown_) return 0;
    const int r = static_cast<int>(half.size()) - 1;
    int count = 0;
    for (int dy = std::max(-r, -iy); dy <= std::min(r, ny_ - 1 - iy); ++dy) {
      const int w = half[std::abs(dy)];
      const int* pu = unknown(iy + dy);
      count += pu[std::min(ix + w, nx_ - 1) + 1] - pu[std::max(ix - w, 0)];
    }
    return count;
  }

  // Moments of the disk around (ix, iy), clipped to the map; its rows must be in the ring.
  // Without known moments every cell of the disk is known (the caller checked), so the x moments
  // follow from the segment bounds.
  DiskMoments momentsInDisk(int ix, int iy, const std::vector<int>& half) const {
    const int r = static_cast<int>(half.size()) - 1;
    double sn = 0, sx = 0, sxx = 0, sv = 0, svv = 0, sxv = 0, sz = 0, sxz = 0, szz = 0, svz = 0;
    for (int dy = std::max(-r, -iy); dy <= std::min(r, ny_ - 1 - iy); ++dy) {
      const int w = half[std::abs(dy)];
      const int s = std::max(ix - w, 0);
      const int e = std::min(ix + w, nx_ - 1) + 1;  // segment [s, e)
      const std::size_t base = offset(iy + dy);
      double rn, rx, rxx;
      if (known_moments_) {
        rn = n_[base + e] - n_[base + s];
        rx = x_[base + e] - x_[base + s];
        rxx = xx_[base + e] - xx_[base + s];
      } else {
        segmentMoments(s, e, rn, rx, rxx);
      }
      const double rz = z_[base + e] - z_[base + s];
      sn += rn;
      sx += rx;
      sxx += rxx;
      sv += dy * rn;
      svv += static_cast<double>(dy) * dy * rn;
      sxv += dy * rx;
      sz += rz;
      sxz += xz_[base + e] - xz_[base + s];
      szz += zz_[base + e] - zz_[base + s];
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

  // Count, sum k and sum k^2 over the integers k in [s, e), in closed form.
  static void segmentMoments(int s, int e, double& n, double& sum, double& sum_sq) {
    const auto squares = [](double k) { return k * (k + 1.0) * (2.0 * k + 1.0) / 6.0; };
    n = e - s;
    sum = 0.5 * (s + e - 1.0) * (e - s);
    sum_sq = squares(e - 1.0) - squares(s - 1.0);
  }

 private:
  std::size_t offset(int iy) const {
    return static_cast<std::size_t>(iy % slots_) * stride_ + static_cast<std::size_t>(pad_);
  }
  // Left padding 0 (with entry 0), right padding the row total.
  template <typename T>
  void padRow(std::vector<T>& prefix, std::size_t base) const {
    T* p = prefix.data() + base;
    std::fill(p - pad_, p + 1, T(0));
    std::fill(p + nx_ + 1, p + nx_ + 1 + pad_, p[nx_]);
  }

  const Eigen::MatrixXf& elevation_;
  int nx_, ny_, slots_, pad_;
  std::size_t stride_;
  double z_ref_;
  bool has_unknown_, known_moments_;
  std::vector<double> z_, xz_, zz_;  // z, ix z, z^2
  std::vector<double> n_, x_, xx_;   // known count, ix, ix^2 (only with known moments)
  std::vector<int> unknown_;         // unknown count (only when the map has unknown cells)
};

// Known-cell count and elevation range in one pass over the map.
struct ElevationSummary {
  long known = 0;
  double min = 0.0, max = 0.0;
};

ElevationSummary summarize(const Eigen::MatrixXf& elevation) {
  ElevationSummary s;
  float lo = std::numeric_limits<float>::infinity(), hi = -lo;
  const float* z = elevation.data();
  const long size = static_cast<long>(elevation.size());
  long unknown = 0;
  for (long i = 0; i < size; ++i) {
    const bool known = !std::isnan(z[i]);
    unknown += known ? 0 : 1;
    lo = known ? std::min(lo, z[i]) : lo;
    hi = known ? std::max(hi, z[i]) : hi;
  }
  s.known = size - unknown;
  s.min = lo;
  s.max = hi;
  return s;
}

// Adds one disk row's unknown-cell counts to the cells [begin, end) (vectorised).
void accumulateUnknownRow(const int* __restrict pu, int w, int begin, int end, int* __restrict au) {
  for (int ix = begin; ix < end; ++ix) au[ix] += pu[ix + w + 1] - pu[ix - w];
}

// Geometry of the disks of one output row whose disk rows dy_lo..dy_hi lie in the map (clipped
// at the y borders, and in x at the ends of the row): per ix the cell count n and the sums of
// u, v, u^2, u v, v^2 (u, v in cells relative to the disk's centre), as if every cell were known.
struct RowDiskGeometry {
  int dy_lo = 1, dy_hi = 0;  // empty until computed
  std::vector<double> n, su, sv, suu, suv, svv;

  void compute(int nx, const std::vector<int>& half, int lo, int hi) {
    dy_lo = lo;
    dy_hi = hi;
    for (std::vector<double>* v : {&n, &su, &sv, &suu, &suv, &svv}) v->assign(nx, 0.0);
    for (int ix = 0; ix < nx; ++ix)
      for (int dy = lo; dy <= hi; ++dy) {
        const int w = half[std::abs(dy)];
        double rn, rx, rxx;
        RowPrefixRing::segmentMoments(std::max(ix - w, 0), std::min(ix + w, nx - 1) + 1, rn, rx,
                                      rxx);
        const double ru = rx - ix * rn;
        n[ix] += rn;
        su[ix] += ru;
        sv[ix] += dy * rn;
        suu[ix] += rxx - 2.0 * ix * rx + static_cast<double>(ix) * ix * rn;
        suv[ix] += dy * ru;
        svv[ix] += static_cast<double>(dy) * dy * rn;
      }
  }
};

// Slope and roughness of kDiskBlock consecutive cells [ix0, ix0 + block) of one output row whose
// disks are fully known. rows_*[k] point at the padded prefix sums of disk row dy = geo.dy_lo + k,
// half[|dy|] is that row's half-width. Each disk row adds P[ix + w + 1] - P[ix - w]: O(r)
// differences per cell, no loop over the disk's cells; the block's sums stay in registers
// (fixed-size Eigen arrays vectorise, sqrt included).
constexpr int kDiskBlock = 8;
void fitDiskBlock(const double* const* rows_z, const double* const* rows_xz,
                  const double* const* rows_zz, const std::vector<int>& half,
                  const RowDiskGeometry& geo, int ix0, double inv_res2, float* slope,
                  float* rough) {
  using Block = Eigen::Array<double, kDiskBlock, 1>;
  using BlockMap = Eigen::Map<const Block>;
  Block sz = Block::Zero(), sxz = Block::Zero(), szz = Block::Zero(), svz = Block::Zero();
  for (int dy = geo.dy_lo; dy <= geo.dy_hi; ++dy) {
    const int k = dy - geo.dy_lo;
    const int w = half[std::abs(dy)];
    const double* pz = rows_z[k] + ix0;
    const double* pxz = rows_xz[k] + ix0;
    const double* pzz = rows_zz[k] + ix0;
    const Block dz = BlockMap(pz + w + 1) - BlockMap(pz - w);
    sz += dz;
    svz += static_cast<double>(dy) * dz;
    sxz += BlockMap(pxz + w + 1) - BlockMap(pxz - w);
    szz += BlockMap(pzz + w + 1) - BlockMap(pzz - w);
  }
  // Centred normal equations of z = a u + b v + c (as in fitFromMoments); for a full disk
  // su = sv = suv = 0 and this reduces to a = suz / suu, b = svz / svv.
  const BlockMap n(geo.n.data() + ix0), su(geo.su.data() + ix0), sv(geo.sv.data() + ix0),
      suu(geo.suu.data() + ix0), suv(geo.suv.data() + ix0), svv(geo.svv.data() + ix0);
  const Block ix = Block::LinSpaced(ix0, ix0 + kDiskBlock - 1);
  const Block inv_n = n.inverse();
  const Block mean_z = sz * inv_n;
  const Block cuu = suu - su * su * inv_n;
  const Block cvv = svv - sv * sv * inv_n;
  const Block cuv = suv - su * sv * inv_n;
  const Block cuz = (sxz - ix * sz) - su * mean_z;
  const Block cvz = svz - sv * mean_z;
  const Block czz = szz - sz * mean_z;
  const Block inv_det = (cuu * cvv - cuv * cuv).inverse();
  const Block a = (cvv * cuz - cuv * cvz) * inv_det;
  const Block b = (cuu * cvz - cuv * cuz) * inv_det;
  const Block sse = (czz - a * cuz - b * cvz).max(0.0);
  const Block g2 = (a * a + b * b) * inv_res2;
  Eigen::Map<Eigen::Array<float, kDiskBlock, 1>>(slope + ix0) =
      atanNonNegative<Block>(g2.sqrt()).cast<float>();
  Eigen::Map<Eigen::Array<float, kDiskBlock, 1>>(rough + ix0) =
      (sse * inv_n / (1.0 + g2)).sqrt().cast<float>();
}

// Above this many floats of row ring, step height uses per-row van Herk / Gil-Werman windows.
constexpr double kStepRingMaxFloats = 1 << 20;

// Step height with one van Herk / Gil-Werman sliding max and min per disk row: the row is padded
// with w cells of -inf (max) / +inf (min) either side and cut into blocks of k = 2w + 1; with
// prefix (within block) extremes g and suffix extremes h, the window [i, i + k) has extreme
// op(h[i], g[i + k - 1]). Unknown cells enter as -inf / +inf.
void stepHeightVanHerk(const ElevationMap& map, const std::vector<int>& half,
                       Eigen::MatrixXf& step_height_m) {
  const int nx = map.sizeX();
  const int ny = map.sizeY();
  const int r = static_cast<int>(half.size()) - 1;
  const float lowest = -std::numeric_limits<float>::infinity();
  const float highest = std::numeric_limits<float>::infinity();
  const std::size_t cap = static_cast<std::size_t>(nx) + 2 * static_cast<std::size_t>(half[0]) +
                          2 * static_cast<std::size_t>(half[0]) + 2;
  std::vector<float> pad_max(cap), pad_min(cap), g_max(cap), g_min(cap), h_max(cap), h_min(cap);
  std::vector<float> out_max(nx), out_min(nx);
  for (int iy = 0; iy < ny; ++iy) {
    std::fill(out_max.begin(), out_max.end(), lowest);
    std::fill(out_min.begin(), out_min.end(), highest);
    for (int dy = std::max(-r, -iy); dy <= std::min(r, ny - 1 - iy); ++dy) {
      const int w = half[std::abs(dy)];
      const int k = 2 * w + 1;
      // Padded length rounded up to whole blocks.
      const int length = ((nx + 2 * w + k - 1) / k) * k;
      const float* z = map.elevation().data() + static_cast<std::size_t>(iy + dy) * nx;
      for (int i = 0; i < length; ++i) {
        const int ix = i - w;
        const bool inside = ix >= 0 && ix < nx && !std::isnan(z[std::clamp(ix, 0, nx - 1)]);
        pad_max[i] = inside ? z[ix] : lowest;
        pad_min[i] = inside ? z[ix] : highest;
      }
      for (int b = 0; b < length; b += k) {
        g_max[b] = pad_max[b];
        g_min[b] = pad_min[b];
        for (int i = b + 1; i < b + k; ++i) {
          g_max[i] = std::max(g_max[i - 1], pad_max[i]);
          g_min[i] = std::min(g_min[i - 1], pad_min[i]);
        }
        h_max[b + k - 1] = pad_max[b + k - 1];
        h_min[b + k - 1] = pad_min[b + k - 1];
        for (int i = b + k - 2; i >= b; --i) {
          h_max[i] = std::max(h_max[i + 1], pad_max[i]);
          h_min[i] = std::min(h_min[i + 1], pad_min[i]);
        }
      }
      // Output cell ix's window is padded [ix, ix + k).
      for (int ix = 0; ix < nx; ++ix) {
        out_max[ix] = std::max(out_max[ix], std::max(h_max[ix], g_max[ix + k - 1]));
        out_min[ix] = std::min(out_min[ix], std::min(h_min[ix], g_min[ix + k - 1]));
      }
    }
    float* col = step_height_m.data() + static_cast<std::size_t>(iy) * nx;
    for (int ix = 0; ix < nx; ++ix) {
      const float diff = out_max[ix] - out_min[ix];
      col[ix] = diff + diff * 0.0f;  // -inf (no known cell) becomes NaN
    }
  }
}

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
  slope_rad.resize(nx, ny);
  roughness_m.resize(nx, ny);
  const ElevationSummary summary = summarize(map.elevation());
  if (summary.known == 0) {
    slope_rad.setConstant(kNaNf);
    roughness_m.setConstant(kNaNf);
    return;
  }

  const std::vector<int> half = mapDiskHalfWidths(map, params);
  const int r = static_cast<int>(half.size()) - 1;
  const bool has_unknown = summary.known < map.geometry().cellCount();
  const bool allow_unknown = params.unknown_is_traversable;
  RowPrefixRing prefix(map.elevation(), std::min(2 * r + 1, ny), r,
                       0.5 * (summary.min + summary.max), has_unknown,
                       has_unknown && allow_unknown);
  const double inv_res2 = 1.0 / (res * res);

  // Every row goes through the vectorised block fit when the map is at least a block wide and
  // two rows high and r >= 1: then every disk holds a horizontal and a vertical neighbour, so it
  // is never collinear. Otherwise (and for disks with unknown cells) the per-cell fit.
  const bool blocks = r >= 1 && nx >= kDiskBlock && ny >= 2;
  RowDiskGeometry geo;
  std::vector<const double*> rows_z(2 * r + 1), rows_xz(2 * r + 1), rows_zz(2 * r + 1);
  std::vector<int> acc_unknown(has_unknown ? nx : 0);

  const auto fitGeneric = [&](int ix, int iy) {
    slope_rad(ix, iy) = kNaNf;
    roughness_m(ix, iy) = kNaNf;
    if (has_unknown && !allow_unknown && prefix.unknownInDisk(ix, iy, half) > 0) return;
    double slope = 0.0, rough = 0.0;
    if (fitFromMoments(prefix.momentsInDisk(ix, iy, half), res, slope, rough)) {
      slope_rad(ix, iy) = static_cast<float>(slope);
      roughness_m(ix, iy) = static_cast<float>(rough);
    }
  };

  int built = 0;  // rows [max(0, built - 2r - 1), built) are in the ring
  for (int iy = 0; iy < ny; ++iy) {
    for (; built <= std::min(iy + r, ny - 1); ++built) prefix.build(built);
    if (!blocks) {
      for (int ix = 0; ix < nx; ++ix) fitGeneric(ix, iy);
      continue;
    }
    const int dy_lo = std::max(-r, -iy);
    const int dy_hi = std::min(r, ny - 1 - iy);
    // Interior rows share one geometry; each of the 2r border rows has its own.
    if (dy_lo != geo.dy_lo || dy_hi != geo.dy_hi) geo.compute(nx, half, dy_lo, dy_hi);
    for (int dy = dy_lo; dy <= dy_hi; ++dy) {
      rows_z[dy - dy_lo] = prefix.z(iy + dy);
      rows_xz[dy - dy_lo] = prefix.xz(iy + dy);
      rows_zz[dy - dy_lo] = prefix.zz(iy + dy);
    }
    float* slope_col = slope_rad.data() + static_cast<std::size_t>(iy) * nx;
    float* rough_col = roughness_m.data() + static_cast<std::size_t>(iy) * nx;
    // Whole blocks, the last one shifted back to end at nx (the overlap is computed twice).
    for (int ix0 = 0;; ix0 += kDiskBlock) {
      const int start = std::min(ix0, nx - kDiskBlock);
      fitDiskBlock(rows_z.data(), rows_xz.data(), rows_zz.data(), half, geo, start, inv_res2,
                   slope_col, rough_col);
      if (start + kDiskBlock >= nx) break;
    }
    if (has_unknown) {
      // Disks holding unknown cells: NaN, or a fit over their known cells only.
      std::fill(acc_unknown.begin(), acc_unknown.end(), 0);
      for (int dy = dy_lo; dy <= dy_hi; ++dy)
        accumulateUnknownRow(prefix.unknown(iy + dy), half[std::abs(dy)], 0, nx,
                             acc_unknown.data());
      for (int ix = 0; ix < nx; ++ix)
        if (acc_unknown[ix] != 0) fitGeneric(ix, iy);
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
  const float alpha = static_cast<float>(params.sock_alpha);
  const float beta = 1.0f - alpha;
  const float lambda = static_cast<float>(params.sock_lambda);
  // p = exp(-lambda S) > 0.5  <=>  S < ln 2 / lambda.
  const float threshold = static_cast<float>(std::log(2.0) / params.sock_lambda);
  const std::uint8_t unknown_value = params.unknown_is_traversable ? 1 : 0;
  sock_score.resize(nx, ny);
  traversability.resize(nx, ny);
  traversable.resize(nx, ny);
  const float just_above_half = std::nextafter(0.5f, 1.0f);
  // Paper: S_h = |z(i, j + D) - z(i, j - D)| / (2 D eps), S_v likewise along the other axis;
  // here the denominator is the actual distance (one-sided at the border) and a map one cell
  // wide along an axis has no difference along it (0). Unknown inputs make S NaN by arithmetic:
  // (z_c - z_c) adds 0, or NaN when the cell itself is unknown.
  const auto inverseSpan = [res](int lo, int hi) {
    return hi > lo ? static_cast<float>(1.0 / ((hi - lo) * res)) : 0.0f;
  };
  const float inv_full = static_cast<float>(1.0 / (2 * delta * res));
  const int mid_begin = std::min(delta, nx);
  const int mid_end = std::max(mid_begin, nx - delta);
  for (int iy = 0; iy < ny; ++iy) {
    const int y_lo = std::max(iy - delta, 0);
    const int y_hi = std::min(iy + delta, ny - 1);
    const float inv_y = inverseSpan(y_lo, y_hi);
    const float* __restrict zc = map.elevation().data() + static_cast<std::size_t>(iy) * nx;
    const float* __restrict zd = map.elevation().data() + static_cast<std::size_t>(y_lo) * nx;
    const float* __restrict zu = map.elevation().data() + static_cast<std::size_t>(y_hi) * nx;
    float* __restrict s = sock_score.data() + static_cast<std::size_t>(iy) * nx;
    const auto scoreAt = [&](int ix) {
      const int x_lo = std::max(ix - delta, 0);
      const int x_hi = std::min(ix + delta, nx - 1);
      s[ix] = alpha * std::abs(zc[x_hi] - zc[x_lo]) * inverseSpan(x_lo, x_hi) +
              beta * std::abs(zu[ix] - zd[ix]) * inv_y + (zc[ix] - zc[ix]);
    };
    for (int ix = 0; ix < mid_begin; ++ix) scoreAt(ix);
    for (int ix = mid_begin; ix < mid_end; ++ix)
      s[ix] = alpha * std::abs(zc[ix + delta] - zc[ix - delta]) * inv_full +
              beta * std::abs(zu[ix] - zd[ix]) * inv_y + (zc[ix] - zc[ix]);
    for (int ix = std::max(mid_end, mid_begin); ix < nx; ++ix) scoreAt(ix);

    // p = exp(-lambda S) through Eigen's vectorised exp; exp(NaN) stays NaN.
    float* __restrict p = traversability.data() + static_cast<std::size_t>(iy) * nx;
    Eigen::Map<Eigen::ArrayXf>(p, nx) = (-lambda * Eigen::Map<const Eigen::ArrayXf>(s, nx)).exp();
    std::uint8_t* __restrict free = traversable.data() + static_cast<std::size_t>(iy) * nx;
    for (int ix = 0; ix < nx; ++ix) {
      const float score = s[ix];
      const bool known = score == score;
      const bool is_free = score < threshold;
      // Keep the stored p on the same side of 0.5 as the mask despite rounding.
      const float prob = is_free ? std::max(p[ix], just_above_half) : std::min(p[ix], 0.5f);
      p[ix] = known ? prob : kNaNf;
      free[ix] = known ? (is_free ? 1 : 0) : unknown_value;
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
  const std::vector<int> half = mapDiskHalfWidths(map, params);
  const int r = static_cast<int>(half.size()) - 1;
  const int widths = half[0] + 1;  // half-widths 0..half[0] (half[0] = r)
  const float lowest = -std::numeric_limits<float>::infinity();
  const float highest = std::numeric_limits<float>::infinity();

  // Large disks: the ring below would hold (2r + 1)(r + 1) rows; use van Herk / Gil-Werman
  // sliding windows per disk row instead (O(1) per cell and disk row, O(nx + r) memory).
  const double ring_floats = 2.0 * (2 * r + 1) * static_cast<double>(half[0] + 1) * nx;
  if (ring_floats > kStepRingMaxFloats) {
    stepHeightVanHerk(map, half, step_height_m);
    return;
  }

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
    // No known cell leaves max - min = -inf; -inf * 0 turns it into NaN, 0 elsewhere (branch-free).
    for (int ix = 0; ix < nx; ++ix) {
      const float diff = out_max[ix] - out_min[ix];
      col[ix] = diff + diff * 0.0f;
    }
  }
}

void distanceToBlocked(const MaskLayer& free_mask, double resolution, Eigen::MatrixXf& out) {
  TERRANAV_REQUIRE(std::isfinite(resolution) && resolution > 0.0, "distance transform",
                   "resolution", "must be a positive number of metres", toText(resolution));
  const int nx = static_cast<int>(free_mask.rows());
  const int ny = static_cast<int>(free_mask.cols());
  out.resize(nx, ny);
  if (nx == 0 || ny == 0) return;

  // Pass 1, along y for all columns at once (memory runs along x): out = |iy - nearest blocked
  // iy'| in the same column, far when the column has none (exact small integers in float).
  const float far = static_cast<float>(nx + ny + 2);
  const std::uint8_t* mask = free_mask.data();
  float* g = out.data();
  for (int ix = 0; ix < nx; ++ix) g[ix] = mask[ix] == 0 ? 0.0f : far;
  for (int iy = 1; iy < ny; ++iy) {
    const std::uint8_t* __restrict m = mask + static_cast<std::size_t>(iy) * nx;
    const float* __restrict prev = g + static_cast<std::size_t>(iy - 1) * nx;
    float* __restrict cur = g + static_cast<std::size_t>(iy) * nx;
    for (int ix = 0; ix < nx; ++ix)
      cur[ix] = static_cast<float>(m[ix] != 0) * std::min(prev[ix] + 1.0f, far);
  }
  for (int iy = ny - 2; iy >= 0; --iy) {
    const float* __restrict next = g + static_cast<std::size_t>(iy + 1) * nx;
    float* __restrict cur = g + static_cast<std::size_t>(iy) * nx;
    for (int ix = 0; ix < nx; ++ix) cur[ix] = std::min(cur[ix], next[ix] + 1.0f);
  }

  // Pass 2, along x per row: lower envelope of the parabolas (ix - q)^2 + g(q)^2
  // (Felzenszwalb and Huttenlocher 2012), linear in the row length; then metres. Parabolas q and
  // v meet at s = (h(q) - h(v)) / (2 (q - v)), h(i) = g(i)^2 + i^2. Every quantity is an integer
  // (exact in double up to 2^53), so each boundary is kept as the fraction num / den (den > 0)
  // and compared by cross-multiplying: exact, and no division on the loop's dependency chain.
  // -inf is (-1, 0) and +inf is (1, 0).
  std::vector<double> h(nx), num(nx + 1), den(nx + 1);
  std::vector<int> vertex(nx);
  const float inf = std::numeric_limits<float>::infinity();
  for (int iy = 0; iy < ny; ++iy) {
    float* row = g + static_cast<std::size_t>(iy) * nx;
    int k = -1;
    for (int q = 0; q < nx; ++q) {
      if (row[q] >= far) continue;  // no parabola: nothing blocked in this column
      const double hq = static_cast<double>(row[q]) * row[q] + static_cast<double>(q) * q;
      if (k >= 0) {
        // Pop while s <= bound[k]; bound[0] = -inf stops it, so k stays >= 0.
        while ((hq - h[k]) * den[k] <= num[k] * (2.0 * (q - vertex[k]))) --k;
      }
      const double s_num = k >= 0 ? hq - h[k] : -1.0;
      const double s_den = k >= 0 ? 2.0 * (q - vertex[k]) : 0.0;
      ++k;
      vertex[k] = q;
      h[k] = hq;
      num[k] = s_num;
      den[k] = s_den;
      num[k + 1] = 1.0;
      den[k + 1] = 0.0;
    }
    if (k < 0) {
      std::fill(row, row + nx, inf);
      continue;
    }
    int j = 0;
    double qd = 0.0;
    for (int q = 0; q < nx; ++q, qd += 1.0) {
      while (num[j + 1] < qd * den[j + 1]) ++j;  // bound[j + 1] < q
      const double v = vertex[j];
      row[q] = static_cast<float>(h[j] + qd * (qd - 2.0 * v));  // (q - v)^2 + g(v)^2
    }
    Eigen::Map<Eigen::ArrayXf> squared(row, nx);
    squared = squared.sqrt() * static_cast<float>(resolution);
  }
}

Eigen::MatrixXf distanceToBlocked(const MaskLayer& free_mask, double resolution) {
  Eigen::MatrixXf out;
  distanceToBlocked(free_mask, resolution, out);
  return out;
}

void analyzeTerrain(const ElevationMap& map, const TerrainAnalysisParams& params,
                    TerrainLayers& layers) {
  params.validate();
  requireLayerMatchesGeometry(map, "terrain analysis");
  layers.geometry = map.geometry();
  layers.params = params;
  computePlaneFitLayers(map, params, layers.slope_rad, layers.roughness_m);
  computeSockLayers(map, params, layers.sock_score, layers.traversability, layers.traversable);
  distanceToBlocked(layers.traversable, map.resolution(), layers.distance_to_untraversable_m);
  computeStepHeightLayer(map, params, layers.step_height_m);
}

TerrainLayers analyzeTerrain(const ElevationMap& map, const TerrainAnalysisParams& params) {
  TerrainLayers layers;
  analyzeTerrain(map, params, layers);
  return layers;
}

PlaneFit referencePlaneFit(const ElevationMap& map, const Eigen::Vector2d& center, double radius_m,
                           bool allow_unknown) {
  PlaneFit fit;
  if (!(std::isfinite(radius_m) && radius_m > 0.0) || map.sizeX() == 0 || map.sizeY() == 0)
    return fit;
  const GridGeometry& geo = map.geometry();
  // The points of B_r: (x, y) relative to the centre, z the cell's elevation.
  std::vector<Eigen::Vector3d> points;
  for (const CellIndex& cell : diskCells(geo, center, radius_m)) {
    if (!map.isKnown(cell.ix, cell.iy)) {
      if (!allow_unknown) return fit;
      continue;
    }
    const Eigen::Vector2d d = geo.cellCenter(cell) - center;
    points.emplace_back(d.x(), d.y(), map.at(cell.ix, cell.iy));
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
