#include "terranav/planners/global/ompl/ompl_tools.hpp"

#include <ompl/util/Console.h>

#include "terranav/core/yaml_config.hpp"
#include "terranav/planners/global/ompl_adapter.hpp"

namespace terranav {

void setOmplLogLevel(OmplLogLevel level) {
  ompl::msg::setLogLevel(level == OmplLogLevel::kWarn ? ompl::msg::LOG_WARN : ompl::msg::LOG_ERROR);
}

const std::vector<std::string>& registeredPlannerNames() { return plannerNames(); }

bool isGridPlannerName(const std::string& name) { return isGridPlanner(name); }

void checkObjectiveName(const std::string& text, const std::string& source) {
  parseObjective(text, source);
}

void checkPlannerParams(const TerrainPlanningContext& context, const ConfigNode& all_params) {
  const auto si = makeSpaceInformation(context);
  for (const std::string& name : plannerNames())
    if (all_params.has(name))
      applyPlannerParams(*makePlanner(name, si, context), all_params.child(name));
}

}  // namespace terranav
