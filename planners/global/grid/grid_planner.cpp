#include "terranav/planners/global/grid/grid_planner.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

namespace terranav {
namespace {

std::uint32_t bitsOf(float v) {
  std::uint32_t bits;
  std::memcpy(&bits, &v, sizeof bits);
  return bits;
}

// Open-list key: f, then larger g first (deeper vertices, fewer expansions). Non-negative floats
// order like their bit patterns, so (f, -g) packs into one integer.
std::uint64_t heapKey(float f, float g) {
  return (static_cast<std::uint64_t>(bitsOf(f)) << 32) | (0xffffffffu - bitsOf(g));
}

// Whether an open-list entry still carries the vertex's g (a later, cheaper push supersedes it).
bool keyHoldsG(std::uint64_t key, double g) {
  return static_cast<std::uint32_t>(key) == 0xffffffffu - bitsOf(static_cast<float>(g));
}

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

GridPlanner::GridPlanner(const CostGrid& grid) : grid_(grid), field_(grid) {
  nodes_.assign(field_.size(), Node{});
}

Eigen::Vector2d GridPlanner::center(std::int32_t cell) const {
  return grid_.geometry.cellCenter({cell % field_.stride() - 1, cell / field_.stride() - 1});
}

void GridPlanner::push(std::int32_t cell, double g, double h) {
  const float gf = static_cast<float>(g), f = static_cast<float>(g + h);
  open_.push({heapKey(f, gf), f, cell});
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
  generation_ += 2;
  if (generation_ < 2) {  // stamp wrap-around: clear once every 2^31 queries
    std::fill(nodes_.begin(), nodes_.end(), Node{});
    generation_ = 2;
  }
  // A node is seen (g and parent set) in this query when its stamp is >= seen_stamp, and
  // expanded when it equals closed_stamp.
  const std::uint32_t seen_stamp = generation_, closed_stamp = generation_ + 1;
  const int stride = field_.stride();
  const std::int32_t s0 = field_.index(sc->ix, sc->iy), goal_cell = field_.index(gc->ix, gc->iy);
  const double res = geo.resolution, c_min = grid_.c_min;
  // Cell coordinates in the padded frame (the offset cancels in differences).
  const auto distance = [res](int dx, int dy) {
    return res * std::sqrt(static_cast<double>(dx * dx + dy * dy));
  };
  const auto heuristic = [&](int x, int y) {
    return c_min * distance(x - gc->ix - 1, y - gc->iy - 1);
  };
  std::int32_t offset[8];
  double step_len[8];
  for (int k = 0; k < 8; ++k) {
    offset[k] = kDx[k] + stride * kDy[k];
    step_len[k] = res * (k >= 4 ? M_SQRT2 : 1.0);
  }
  const bool any_angle = algorithm != GridAlgorithm::kAStar;
  const bool lazy = algorithm == GridAlgorithm::kLazyThetaStar;
  // Diagonal moves need both orthogonal neighbours free (no corner cutting).
  const auto passable = [&](std::int32_t s, int k) {
    const std::int32_t n = s + offset[k];
    if (!field_.free(n)) return false;
    return k < 4 || (field_.free(s + kDx[k]) && field_.free(s + stride * kDy[k]));
  };
  // Between neighbouring centres the segment spends half its length in each cell.
  const auto edgeCost = [&](std::int32_t a, std::int32_t b, int k) {
    return 0.5 * step_len[k] * (static_cast<double>(field_.at(a)) + field_.at(b));
  };

  // The open list's f band is narrow (most keys rise by a fraction of a step's cost), so buckets
  // are 1/64 of the least cost of an orthogonal step (measured: 1/8 to 1/256 all help A* on
  // the authors' map 2; a step wide is no faster than one heap).
  const double h0 = heuristic(s0 % stride, s0 / stride);
  open_.reset(h0, c_min * res / 64.0);
  nodes_[s0].g = 0.0;
  nodes_[s0].parent = s0;
  nodes_[s0].stamp = seen_stamp;
  push(s0, 0.0, h0);
  bool found = false;
  long expansions = 0;
  while (!open_.empty()) {
    const BucketHeap::Entry top = open_.pop();
    const std::int32_t s = top.cell;
    // The next vertex's three rows are far from this one's on large maps: fetch them meanwhile.
    if (const BucketHeap::Entry* next = open_.peek()) {
      const std::int32_t c = next->cell;
      for (const std::int32_t row : {c - stride, c, c + stride}) {
        __builtin_prefetch(&nodes_[row - 1]);
        __builtin_prefetch(&nodes_[row + 1]);
        __builtin_prefetch(field_.data() + row);
      }
    }
    if (nodes_[s].stamp == closed_stamp || !keyHoldsG(top.key, nodes_[s].g))
      continue;  // stale entry
    const int sx = s % stride, sy = s / stride;
    if (lazy && nodes_[s].parent != s) {
      // Lazy Theta* SetVertex: verify the assumed line of sight from the parent, else take the
      // best path 1 through an expanded neighbour.
      double best = std::numeric_limits<double>::infinity();
      std::int32_t best_parent = -1;
      for (int k = 0; k < 8; ++k) {
        const std::int32_t n = s - offset[k];  // neighbour in direction k + its opposite
        if (nodes_[n].stamp != closed_stamp || !passable(n, k)) continue;
        const double c = nodes_[n].g + edgeCost(n, s, k);
        if (c < best) {
          best = c;
          best_parent = n;
        }
      }
      const std::int32_t p = nodes_[s].parent;
      const double direct =
          nodes_[p].g + field_.centerSegmentCost(p % stride - 1, p / stride - 1, sx - 1, sy - 1,
                                                 best - nodes_[p].g);
      if (direct <= best) {
        best = direct;
        best_parent = p;
      }
      if (best_parent < 0) continue;
      nodes_[s].g = best;
      nodes_[s].parent = best_parent;
    }
    nodes_[s].stamp = closed_stamp;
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
    const std::int32_t p = nodes_[s].parent;
    const int px = p % stride, py = p / stride;
    for (int k = 0; k < 8; ++k) {
      if (!passable(s, k)) continue;
      const std::int32_t n = s + offset[k];
      if (nodes_[n].stamp == closed_stamp) continue;
      const int x = sx + kDx[k], y = sy + kDy[k];
      double cand = nodes_[s].g + edgeCost(s, n, k);
      std::int32_t cand_parent = s;
      const bool seen = nodes_[n].stamp >= seen_stamp;
      if (any_angle && p != s) {
        if (lazy) {
          const double c2 = nodes_[p].g + c_min * distance(x - px, y - py);
          if (c2 < cand) {
            cand = c2;
            cand_parent = p;
          }
        } else if (!(seen && nodes_[n].parent == p)) {
          // Path 2 only matters when it beats both path 1 and the cost n already has (if n
          // already hangs on p, its cost is path 2's); the trace stops once it cannot.
          const double best_known = seen ? std::min(cand, nodes_[n].g) : cand;
          const double direct = nodes_[p].g + field_.centerSegmentCost(px - 1, py - 1, x - 1, y - 1,
                                                                       best_known - nodes_[p].g);
          if (direct < cand) {
            cand = direct;
            cand_parent = p;
          }
        }
      }
      if (!seen || cand < nodes_[n].g) {
        nodes_[n].stamp = seen_stamp;
        nodes_[n].g = cand;
        nodes_[n].parent = cand_parent;
        push(n, cand, heuristic(x, y));
      }
    }
  }
  result.expansions = expansions;
  if (!found) {
    result.status = PlanStatus::kNoPath;
    return result;
  }

  std::vector<std::int32_t> cells;
  for (std::int32_t c = goal_cell;; c = nodes_[c].parent) {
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
