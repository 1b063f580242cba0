#pragma once
// OMPL facilities for code that must not include OMPL headers (the CLI, the experiments):
// console verbosity, the planner registry's names and the check of a planner parameter file.

#include <string>
#include <vector>

#include "terranav/planners/global/terrain_planning.hpp"

namespace terranav {

class ConfigNode;

/// How much OMPL prints on its console.
enum class OmplLogLevel { kWarn, kError };

/// Sets OMPL's console level for the whole process.
void setOmplLogLevel(OmplLogLevel level);

/// The registered planner names (plannerNames() of ompl_adapter.hpp).
const std::vector<std::string>& registeredPlannerNames();

/// True for the grid planners (deterministic, one run is enough).
bool isGridPlannerName(const std::string& name);

/// Checks an objective name ("terrain" or "length"); InputError naming `source` otherwise.
void checkObjectiveName(const std::string& text, const std::string& source);

/// Checks every section of a {planner: {parameter: value}} file against the parameters of
/// that planner, so a typo in a section of a planner not run now is found as well.
void checkPlannerParams(const TerrainPlanningContext& context, const ConfigNode& all_params);

}  // namespace terranav
