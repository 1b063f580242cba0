#pragma once
// Grid planners on a CostGrid: 8-connected A*, Theta* and Lazy Theta* (Daniel, Nash, Koenig and
// Felner 2010; Nash, Koenig and Tovey 2010), vertices at cell centres. Every edge cost and every
// line of sight is traceSegment (the shared exact evaluator), the heuristic c_min * Euclidean
// distance is admissible and consistent. Diagonal moves need both orthogonal neighbours free.
// Theta* keeps the cheaper of path 1 (via the expanded vertex) and path 2 (straight from its
// parent), so with terrain costs a visible shortcut is taken only when it is cheaper.
// Lazy Theta* assumes line of sight when a vertex is generated (cost c_min * length, a lower
// bound; exact on uniform grids) and checks it once when the vertex is expanded.
// Both any-angle searches end with a string-pulling pass (see grid_planner.cpp) that lets the
// path's turning points leave the cell centres towards obstacle corners; it only lowers cost.

#include <cstdint>
#include <functional>
#include <vector>

#include <Eigen/Core>

#include "terranav/planners/global/grid/bucket_heap.hpp"
#include "terranav/planners/global/grid/cost_grid.hpp"
#include "terranav/planners/global/plan_status.hpp"

namespace terranav {

/// Which grid search to run.
enum class GridAlgorithm { kAStar, kThetaStar, kLazyThetaStar };

/// Name used on the command line and in logs: "astar", "thetastar", "lazythetastar".
const char* toString(GridAlgorithm algorithm);

/// Outcome of one grid query.
struct GridPlanResult {
  PlanStatus status = PlanStatus::kNoPath;
  std::vector<Eigen::Vector2d> points;  ///< start, turning points, goal (map frame)
  double cost = 0.0;                    ///< polylineCost of points
  double length_m = 0.0;
  long expansions = 0;
};

/// One planner per grid; holds the search scratch (reused across queries, so a planner object
/// is not shared between threads; the grid is).
class GridPlanner {
 public:
  /// Keeps a reference to `grid` (it must outlive the planner).
  explicit GridPlanner(const CostGrid& grid);

  /// Plans from start to goal. should_stop (optional) is polled every 256 expansions; when it
  /// returns true the search ends with kTimeout.
  GridPlanResult plan(GridAlgorithm algorithm, const Eigen::Vector2d& start,
                      const Eigen::Vector2d& goal, const std::function<bool()>& should_stop = {});

  /// The grid searched.
  const CostGrid& grid() const { return grid_; }

 private:
  /// Search state of one cell, packed so that a visit touches one cache line.
  struct Node {
    double g = 0.0;
    std::int32_t parent = -1;
    std::uint32_t stamp = 0;  ///< query generation: seen, or expanded (grid_planner.cpp)
  };
  // One search loop (open list, closed set, expansion) over each algorithm's relax policy;
  // all defined in grid_planner.cpp.
  struct Query;
  struct Edge;
  struct AStarRelax;
  struct ThetaStarRelax;
  struct LazyThetaStarRelax;
  enum class SearchEnd { kFound, kExhausted, kStopped };

  template <typename Relax>
  SearchEnd search(const Query& query, const Relax& relax, std::int32_t s0, std::int32_t goal_cell,
                   const std::function<bool()>& should_stop, long& expansions);
  template <typename Relax>
  void expand(const Query& q, const Relax& relax, std::int32_t s);
  std::vector<Eigen::Vector2d> pathPoints(std::int32_t s0, std::int32_t goal_cell,
                                          const Eigen::Vector2d& start,
                                          const Eigen::Vector2d& goal) const;
  Eigen::Vector2d center(std::int32_t cell) const;
  void push(std::int32_t cell, double g, double h);

  const CostGrid& grid_;
  PaddedCostField field_;
  // Per flat index of field_ (the padded ring is never entered).
  std::vector<Node> nodes_;
  std::uint32_t generation_ = 0;
  BucketHeap open_;  ///< keys pack f and g (grid_planner.cpp); cells index field_
};

}  // namespace terranav
