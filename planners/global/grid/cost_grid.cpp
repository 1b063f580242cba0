#include "terranav/planners/global/grid/cost_grid.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

#include "terranav/core/error.hpp"

namespace terranav {

void CostGrid::validate(const char* source) const {
  geometry.validate(source);
  TERRANAV_REQUIRE(free.rows() == geometry.size_x && free.cols() == geometry.size_y &&
                       cost_per_m.rows() == geometry.size_x && cost_per_m.cols() == geometry.size_y,
                   source, "layers", "free mask and cost layer must match the geometry",
                   toText(free.rows()) + "x" + toText(free.cols()));
  TERRANAV_REQUIRE(std::isfinite(c_min) && c_min > 0.0, source, "c_min", "must be positive",
                   toText(c_min));
  for (int iy = 0; iy < geometry.size_y; ++iy)
    for (int ix = 0; ix < geometry.size_x; ++ix)
      if (free(ix, iy))
        TERRANAV_REQUIRE(cost_per_m(ix, iy) >= c_min * (1.0 - 1e-6), source,
                         "cost_per_m(" + toText(ix) + "," + toText(iy) + ")",
                         "a free cell costs less than c_min", toText(cost_per_m(ix, iy)));
}

SegmentTrace traceSegment(const CostGrid& grid, const Eigen::Vector2d& a,
                          const Eigen::Vector2d& b) {
  SegmentTrace out;
  const GridGeometry& g = grid.geometry;
  if (!g.contains(a) || !g.contains(b)) return out;
  const double inv = 1.0 / g.resolution;
  const Eigen::Vector2d ua = (a - g.origin) * inv, ub = (b - g.origin) * inv;
  int ix = static_cast<int>(std::floor(ua.x())), iy = static_cast<int>(std::floor(ua.y()));
  const int ex = static_cast<int>(std::floor(ub.x())), ey = static_cast<int>(std::floor(ub.y()));
  const double dx = ub.x() - ua.x(), dy = ub.y() - ua.y();
  const double length = (b - a).norm();
  const int sx = dx > 0 ? 1 : -1, sy = dy > 0 ? 1 : -1;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  // Parameter t in [0, 1] along the segment at which the next x / y grid line is crossed.
  const double tdx = dx != 0.0 ? 1.0 / std::fabs(dx) : kInf;
  const double tdy = dy != 0.0 ? 1.0 / std::fabs(dy) : kInf;
  double tx = dx != 0.0 ? (dx > 0 ? ix + 1 - ua.x() : ua.x() - ix) * tdx : kInf;
  double ty = dy != 0.0 ? (dy > 0 ? iy + 1 - ua.y() : ua.y() - iy) * tdy : kInf;
  constexpr double kVertexEps = 1e-9;
  const int max_steps = std::abs(ex - ix) + std::abs(ey - iy) + 1;
  double t = 0.0, cost = 0.0;
  for (int step = 0; step <= max_steps; ++step) {
    if (!grid.isFree(ix, iy)) return out;
    const bool last = (ix == ex && iy == ey) || step == max_steps;
    const double t_next = last ? 1.0 : std::min(std::min(tx, ty), 1.0);
    cost += grid.cost_per_m(ix, iy) * (t_next - t) * length;
    if (last) break;
    t = t_next;
    if (std::fabs(tx - ty) <= kVertexEps) {
      // Through a grid vertex: both cells beside the vertex must be free.
      if (!grid.isFree(ix + sx, iy) || !grid.isFree(ix, iy + sy)) return out;
      ix += sx;
      iy += sy;
      tx += tdx;
      ty += tdy;
    } else if (tx < ty) {
      ix += sx;
      tx += tdx;
    } else {
      iy += sy;
      ty += tdy;
    }
  }
  out.free = true;
  out.cost = cost;
  return out;
}

double polylineCost(const CostGrid& grid, const std::vector<Eigen::Vector2d>& points) {
  double cost = 0.0;
  for (size_t i = 1; i < points.size(); ++i) {
    const SegmentTrace s = traceSegment(grid, points[i - 1], points[i]);
    if (!s.free) return std::numeric_limits<double>::infinity();
    cost += s.cost;
  }
  return cost;
}

PaddedCostField::PaddedCostField(const CostGrid& grid)
    : stride_(grid.geometry.size_x + 2),
      resolution_(grid.geometry.resolution),
      c_lower_(grid.c_min * (1.0 - 1e-6)) {
  cost_.assign(static_cast<std::size_t>(stride_) * (grid.geometry.size_y + 2),
               std::numeric_limits<float>::infinity());
  for (int iy = 0; iy < grid.geometry.size_y; ++iy)
    for (int ix = 0; ix < grid.geometry.size_x; ++ix)
      if (grid.free(ix, iy))
        cost_[static_cast<std::size_t>(index(ix, iy))] = grid.cost_per_m(ix, iy);
}

double PaddedCostField::centerSegmentCost(int ax, int ay, int bx, int by, double budget) const {
  const int dx = bx - ax, dy = by - ay;
  std::int32_t cell = index(ax, ay);
  if (!free(cell)) return kInf;
  if (dx == 0 && dy == 0) return 0.0;
  // Walk the major axis one column of cells at a time: with |slope| <= 1 a column holds one or
  // two cells of the segment, and one formula adds both, split or not (below).
  const bool x_major = std::abs(dx) >= std::abs(dy);
  const int major = x_major ? std::abs(dx) : std::abs(dy);
  const int minor = x_major ? std::abs(dy) : std::abs(dx);
  const std::int32_t step_x = dx > 0 ? 1 : -1, step_y = dy > 0 ? stride_ : -stride_;
  const std::int32_t step_major = x_major ? step_x : step_y;
  const std::int32_t step_minor = x_major ? step_y : step_x;
  // Parametrise the segment by T in [0, D], D = 2 major m (m = max(minor, 1)): column k spans
  // [(2k - 1) m, (2k + 1) m] clipped to [0, D] and minor grid line j is crossed at (2j + 1) major.
  // All are integers, so a crossing at a grid vertex is detected exactly.
  const std::int64_t m = std::max(minor, 1), total = 2 * static_cast<std::int64_t>(major) * m;
  const std::int64_t column = 2 * m, cross_step = 2 * static_cast<std::int64_t>(major);
  const double per_t = resolution_ *
                       std::sqrt(static_cast<double>(dx) * dx + static_cast<double>(dy) * dy) /
                       static_cast<double>(total);
  // Sum (cost - c_lower) * dT: the budget test is then one comparison per column against the
  // budget less the least possible cost of the whole segment. A column of width w whose first
  // cell c1 gives way to c2 at `cross` adds (c1 - c_lower) w + (c2 - c1) (hi - cross); without a
  // split c2 = c1, so the second term vanishes whatever hi - cross is. A blocked cell (+inf)
  // makes the sum +inf or NaN, and both fail the test.
  const double limit = budget / per_t - c_lower_ * static_cast<double>(total);
  double excess = 0.0;
  std::int64_t hi = m;
  std::int64_t cross = minor > 0 ? major : std::numeric_limits<std::int64_t>::max() / 2;
  std::int32_t second = cell;
  const auto addColumn = [&](double width) {
    const bool split = cross < hi;
    second = split ? cell + step_minor : cell;
    const double c1 = at(cell), c2 = at(second);
    excess += (c1 - c_lower_) * width + (c2 - c1) * static_cast<double>(hi - cross);
    cross += split ? cross_step : 0;
    return excess <= limit;
  };
  // Columns 0 and `major` are half as wide (the segment starts and ends at cell centres).
  const double half_column = static_cast<double>(m), full_column = static_cast<double>(column);
  double width = half_column;
  for (int k = 0; k < major; ++k) {
    if (!addColumn(width)) return kInf;
    cell = second + step_major;
    if (cross == hi) {
      // Through a grid vertex: both cells beside it must be free.
      if (!free(cell) || !free(second + step_minor)) return kInf;
      cell += step_minor;
      cross += cross_step;
    }
    hi += column;
    width = full_column;
  }
  hi = total;
  if (!addColumn(half_column)) return kInf;
  return (excess + c_lower_ * static_cast<double>(total)) * per_t;
}

CostGrid uniformCostGrid(const GridGeometry& geometry, const MaskLayer& free) {
  CostGrid grid;
  grid.geometry = geometry;
  grid.free = free;
  grid.cost_per_m = Eigen::MatrixXf::Ones(geometry.size_x, geometry.size_y);
  grid.c_min = 1.0;
  grid.validate("uniform cost grid");
  return grid;
}

}  // namespace terranav
