#pragma once
// The terrain model inside OMPL (DESIGN section 4), one header per concept under ompl/:
//  - state_space.hpp: the SE2 space over the map, pose <-> state;
//  - validity.hpp: the validity predicate as a StateValidityChecker (with clearance) and a
//    motion validator (exact trace of the heading-independent part, the heading-dependent part
//    every half cell or finer);
//  - objectives.hpp: the terrain and planar-length objectives with admissible heuristics
//    c_min * planar distance;
//  - grid_ompl_planner.hpp: the grid planners (A*, Theta*, Lazy Theta*) as ompl::base::Planner;
//  - planner_registry.hpp: planners by name, and their YAML parameters;
//  - benchmark_log.hpp: OMPL benchmark logs.
// OMPL types stay in these headers.

#include "terranav/planners/global/ompl/benchmark_log.hpp"
#include "terranav/planners/global/ompl/grid_ompl_planner.hpp"
#include "terranav/planners/global/ompl/objectives.hpp"
#include "terranav/planners/global/ompl/planner_registry.hpp"
#include "terranav/planners/global/ompl/state_space.hpp"
#include "terranav/planners/global/ompl/validity.hpp"
