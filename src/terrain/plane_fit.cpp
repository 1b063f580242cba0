#include "terranav/terrain/terrain_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <vector>

#include "terrain_analysis_internal.hpp"

namespace terranav {
using namespace analysis_detail;
namespace {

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

}  // namespace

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

}  // namespace terranav
