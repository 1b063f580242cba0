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

// A query's constants, shared by the search loop and the relax steps. Cell coordinates are in
// the padded frame (the offset cancels in differences).
struct GridPlanner::Query {
  Query(Node* nodes_in, const PaddedCostField& field_in, std::uint32_t generation, double res_in,
        double c_min_in, const CellIndex& goal)
      : nodes(nodes_in),
        field(field_in),
        seen_stamp(generation),
        closed_stamp(generation + 1),
        stride(field_in.stride()),
        res(res_in),
        c_min(c_min_in),
        goal_x(goal.ix + 1),
        goal_y(goal.iy + 1) {
    for (int k = 0; k < 8; ++k) {
      offset[k] = kDx[k] + stride * kDy[k];
      step_len[k] = res * (k >= 4 ? M_SQRT2 : 1.0);
    }
  }

  double distance(int dx, int dy) const {
    return res * std::sqrt(static_cast<double>(dx * dx + dy * dy));
  }
  double heuristic(int x, int y) const { return c_min * distance(x - goal_x, y - goal_y); }
  // Diagonal moves need both orthogonal neighbours free (no corner cutting).
  bool passable(std::int32_t s, int k) const {
    const std::int32_t n = s + offset[k];
    if (!field.free(n)) return false;
    return k < 4 || (field.free(s + kDx[k]) && field.free(s + stride * kDy[k]));
  }
  // Between neighbouring centres the segment spends half its length in each cell.
  double edgeCost(std::int32_t a, std::int32_t b, int k) const {
    return 0.5 * step_len[k] * (static_cast<double>(field.at(a)) + field.at(b));
  }

  Node* nodes;
  const PaddedCostField& field;
  // A node is seen (g and parent set) in this query when its stamp is >= seen_stamp, and
  // expanded when it equals closed_stamp.
  std::uint32_t seen_stamp, closed_stamp;
  int stride;
  double res, c_min;
  int goal_x, goal_y;
  std::int32_t offset[8];
  double step_len[8];
};

// Neighbour n of the expanded vertex s, whose parent is p (p != s), at padded (x, y).
struct GridPlanner::Edge {
  std::int32_t n, p;
  int x, y, px, py;
  bool seen;  ///< n has a g in this query
};

// A*: path 1 only.
struct GridPlanner::AStarRelax {
  bool settle(const Query&, std::int32_t) const { return true; }
  void improve(const Query&, const Edge&, double&, std::int32_t&) const {}
};

// Basic Theta*: path 2 straight from the parent when its trace is cheaper.
struct GridPlanner::ThetaStarRelax {
  bool settle(const Query&, std::int32_t) const { return true; }
  void improve(const Query& q, const Edge& e, double& cand, std::int32_t& cand_parent) const {
    if (e.seen && q.nodes[e.n].parent == e.p) return;
    // Path 2 only matters when it beats both path 1 and the cost n already has (if n already
    // hangs on p, its cost is path 2's); the trace stops once it cannot.
    const double best_known = e.seen ? std::min(cand, q.nodes[e.n].g) : cand;
    const double g_p = q.nodes[e.p].g;
    const double direct =
        g_p + q.field.centerSegmentCost(e.px - 1, e.py - 1, e.x - 1, e.y - 1, best_known - g_p);
    if (direct < cand) {
      cand = direct;
      cand_parent = e.p;
    }
  }
};

// Lazy Theta*: path 2 assumed visible at its lower bound, checked when the vertex is expanded.
struct GridPlanner::LazyThetaStarRelax {
  // SetVertex: verify the assumed line of sight from the parent, else take the best path 1
  // through an expanded neighbour; false when there is none.
  bool settle(const Query& q, std::int32_t s) const {
    Node* nodes = q.nodes;
    if (nodes[s].parent == s) return true;
    double best = std::numeric_limits<double>::infinity();
    std::int32_t best_parent = -1;
    for (int k = 0; k < 8; ++k) {
      const std::int32_t n = s - q.offset[k];  // neighbour in direction k + its opposite
      if (nodes[n].stamp != q.closed_stamp || !q.passable(n, k)) continue;
      const double c = nodes[n].g + q.edgeCost(n, s, k);
      if (c < best) {
        best = c;
        best_parent = n;
      }
    }
    const std::int32_t p = nodes[s].parent;
    const int sx = s % q.stride, sy = s / q.stride;
    const double direct = nodes[p].g + q.field.centerSegmentCost(p % q.stride - 1, p / q.stride - 1,
                                                                 sx - 1, sy - 1, best - nodes[p].g);
    if (direct <= best) {
      best = direct;
      best_parent = p;
    }
    if (best_parent < 0) return false;
    nodes[s].g = best;
    nodes[s].parent = best_parent;
    return true;
  }
  void improve(const Query& q, const Edge& e, double& cand, std::int32_t& cand_parent) const {
    const double c2 = q.nodes[e.p].g + q.c_min * q.distance(e.x - e.px, e.y - e.py);
    if (c2 < cand) {
      cand = c2;
      cand_parent = e.p;
    }
  }
};

template <typename Relax>
void GridPlanner::expand(const Query& q, const Relax& relax, std::int32_t s) {
  Node* nodes = q.nodes;
  const int sx = s % q.stride, sy = s / q.stride;
  const std::int32_t p = nodes[s].parent;
  const int px = p % q.stride, py = p / q.stride;
  for (int k = 0; k < 8; ++k) {
    if (!q.passable(s, k)) continue;
    const std::int32_t n = s + q.offset[k];
    if (nodes[n].stamp == q.closed_stamp) continue;
    const int x = sx + kDx[k], y = sy + kDy[k];
    double cand = nodes[s].g + q.edgeCost(s, n, k);
    std::int32_t cand_parent = s;
    const bool seen = nodes[n].stamp >= q.seen_stamp;
    if (p != s) relax.improve(q, Edge{n, p, x, y, px, py, seen}, cand, cand_parent);
    if (!seen || cand < nodes[n].g) {
      nodes[n].stamp = q.seen_stamp;
      nodes[n].g = cand;
      nodes[n].parent = cand_parent;
      push(n, cand, q.heuristic(x, y));
    }
  }
}

template <typename Relax>
GridPlanner::SearchEnd GridPlanner::search(const Query& query, const Relax& relax, std::int32_t s0,
                                           std::int32_t goal_cell,
                                           const std::function<bool()>& should_stop,
                                           long& expansions) {
  const Query q = query;  // a local copy: stores to the nodes cannot alias its fields
  Node* nodes = q.nodes;
  const int stride = q.stride;
  // The open list's f band is narrow (most keys rise by a fraction of a step's cost), so buckets
  // are 1/64 of the least cost of an orthogonal step (measured: 1/8 to 1/256 all help A* on
  // the authors' map 2; a step wide is no faster than one heap).
  const double h0 = q.heuristic(s0 % stride, s0 / stride);
  open_.reset(h0, q.c_min * q.res / 64.0);
  nodes[s0].g = 0.0;
  nodes[s0].parent = s0;
  nodes[s0].stamp = q.seen_stamp;
  push(s0, 0.0, h0);
  while (!open_.empty()) {
    const BucketHeap::Entry top = open_.pop();
    const std::int32_t s = top.cell;
    // The next vertex's three rows are far from this one's on large maps: fetch them meanwhile.
    if (const BucketHeap::Entry* next = open_.peek()) {
      const std::int32_t c = next->cell;
      for (const std::int32_t row : {c - stride, c, c + stride}) {
        __builtin_prefetch(&nodes[row - 1]);
        __builtin_prefetch(&nodes[row + 1]);
        __builtin_prefetch(q.field.data() + row);
      }
    }
    if (nodes[s].stamp == q.closed_stamp || !keyHoldsG(top.key, nodes[s].g))
      continue;  // stale entry
    if (!relax.settle(q, s)) continue;
    nodes[s].stamp = q.closed_stamp;
    ++expansions;
    if (s == goal_cell) return SearchEnd::kFound;
    if (should_stop && (expansions & 255) == 0 && should_stop()) return SearchEnd::kStopped;
    expand(q, relax, s);
  }
  return SearchEnd::kExhausted;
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
  const Query q(nodes_.data(), field_, generation_, geo.resolution, grid_.c_min, *gc);
  const std::int32_t s0 = field_.index(sc->ix, sc->iy), goal_cell = field_.index(gc->ix, gc->iy);
  long expansions = 0;
  SearchEnd end = SearchEnd::kExhausted;
  switch (algorithm) {
    case GridAlgorithm::kAStar:
      end = search(q, AStarRelax{}, s0, goal_cell, should_stop, expansions);
      break;
    case GridAlgorithm::kThetaStar:
      end = search(q, ThetaStarRelax{}, s0, goal_cell, should_stop, expansions);
      break;
    case GridAlgorithm::kLazyThetaStar:
      end = search(q, LazyThetaStarRelax{}, s0, goal_cell, should_stop, expansions);
      break;
  }
  result.expansions = expansions;
  if (end != SearchEnd::kFound) {
    result.status = end == SearchEnd::kStopped ? PlanStatus::kTimeout : PlanStatus::kNoPath;
    return result;
  }
  result.points = pathPoints(s0, goal_cell, start, goal);
  if (algorithm != GridAlgorithm::kAStar) pullString(grid_, result.points);
  const std::vector<Eigen::Vector2d>& pts = result.points;
  result.cost = polylineCost(grid_, pts);
  for (size_t i = 1; i < pts.size(); ++i) result.length_m += (pts[i] - pts[i - 1]).norm();
  result.status = std::isfinite(result.cost) ? PlanStatus::kSolved : PlanStatus::kNoPath;
  return result;
}

std::vector<Eigen::Vector2d> GridPlanner::pathPoints(std::int32_t s0, std::int32_t goal_cell,
                                                     const Eigen::Vector2d& start,
                                                     const Eigen::Vector2d& goal) const {
  std::vector<std::int32_t> cells;
  for (std::int32_t c = goal_cell;; c = nodes_[c].parent) {
    cells.push_back(c);
    if (c == s0) break;
  }
  std::reverse(cells.begin(), cells.end());
  // The exact start and goal replace their cells' centres where the segment stays free.
  std::vector<Eigen::Vector2d> pts;
  pts.push_back(start);
  for (size_t i = 0; i < cells.size(); ++i) {
    const Eigen::Vector2d c = center(cells[i]);
    const bool first = i == 0, final = i + 1 == cells.size();
    if (first && cells.size() > 1 && traceSegment(grid_, start, center(cells[1])).free) continue;
    if (final && traceSegment(grid_, pts.back(), goal).free) continue;
    if (!(c - pts.back()).isZero()) pts.push_back(c);
  }
  if (!(goal - pts.back()).isZero() || pts.size() == 1) pts.push_back(goal);
  return pts;
}

}  // namespace terranav
