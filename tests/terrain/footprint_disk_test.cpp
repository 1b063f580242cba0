// The footprint disk against a brute-force disk in exact integer arithmetic: radius and
// resolution in whole millimetres, so a cell centre at exactly r (e.g. r = 0.3 m at 5 cm, where
// 0.3 / 0.05 rounds below 6) is decided without rounding.

#include <algorithm>
#include <cstdlib>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "terranav/terrain/footprint_disk.hpp"

namespace terranav {
namespace {

struct DiskCase {
  long radius_mm;
  long resolution_mm;
};

// Boundary cases: 0.3 / 0.05 (6^2 + 0^2 = 36), 0.25 / 0.05 and 0.5 / 0.1 (3^2 + 4^2 = 25).
const DiskCase kCases[] = {{300, 50}, {250, 50}, {500, 100}, {50, 50},  {100, 50}, {150, 50},
                           {350, 50}, {300, 20}, {300, 30},  {300, 40}, {450, 30}, {1000, 50},
                           {70, 50},  {20, 50},  {600, 25},  {330, 110}};

std::vector<std::pair<int, int>> toPairs(const std::vector<CellIndex>& cells) {
  std::vector<std::pair<int, int>> out;
  for (const CellIndex& c : cells) out.emplace_back(c.ix, c.iy);
  return out;
}

// Offsets (dx, dy) whose centre lies within r of the point (qx, qy) / q cells from a centre.
std::vector<std::pair<int, int>> bruteForceDisk(const DiskCase& c, long q, long qx, long qy) {
  std::vector<std::pair<int, int>> out;
  const long n = c.radius_mm / c.resolution_mm + 2;
  const long limit = (q * c.radius_mm) * (q * c.radius_mm);
  for (long dy = -n; dy <= n; ++dy)
    for (long dx = -n; dx <= n; ++dx) {
      const long ex = (q * dx - qx) * c.resolution_mm, ey = (q * dy - qy) * c.resolution_mm;
      if (ex * ex + ey * ey <= limit) out.emplace_back(static_cast<int>(dx), static_cast<int>(dy));
    }
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) {
    return std::make_pair(a.second, a.first) < std::make_pair(b.second, b.first);
  });
  return out;
}

TEST(FootprintDisk, OffsetsMatchBruteForce) {
  for (const DiskCase& c : kCases) {
    const double r = c.radius_mm * 1e-3, res = c.resolution_mm * 1e-3;
    EXPECT_EQ(toPairs(diskCellOffsets(r / res)), bruteForceDisk(c, 1, 0, 0))
        << "r " << r << " res " << res;
  }
  EXPECT_EQ(diskCellOffsets(0.3 / 0.05).size(), 113u);  // lattice points with dx^2 + dy^2 <= 36
}

TEST(FootprintDisk, HalfWidthsAreTheOffsetRows) {
  for (const DiskCase& c : kCases) {
    const double r = c.radius_mm * 1e-3, res = c.resolution_mm * 1e-3;
    const std::vector<int> half = diskHalfWidths(r / res);
    const auto disk = bruteForceDisk(c, 1, 0, 0);
    for (const auto& [dx, dy] : disk) {
      ASSERT_LT(std::abs(dy), static_cast<int>(half.size()));
      EXPECT_LE(std::abs(dx), half[std::abs(dy)]);
    }
    long count = 0;
    for (size_t dy = 0; dy < half.size(); ++dy) count += (dy == 0 ? 1 : 2) * (2 * half[dy] + 1);
    EXPECT_EQ(count, static_cast<long>(disk.size())) << "r " << r << " res " << res;
    // A cap clips every half-width.
    for (const int w : diskHalfWidths(r / res, 2)) EXPECT_LE(w, 2);
  }
}

TEST(FootprintDisk, CellsAroundCentresAndOtherPointsMatchBruteForce) {
  for (const DiskCase& c : kCases) {
    const double res = c.resolution_mm * 1e-3, r = c.radius_mm * 1e-3;
    GridGeometry g;
    g.resolution = res;
    g.origin = Eigen::Vector2d(-1.3, 0.7);
    g.size_x = g.size_y = static_cast<int>(4 * c.radius_mm / c.resolution_mm) + 8;
    const int m = g.size_x / 2;
    // Points a quarter cell off a centre (q = 4), and at a centre (q = 1).
    for (const auto& [q, qx, qy] : {std::tuple<long, long, long>{1, 0, 0}, {4, 1, -1}, {4, 2, 2}}) {
      const Eigen::Vector2d p =
          g.cellCenter({m, m}) +
          res * Eigen::Vector2d(static_cast<double>(qx) / q, static_cast<double>(qy) / q);
      std::vector<std::pair<int, int>> expected;
      for (const auto& [dx, dy] : bruteForceDisk(c, q, qx, qy))
        expected.emplace_back(m + dx, m + dy);
      EXPECT_EQ(toPairs(diskCells(g, p, r)), expected) << "r " << r << " res " << res << " q " << q;
    }
    // At the corner of the grid the disk is clipped to it.
    for (const CellIndex& cell : diskCells(g, g.cellCenter({0, 0}), r)) {
      EXPECT_GE(cell.ix, 0);
      EXPECT_GE(cell.iy, 0);
    }
  }
}

TEST(FootprintDisk, SquaredLimitHoldsTheExactBoundary) {
  const double rc = 0.3 / 0.05;
  EXPECT_LT(rc * rc, 36.0);  // why the slack exists
  EXPECT_GE(diskSquaredLimit(rc), 36.0);
  EXPECT_LT(diskSquaredLimit(rc), 36.0 + 1e-6);
}

}  // namespace
}  // namespace terranav
