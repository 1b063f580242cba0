#include "terranav/planners/global/grid_planner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace terranav {
namespace {

// Min-heap on f; among equal f the larger g first (deeper vertices, fewer expansions).
struct HeapLess {
  template <typename E>
  bool operator()(const E& a, const E& b) const {
    return a.f > b.f || (a.f == b.f && a.g < b.g);
  }
};

constexpr int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
constexpr int kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};

// String pulling after an any-angle search: Theta*'s vertices sit at cell centres, so a path
// that bends round an obstacle corner overshoots it by up to half a cell. Each interior vertex
// is dropped when its neighbours see each other, else moved towards the chord between its
// neighbours by the largest of 1, 1/2, ..., 1/64 of the way that keeps both segments free and
// lowers their cost. Only cost-decreasing moves are taken, so the path never gets dearer.
void pullString(const CostGrid& grid, std::vector<Eigen::Vector2d>& pts) {
  for (int round = 0; round < 24; ++round) {
    bool changed = false;
    for (size_t i = 1; i + 1 < pts.size(); ++i) {
      const Eigen::Vector2d a = pts[i - 1], v = pts[i], b = pts[i + 1];
      const SegmentTrace sa = traceSegment(grid, a, v), sb = traceSegment(grid, v, b);
      const double current = sa.cost + sb.cost;
      const SegmentTrace direct = traceSegment(grid, a, b);
      if (direct.free && direct.cost <= current) {
        pts.erase(pts.begin() + static_cast<long>(i));
        --i;
        changed = true;
        continue;
      }
      const Eigen::Vector2d d = b - a;
      const double len2 = d.squaredNorm();
      if (len2 == 0.0) continue;
      const Eigen::Vector2d target = a + d * std::clamp((v - a).dot(d) / len2, 0.0, 1.0);
      for (double s = 1.0; s >= 1.0 / 64; s *= 0.5) {
        const Eigen::Vector2d w = v + s * (target - v);
        const SegmentTrace ta = traceSegment(grid, a, w);
        if (!ta.free) continue;
        const SegmentTrace tb = traceSegment(grid, w, b);
        if (tb.free && ta.cost + tb.cost < current - 1e-12) {
          pts[i] = w;
          changed = true;
          break;
        }
      }
    }
    if (!changed) break;
  }
}

}  // namespace

const char* toString(GridAlgorithm algorithm) {
  switch (algorithm) {
    case GridAlgorithm::kAStar:
      return "astar";
    case GridAlgorithm::kThetaStar:
      return "thetastar";
    case GridAlgorithm::kLazyThetaStar:
      return "lazythetastar";
  }
  return "?";
}

GridPlanner::GridPlanner(const CostGrid& grid)
    : grid_(grid), nx_(grid.geometry.size_x), ny_(grid.geometry.size_y) {
  const size_t n = static_cast<size_t>(nx_) * ny_;
  g_.assign(n, 0.0);
  parent_.assign(n, -1);
  seen_.assign(n, 0);
  closed_.assign(n, 0);
}

Eigen::Vector2d GridPlanner::center(std::int32_t cell) const {
  return grid_.geometry.cellCenter({cell % nx_, cell / nx_});
}

double GridPlanner::edgeCost(std::int32_t a, std::int32_t b) const {
  // Between neighbouring centres the traversal splits the segment in halves (traceSegment).
  const int ax = a % nx_, ay = a / nx_, bx = b % nx_, by = b / nx_;
  const double len = grid_.geometry.resolution * ((ax != bx && ay != by) ? M_SQRT2 : 1.0);
  return 0.5 * len * (grid_.cost_per_m(ax, ay) + grid_.cost_per_m(bx, by));
}

void GridPlanner::push(std::int32_t cell, double g, double h) {
  heap_.push_back({static_cast<float>(g + h), static_cast<float>(g), cell});
  std::push_heap(heap_.begin(), heap_.end(), HeapLess{});
}

GridPlanResult GridPlanner::plan(GridAlgorithm algorithm, const Eigen::Vector2d& start,
                                 const Eigen::Vector2d& goal,
                                 const std::function<bool()>& should_stop) {
  GridPlanResult result;
  const GridGeometry& geo = grid_.geometry;
  const auto sc = geo.cellAt(start);
  if (!sc || !grid_.free(sc->ix, sc->iy)) {
    result.status = PlanStatus::kInvalidStart;
    return result;
  }
  const auto gc = geo.cellAt(goal);
  if (!gc || !grid_.free(gc->ix, gc->iy)) {
    result.status = PlanStatus::kInvalidGoal;
    return result;
  }
  if (++generation_ == 0) {  // stamp wrap-around: clear once every 2^32 queries
    std::fill(seen_.begin(), seen_.end(), 0);
    std::fill(closed_.begin(), closed_.end(), 0);
    generation_ = 1;
  }
  const std::uint32_t gen = generation_;
  const std::int32_t s0 = sc->ix + nx_ * sc->iy, goal_cell = gc->ix + nx_ * gc->iy;
  const Eigen::Vector2d goal_center = center(goal_cell);
  const double c_min = grid_.c_min;
  const auto heuristic = [&](std::int32_t cell) {
    return c_min * (center(cell) - goal_center).norm();
  };
  const bool any_angle = algorithm != GridAlgorithm::kAStar;
  const bool lazy = algorithm == GridAlgorithm::kLazyThetaStar;

  heap_.clear();
  g_[s0] = 0.0;
  parent_[s0] = s0;
  seen_[s0] = gen;
  push(s0, 0.0, heuristic(s0));
  bool found = false;
  long expansions = 0;
  const HeapLess cmp;
  while (!heap_.empty()) {
    std::pop_heap(heap_.begin(), heap_.end(), cmp);
    const HeapEntry top = heap_.back();
    heap_.pop_back();
    const std::int32_t s = top.cell;
    if (closed_[s] == gen || top.g != static_cast<float>(g_[s])) continue;  // stale entry
    const int sx = s % nx_, sy = s / nx_;
    if (lazy && parent_[s] != s) {
      // Lazy Theta* SetVertex: verify the assumed line of sight from the parent, else take the
      // best path 1 through an expanded neighbour.
      const SegmentTrace los = traceSegment(grid_, center(parent_[s]), center(s));
      double best = los.free ? g_[parent_[s]] + los.cost : std::numeric_limits<double>::infinity();
      std::int32_t best_parent = los.free ? parent_[s] : -1;
      for (int k = 0; k < 8; ++k) {
        const int x = sx + kDx[k], y = sy + kDy[k];
        if (!grid_.isFree(x, y)) continue;
        if (k >= 4 && (!grid_.isFree(x, sy) || !grid_.isFree(sx, y))) continue;
        const std::int32_t n = x + nx_ * y;
        if (closed_[n] != gen) continue;
        const double c = g_[n] + edgeCost(n, s);
        if (c < best) {
          best = c;
          best_parent = n;
        }
      }
      if (best_parent < 0) continue;
      g_[s] = best;
      parent_[s] = best_parent;
    }
    closed_[s] = gen;
    ++expansions;
    if (s == goal_cell) {
      found = true;
      break;
    }
    if (should_stop && (expansions & 255) == 0 && should_stop()) {
      result.status = PlanStatus::kTimeout;
      result.expansions = expansions;
      return result;
    }
    const std::int32_t p = parent_[s];
    for (int k = 0; k < 8; ++k) {
      const int x = sx + kDx[k], y = sy + kDy[k];
      if (!grid_.isFree(x, y)) continue;
      if (k >= 4 && (!grid_.isFree(x, sy) || !grid_.isFree(sx, y))) continue;
      const std::int32_t n = x + nx_ * y;
      if (closed_[n] == gen) continue;
      double cand = g_[s] + edgeCost(s, n);
      std::int32_t cand_parent = s;
      if (any_angle && p != s) {
        if (lazy) {
          const double c2 = g_[p] + c_min * (center(p) - center(n)).norm();
          if (c2 < cand) {
            cand = c2;
            cand_parent = p;
          }
        } else {
          // Trace path 2 only when its lower bound g(p) + c_min |p n| can beat both path 1
          // and the best cost n already has (most traces are skipped this way).
          const double bound = g_[p] + c_min * (center(p) - center(n)).norm();
          const double best_known = seen_[n] == gen ? std::min(cand, g_[n]) : cand;
          if (bound < best_known) {
            const SegmentTrace los = traceSegment(grid_, center(p), center(n));
            if (los.free && g_[p] + los.cost < cand) {
              cand = g_[p] + los.cost;
              cand_parent = p;
            }
          }
        }
      }
      if (seen_[n] != gen || cand < g_[n]) {
        seen_[n] = gen;
        g_[n] = cand;
        parent_[n] = cand_parent;
        push(n, cand, heuristic(n));
      }
    }
  }
  result.expansions = expansions;
  if (!found) {
    result.status = PlanStatus::kNoPath;
    return result;
  }

  std::vector<std::int32_t> cells;
  for (std::int32_t c = goal_cell;; c = parent_[c]) {
    cells.push_back(c);
    if (c == s0) break;
  }
  std::reverse(cells.begin(), cells.end());
  // The exact start and goal replace their cells' centres where the segment stays free.
  std::vector<Eigen::Vector2d>& pts = result.points;
  pts.push_back(start);
  for (size_t i = 0; i < cells.size(); ++i) {
    const Eigen::Vector2d c = center(cells[i]);
    const bool first = i == 0, final = i + 1 == cells.size();
    if (first && cells.size() > 1 && traceSegment(grid_, start, center(cells[1])).free) continue;
    if (final && traceSegment(grid_, pts.back(), goal).free) continue;
    if (!(c - pts.back()).isZero()) pts.push_back(c);
  }
  if (!(goal - pts.back()).isZero() || pts.size() == 1) pts.push_back(goal);
  if (any_angle) pullString(grid_, pts);
  result.cost = polylineCost(grid_, pts);
  for (size_t i = 1; i < pts.size(); ++i) result.length_m += (pts[i] - pts[i - 1]).norm();
  result.status = std::isfinite(result.cost) ? PlanStatus::kSolved : PlanStatus::kNoPath;
  return result;
}

}  // namespace terranav
