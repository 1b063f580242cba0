#include "terranav/terrain/terrain_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <utility>
#include <vector>

#include "terrain_analysis_internal.hpp"
#include "terranav/core/error.hpp"

// The optional footprint-disk maxima: the neighbour step layer and the height standard
// deviation layer, both through one row-interval max filter.

namespace terranav {
using namespace analysis_detail;
namespace {

// Above this many floats of table ring, rowIntervalMax folds each input row into its output
// rows instead of keeping the tables of 2r + 1 rows.
constexpr double kRingMaxFloats = 1 << 22;

// Largest k with 2^k <= n (n >= 1).
int floorLog2(int n) {
  int k = 0;
  while ((2 << k) <= n) ++k;
  return k;
}

// Sparse table of one padded row: level k holds at j the max of the padded row over
// [j, j + 2^k) (clipped at the row's end). The max over any interval [a, b] is then the max of
// two overlapping power-of-two windows, max(T_k[a], T_k[b - 2^k + 1]) with 2^k <= b - a + 1.
class RowSparseTable {
 public:
  RowSparseTable(int nx, int pad, int levels)
      : pad_(pad),
        width_(nx + 2 * pad),
        levels_(levels),
        data_(static_cast<std::size_t>(width_) * levels, kLowest) {}

  // Row buffer of nx floats for the input to write into before build().
  float* row() { return data_.data() + pad_; }

  // Builds the levels above the row (the padding stays -inf).
  void build() {
    for (int k = 1; k < levels_; ++k) {
      const int half = 1 << (k - 1);
      const float* prev = level(k - 1);
      float* cur = data_.data() + static_cast<std::size_t>(k) * width_;
      const int split = std::max(0, width_ - half);
      for (int j = 0; j < split; ++j) cur[j] = std::max(prev[j], prev[j + half]);
      for (int j = split; j < width_; ++j) cur[j] = prev[j];
    }
  }

  // The two windows whose max at index ix is the row's max over [ix + lo, ix + hi];
  // -pad <= lo <= hi <= pad.
  std::pair<const float*, const float*> window(int lo, int hi) const {
    const int k = floorLog2(hi - lo + 1);
    const float* t = level(k);
    return {t + pad_ + lo, t + pad_ + hi - (1 << k) + 1};
  }

 private:
  const float* level(int k) const { return data_.data() + static_cast<std::size_t>(k) * width_; }

  int pad_, width_, levels_;
  std::vector<float> data_;
};

using Windows = std::vector<std::pair<const float*, const float*>>;

// out[ix] = max over the windows (a, b) of max(a[ix], b[ix]) for ix in [0, nx): sixteen cells
// at a time, the running maxima in vector registers (a fixed-size Eigen array), one store per
// cell. The inputs hold no NaN (no value is -inf), so the packet max's NaN rule never applies.
void maxOfWindows(const Windows& windows, int nx, float* out) {
  constexpr int kLanes = 16;
  using Lanes = Eigen::Array<float, kLanes, 1>;
  int x = 0;
  for (; x + kLanes <= nx; x += kLanes) {
    Lanes acc = Lanes::Constant(kLowest);
    for (const auto& [a, b] : windows)
      acc = acc.max(Eigen::Map<const Lanes>(a + x).max(Eigen::Map<const Lanes>(b + x)));
    Eigen::Map<Lanes>(out + x) = acc;
  }
  for (; x < nx; ++x) {
    float v = kLowest;
    for (const auto& [a, b] : windows) v = std::max(v, std::max(a[x], b[x]));
    out[x] = v;
  }
}

// The x-offset intervals of one pair direction (dx, 1) or (1, 0) in every disk row: the pair's
// first cell c at offset (x, dy) and its partner c + d must both lie in the disk.
IntervalInput pairIntervals(const std::vector<int>& half, int dx, int dy_pair) {
  const int r = static_cast<int>(half.size()) - 1;
  IntervalInput in;
  in.lo.assign(2 * r + 1, 1);
  in.hi.assign(2 * r + 1, 0);
  for (int dy = -r; dy <= r; ++dy) {
    if (dy + dy_pair > r) continue;
    const int h0 = half[std::abs(dy)], h1 = half[std::abs(dy + dy_pair)];
    // x in [-h0, h0] and x + dx in [-h1, h1].
    in.lo[dy + r] = std::max(-h0, -h1 - dx);
    in.hi[dy + r] = std::min(h0, h1 - dx);
  }
  return in;
}

}  // namespace

namespace analysis_detail {

void rowIntervalMax(const std::vector<IntervalInput>& inputs, int nx, int ny,
                    Eigen::MatrixXf& out) {
  out.setConstant(nx, ny, kLowest);
  if (inputs.empty() || nx == 0 || ny == 0) return;
  const int r = static_cast<int>(inputs[0].lo.size() - 1) / 2;
  // Input rows iy - r .. iy + r feed output row iy: the tables of the last `slots` input rows
  // are kept (a ring indexed by row modulo slots), so each input row is tabled once.
  const int slots = std::min(2 * r + 1, ny);
  std::vector<int> pads, levels;
  double ring_floats = 0.0;
  for (const IntervalInput& in : inputs) {
    int pad = 0, longest = 1;
    for (std::size_t i = 0; i < in.lo.size(); ++i) {
      if (in.lo[i] > in.hi[i]) continue;
      pad = std::max({pad, std::abs(in.lo[i]), std::abs(in.hi[i])});
      longest = std::max(longest, in.hi[i] - in.lo[i] + 1);
    }
    pads.push_back(pad);
    levels.push_back(floorLog2(longest) + 1);
    ring_floats += static_cast<double>(slots) * levels.back() * (nx + 2.0 * pad);
  }
  // Large disks: one table per input, each input row folded into the 2r + 1 output rows it
  // feeds (O(nx log r) memory, a store per cell and interval).
  const bool ring = ring_floats <= kRingMaxFloats;
  std::vector<RowSparseTable> tables;
  for (int s = 0; s < (ring ? slots : 1); ++s)
    for (std::size_t i = 0; i < inputs.size(); ++i) tables.emplace_back(nx, pads[i], levels[i]);
  const std::size_t count = inputs.size();
  const auto table = [&](std::size_t i, int iy_in) -> RowSparseTable& {
    return tables[(ring ? static_cast<std::size_t>(iy_in % slots) * count : 0) + i];
  };
  const auto fill = [&](int iy_in) {
    for (std::size_t i = 0; i < count; ++i) {
      inputs[i].fill(iy_in, table(i, iy_in).row());
      table(i, iy_in).build();
    }
  };
  Windows windows;
  if (ring) {
    int built = 0;  // input rows [0, built) have been tabled
    for (int iy = 0; iy < ny; ++iy) {
      for (; built <= std::min(iy + r, ny - 1); ++built) fill(built);
      windows.clear();
      for (int dy = std::max(-r, -iy); dy <= std::min(r, ny - 1 - iy); ++dy)
        for (std::size_t i = 0; i < count; ++i)
          if (inputs[i].lo[dy + r] <= inputs[i].hi[dy + r])
            windows.push_back(table(i, iy + dy).window(inputs[i].lo[dy + r], inputs[i].hi[dy + r]));
      maxOfWindows(windows, nx, out.data() + static_cast<std::size_t>(iy) * nx);
    }
    return;
  }
  for (int iy_in = 0; iy_in < ny; ++iy_in) {
    fill(iy_in);
    for (int dy = std::max(-r, iy_in - ny + 1); dy <= std::min(r, iy_in); ++dy) {
      float* o = out.data() + static_cast<std::size_t>(iy_in - dy) * nx;
      for (std::size_t i = 0; i < count; ++i) {
        if (inputs[i].lo[dy + r] > inputs[i].hi[dy + r]) continue;
        const auto [a, b] = table(i, iy_in).window(inputs[i].lo[dy + r], inputs[i].hi[dy + r]);
        for (int ix = 0; ix < nx; ++ix) o[ix] = std::max(o[ix], std::max(a[ix], b[ix]));
      }
    }
  }
}

}  // namespace analysis_detail

void computeNeighbourStepLayer(const ElevationMap& map, const TerrainAnalysisParams& params,
                               Eigen::MatrixXf& max_step_m) {
  params.validate();
  requireLayerMatchesGeometry(map, "neighbour step");
  const int nx = map.sizeX();
  const int ny = map.sizeY();
  const std::vector<int> half = mapDiskHalfWidths(map, params);
  const float* z = map.elevation().data();
  // Pairs (c, c + d) for d = (1, 0), (0, 1), (1, 1), (-1, 1): every 8-connected pair once. A
  // pair's value sits at c: |z_c - z_{c+d}|, -inf when either cell is unknown or off the map
  // (NaN fails the >= test).
  const int directions[4][2] = {{1, 0}, {0, 1}, {1, 1}, {-1, 1}};
  std::vector<IntervalInput> inputs;
  for (const auto& d : directions) {
    IntervalInput in = pairIntervals(half, d[0], d[1]);
    const int dx = d[0], dy = d[1];
    in.fill = [z, nx, ny, dx, dy](int iy, float* row) {
      std::fill(row, row + nx, kLowest);
      if (iy + dy >= ny) return;
      const float* a = z + static_cast<std::size_t>(iy) * nx;
      const float* b = z + static_cast<std::size_t>(iy + dy) * nx + dx;
      for (int ix = std::max(0, -dx); ix < std::min(nx, nx - dx); ++ix) {
        const float v = std::abs(a[ix] - b[ix]);
        row[ix] = v >= 0.0f ? v : kLowest;
      }
    };
    inputs.push_back(std::move(in));
  }
  rowIntervalMax(inputs, nx, ny, max_step_m);
  // No pair: -inf -> NaN (-inf * 0 is NaN; 0 elsewhere).
  float* v = max_step_m.data();
  for (Eigen::Index i = 0; i < max_step_m.size(); ++i) v[i] = v[i] + v[i] * 0.0f;
}

void computeHeightStdLayer(const ElevationMap& map, const TerrainAnalysisParams& params,
                           Eigen::MatrixXf& max_std_m) {
  params.validate();
  requireLayerMatchesGeometry(map, "height standard deviation");
  TERRANAV_REQUIRE(map.variance().rows() == map.sizeX() && map.variance().cols() == map.sizeY(),
                   "height standard deviation", "variance",
                   "layer size differs from the map geometry",
                   toText(map.variance().rows()) + "x" + toText(map.variance().cols()));
  const int nx = map.sizeX();
  const int ny = map.sizeY();
  const std::vector<int> half = mapDiskHalfWidths(map, params);
  const int r = static_cast<int>(half.size()) - 1;
  IntervalInput in;
  for (int dy = -r; dy <= r; ++dy) {
    in.lo.push_back(-half[std::abs(dy)]);
    in.hi.push_back(half[std::abs(dy)]);
  }
  const float* z = map.elevation().data();
  const float* var = map.variance().data();
  // Known cells give their variance (a NaN or negative one counts as +inf: no valid measure);
  // unknown cells give nothing.
  in.fill = [z, var, nx](int iy, float* row) {
    const std::size_t base = static_cast<std::size_t>(iy) * nx;
    for (int ix = 0; ix < nx; ++ix) {
      const float v = var[base + ix];
      row[ix] = std::isnan(z[base + ix]) ? kLowest : (v >= 0.0f ? v : kHighest);
    }
  };
  rowIntervalMax({in}, nx, ny, max_std_m);
  // sqrt is monotonic: the max of the deviations is the root of the max variance; sqrt(-inf)
  // is NaN (no known cell).
  float* v = max_std_m.data();
  for (Eigen::Index i = 0; i < max_std_m.size(); ++i) v[i] = std::sqrt(v[i]);
}

}  // namespace terranav
