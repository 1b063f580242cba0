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

// Above this many floats of row ring, step height uses per-row van Herk / Gil-Werman windows.
constexpr double kStepRingMaxFloats = 1 << 20;

// One output row: max - min per cell. No known cell leaves max - min = -inf; -inf * 0 turns it
// into NaN, 0 elsewhere (branch-free).
void writeRange(const std::vector<float>& out_max, const std::vector<float>& out_min, float* col) {
  for (size_t ix = 0; ix < out_max.size(); ++ix) {
    const float diff = out_max[ix] - out_min[ix];
    col[ix] = diff + diff * 0.0f;
  }
}

// Sliding max and min of one padded row over windows of k = 2w + 1 (van Herk / Gil-Werman):
// the row is cut into blocks of k; with prefix (within block) extremes g and suffix extremes h,
// the window [i, i + k) has extreme op(h[i], g[i + k - 1]). Folded into out_max / out_min.
class VanHerkRow {
 public:
  explicit VanHerkRow(std::size_t cap)
      : pad_max_(cap), pad_min_(cap), g_max_(cap), g_min_(cap), h_max_(cap), h_min_(cap) {}

  void fold(const float* z, int nx, int w, std::vector<float>& out_max,
            std::vector<float>& out_min) {
    const int k = 2 * w + 1;
    // Padded length rounded up to whole blocks.
    const int length = ((nx + 2 * w + k - 1) / k) * k;
    for (int i = 0; i < length; ++i) {
      const int ix = i - w;
      const bool inside = ix >= 0 && ix < nx && !std::isnan(z[std::clamp(ix, 0, nx - 1)]);
      pad_max_[i] = inside ? z[ix] : kLowest;
      pad_min_[i] = inside ? z[ix] : kHighest;
    }
    for (int b = 0; b < length; b += k) {
      g_max_[b] = pad_max_[b];
      g_min_[b] = pad_min_[b];
      for (int i = b + 1; i < b + k; ++i) {
        g_max_[i] = std::max(g_max_[i - 1], pad_max_[i]);
        g_min_[i] = std::min(g_min_[i - 1], pad_min_[i]);
      }
      h_max_[b + k - 1] = pad_max_[b + k - 1];
      h_min_[b + k - 1] = pad_min_[b + k - 1];
      for (int i = b + k - 2; i >= b; --i) {
        h_max_[i] = std::max(h_max_[i + 1], pad_max_[i]);
        h_min_[i] = std::min(h_min_[i + 1], pad_min_[i]);
      }
    }
    // Output cell ix's window is padded [ix, ix + k).
    for (int ix = 0; ix < nx; ++ix) {
      out_max[ix] = std::max(out_max[ix], std::max(h_max_[ix], g_max_[ix + k - 1]));
      out_min[ix] = std::min(out_min[ix], std::min(h_min_[ix], g_min_[ix + k - 1]));
    }
  }

 private:
  std::vector<float> pad_max_, pad_min_, g_max_, g_min_, h_max_, h_min_;
};

// Step height with one van Herk / Gil-Werman sliding max and min per disk row (padding with
// -inf / +inf either side); unknown cells enter as -inf / +inf.
void stepHeightVanHerk(const ElevationMap& map, const std::vector<int>& half,
                       Eigen::MatrixXf& step_height_m) {
  const int nx = map.sizeX();
  const int ny = map.sizeY();
  const int r = static_cast<int>(half.size()) - 1;
  const std::size_t cap = static_cast<std::size_t>(nx) + 2 * static_cast<std::size_t>(half[0]) +
                          2 * static_cast<std::size_t>(half[0]) + 2;
  VanHerkRow window(cap);
  std::vector<float> out_max(nx), out_min(nx);
  for (int iy = 0; iy < ny; ++iy) {
    std::fill(out_max.begin(), out_max.end(), kLowest);
    std::fill(out_min.begin(), out_min.end(), kHighest);
    for (int dy = std::max(-r, -iy); dy <= std::min(r, ny - 1 - iy); ++dy) {
      const float* z = map.elevation().data() + static_cast<std::size_t>(iy + dy) * nx;
      window.fold(z, nx, half[std::abs(dy)], out_max, out_min);
    }
    writeRange(out_max, out_min, step_height_m.data() + static_cast<std::size_t>(iy) * nx);
  }
}

// Ring of the 2r + 1 input rows an output row needs; for each, the sliding max and min over
// [ix - w, ix + w] (clipped) for every half-width w, built as
// M_w[ix] = max(M_{w-1}[ix - 1], M_{w-1}[ix + 1]) (indices clamped to the row): one max per
// width and cell. Unknown cells enter as -inf (max) and +inf (min).
class SlidingRangeRing {
 public:
  SlidingRangeRing(const Eigen::MatrixXf& elevation, int slots, int widths)
      : elevation_(elevation),
        nx_(static_cast<int>(elevation.rows())),
        slots_(slots),
        widths_(widths),
        row_stride_(static_cast<std::size_t>(nx_) * widths),
        max_(row_stride_ * slots),
        min_(row_stride_ * slots) {}

  // Fills row iy's slot (overwriting row iy - slots).
  void build(int iy) {
    const int nx = nx_;
    float* mx = max_.data() + row_stride_ * (iy % slots_);
    float* mn = min_.data() + row_stride_ * (iy % slots_);
    const float* z = elevation_.data() + static_cast<std::size_t>(iy) * nx;
    for (int ix = 0; ix < nx; ++ix) {
      const bool known = !std::isnan(z[ix]);
      mx[ix] = known ? z[ix] : kLowest;
      mn[ix] = known ? z[ix] : kHighest;
    }
    for (int w = 1; w < widths_; ++w) {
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
  }

  // Folds row iy's windows of half-width w into out_max / out_min; the row must be in the ring.
  void fold(int iy, int w, std::vector<float>& out_max, std::vector<float>& out_min) const {
    const std::size_t offset = row_stride_ * (iy % slots_) + static_cast<std::size_t>(w) * nx_;
    const float* mx = max_.data() + offset;
    const float* mn = min_.data() + offset;
    float* omx = out_max.data();
    float* omn = out_min.data();
    for (int ix = 0; ix < nx_; ++ix) {
      omx[ix] = std::max(omx[ix], mx[ix]);
      omn[ix] = std::min(omn[ix], mn[ix]);
    }
  }

 private:
  const Eigen::MatrixXf& elevation_;
  int nx_, slots_, widths_;
  std::size_t row_stride_;
  std::vector<float> max_, min_;
};

}  // namespace

void computeStepHeightLayer(const ElevationMap& map, const TerrainAnalysisParams& params,
                            Eigen::MatrixXf& step_height_m) {
  params.validate();
  requireLayerMatchesGeometry(map, "step height");
  const int nx = map.sizeX();
  const int ny = map.sizeY();
  step_height_m.resize(nx, ny);
  const std::vector<int> half = mapDiskHalfWidths(map, params);
  const int r = static_cast<int>(half.size()) - 1;

  // Large disks: the ring would hold (2r + 1)(r + 1) rows; use van Herk / Gil-Werman sliding
  // windows per disk row instead (O(1) per cell and disk row, O(nx + r) memory).
  const double ring_floats = 2.0 * (2 * r + 1) * static_cast<double>(half[0] + 1) * nx;
  if (ring_floats > kStepRingMaxFloats) {
    stepHeightVanHerk(map, half, step_height_m);
    return;
  }

  // Half-widths 0..half[0] (half[0] = r).
  SlidingRangeRing ring(map.elevation(), 2 * r + 1, half[0] + 1);
  std::vector<float> out_max(nx), out_min(nx);
  int built = 0;  // rows [0, built) are in the ring
  for (int iy = 0; iy < ny; ++iy) {
    for (; built <= std::min(iy + r, ny - 1); ++built) ring.build(built);
    std::fill(out_max.begin(), out_max.end(), kLowest);
    std::fill(out_min.begin(), out_min.end(), kHighest);
    for (int dy = std::max(-r, -iy); dy <= std::min(r, ny - 1 - iy); ++dy)
      ring.fold(iy + dy, half[std::abs(dy)], out_max, out_min);
    writeRange(out_max, out_min, step_height_m.data() + static_cast<std::size_t>(iy) * nx);
  }
}

}  // namespace terranav
