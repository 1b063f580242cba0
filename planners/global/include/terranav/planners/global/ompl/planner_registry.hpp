#pragma once
// The planners by name: one table from registry name to allocator (grid planners and OMPL's),
// and the YAML planner parameters checked against each planner's OMPL parameter names.

#include <string>
#include <vector>

#include <ompl/base/Planner.h>
#include <ompl/base/SpaceInformation.h>

#include "terranav/planners/global/ompl/objectives.hpp"
#include "terranav/planners/global/terrain_planning.hpp"

namespace terranav {

class ConfigNode;

/// Registered planner names: astar, thetastar, lazythetastar, rrtconnect, rrtstar,
/// informedrrtstar, bitstar, abitstar, aitstar, prmstar, lazyprmstar, fmtstar, bfmtstar,
/// lbtrrt, trrt, sst.
const std::vector<std::string>& plannerNames();
/// True for the grid planners (deterministic, one run is enough).
bool isGridPlanner(const std::string& name);

/// A planner by name; InputError listing the names when unknown. The grid planners search
/// the cost field of `objective`.
ompl::base::PlannerPtr makePlanner(const std::string& name,
                                   const ompl::base::SpaceInformationPtr& si,
                                   const TerrainPlanningContext& context,
                                   ObjectiveKind objective = ObjectiveKind::kTerrain);

/// Sets the planner's OMPL parameters from a YAML mapping {param: value}; an unknown
/// parameter or a value OMPL rejects is an InputError naming the file, key and valid names.
void applyPlannerParams(ompl::base::Planner& planner, const ConfigNode& params);

}  // namespace terranav
