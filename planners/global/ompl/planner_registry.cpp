#include "terranav/planners/global/ompl/planner_registry.hpp"

#include <algorithm>
#include <cmath>
#include <exception>

#include <ompl/geometric/planners/fmt/BFMT.h>
#include <ompl/geometric/planners/fmt/FMT.h>
#include <ompl/geometric/planners/informedtrees/ABITstar.h>
#include <ompl/geometric/planners/informedtrees/AITstar.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/prm/LazyPRMstar.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/LBTRRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/geometric/planners/rrt/TRRT.h>
#include <ompl/geometric/planners/sst/SST.h>
#include <ompl/util/Console.h>

#include "terranav/core/checked.hpp"
#include "terranav/core/error.hpp"
#include "terranav/core/text_io.hpp"
#include "terranav/core/yaml_config.hpp"
#include "terranav/planners/global/ompl/grid_ompl_planner.hpp"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace terranav {
namespace {

// OMPL's T-RRT runs its transition test on the objective's motion cost and cools after every
// accepted motion by exp(cost / (0.1 * state-cost range)): it expects a cost *rise* (mechanical
// work, zero on level ground), as in the T-RRT paper. Given the terrain path integral (at least
// the motion's length), it cooled until it rejected nearly every extension on the authors' map
// 2. This T-RRT keeps the problem's objective for everything else but tests transitions on the
// rise of the terrain cost per metre.
class TerrainTrrt : public og::TRRT {
 public:
  TerrainTrrt(const ob::SpaceInformationPtr& si, const CostGrid& grid)
      : og::TRRT(si), grid_(grid) {}
  void setup() override {
    og::TRRT::setup();
    opt_ = std::make_shared<TerrainWorkObjective>(si_, grid_);
    bestCost_ = worstCost_ = opt_->identityCost();
  }

 private:
  const CostGrid& grid_;
};

using PlannerAllocator = ob::PlannerPtr (*)(const ob::SpaceInformationPtr& si,
                                            const TerrainPlanningContext& context,
                                            ObjectiveKind objective);

// One registered planner: its name in logs and tables, and how to make it.
struct RegistryEntry {
  const char* name;
  bool grid;
  PlannerAllocator allocate;
};

template <typename P>
ob::PlannerPtr omplPlanner(const ob::SpaceInformationPtr& si, const TerrainPlanningContext&,
                           ObjectiveKind) {
  return std::make_shared<P>(si);
}

template <GridAlgorithm A>
ob::PlannerPtr gridPlanner(const ob::SpaceInformationPtr& si, const TerrainPlanningContext& context,
                           ObjectiveKind objective) {
  CostGrid grid = context.searchGrid();
  if (objective == ObjectiveKind::kLength) grid = uniformCostGrid(grid.geometry, grid.free);
  return std::make_shared<GridOmplPlanner>(si, std::move(grid), A);
}

ob::PlannerPtr bitStar(const ob::SpaceInformationPtr& si, const TerrainPlanningContext&,
                       ObjectiveKind) {
  // OMPL 1.5 names its default (k-nearest) BIT* "kBITstar"; makePlanner renames it.
  return std::make_shared<og::BITstar>(si, "kBITstar");
}

ob::PlannerPtr trrt(const ob::SpaceInformationPtr& si, const TerrainPlanningContext& context,
                    ObjectiveKind objective) {
  if (objective == ObjectiveKind::kTerrain)
    return std::make_shared<TerrainTrrt>(si, context.evalGrid());
  return std::make_shared<og::TRRT>(si);
}

ob::PlannerPtr sst(const ob::SpaceInformationPtr& si, const TerrainPlanningContext& context,
                   ObjectiveKind) {
  // OMPL's defaults (0.2 / 0.1) are sized for unit spaces; scale them to the map's cells so
  // witnesses near the goal survive pruning.
  auto planner = std::make_shared<og::SST>(si);
  const double res = context.map().resolution();
  planner->setSelectionRadius(4.0 * res);
  planner->setPruningRadius(1.0 * res);
  return planner;
}

// Registry names everywhere (logs, tables), not OMPL's class names.
constexpr RegistryEntry kRegistry[] = {
    {"astar", true, gridPlanner<GridAlgorithm::kAStar>},
    {"thetastar", true, gridPlanner<GridAlgorithm::kThetaStar>},
    {"lazythetastar", true, gridPlanner<GridAlgorithm::kLazyThetaStar>},
    {"rrtconnect", false, omplPlanner<og::RRTConnect>},
    {"rrtstar", false, omplPlanner<og::RRTstar>},
    {"informedrrtstar", false, omplPlanner<og::InformedRRTstar>},
    {"bitstar", false, bitStar},
    {"abitstar", false, omplPlanner<og::ABITstar>},
    {"aitstar", false, omplPlanner<og::AITstar>},
    {"prmstar", false, omplPlanner<og::PRMstar>},
    {"lazyprmstar", false, omplPlanner<og::LazyPRMstar>},
    {"fmtstar", false, omplPlanner<og::FMT>},
    {"bfmtstar", false, omplPlanner<og::BFMT>},
    {"lbtrrt", false, omplPlanner<og::LBTRRT>},
    {"trrt", false, trrt},
    {"sst", false, sst},
};

const RegistryEntry* findEntry(const std::string& name) {
  for (const RegistryEntry& e : kRegistry)
    if (name == e.name) return &e;
  return nullptr;
}

}  // namespace

const std::vector<std::string>& plannerNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> v;
    for (const RegistryEntry& e : kRegistry) v.emplace_back(e.name);
    return v;
  }();
  return names;
}

bool isGridPlanner(const std::string& name) {
  const RegistryEntry* e = findEntry(name);
  return e && e->grid;
}

ob::PlannerPtr makePlanner(const std::string& name, const ob::SpaceInformationPtr& si,
                           const TerrainPlanningContext& context, ObjectiveKind objective) {
  const RegistryEntry* e = findEntry(name);
  if (!e)
    throwInputError("planner registry", "planner",
                    "unknown planner; valid: " + io::joined(plannerNames()), name);
  ob::PlannerPtr planner = e->allocate(si, context, objective);
  planner->setName(name);
  return planner;
}

namespace {

// OMPL parses integer parameters into unsigned types, so "-1" wraps to 4e9 and a batch that size
// is allocated. A parameter whose current value and range are whole numbers is an integer one:
// its value must be a whole number within the samples budget; a real one must be finite.
void checkPlannerValue(ob::Planner& planner, const std::string& key, const std::string& value,
                       const ConfigNode& params) {
  const ompl::base::GenericParamPtr& param = planner.params().getParams().at(key);
  const std::string current = param->getValue();
  const std::string range = param->getRangeSuggestion();
  const auto whole = [](const std::string& t) {
    return !t.empty() && t.find_first_of(".eE") == std::string::npos;
  };
  double number = 0.0;
  const bool numeric = io::parseNumber(value, number, true);
  const std::string where = params.keyPath(key);
  if (whole(current) && (range.empty() || whole(range)) && numeric)
    checkedInteger(number, 0, sizeBudget().samples, params.source(), where);
  else if (numeric)
    TERRANAV_REQUIRE(std::isfinite(number), params.source(), where, "expected a finite number",
                     value);
}

}  // namespace

void applyPlannerParams(ob::Planner& planner, const ConfigNode& params) {
  if (!params.isMap()) params.fail("expected a mapping of planner parameters");
  std::vector<std::string> valid;
  planner.params().getParamNames(valid);
  const std::string valid_text = valid.empty() ? "(none)" : io::joined(valid);
  // OMPL reports a rejected value on its console as well; the InputError below says it once.
  struct QuietOmpl {
    ompl::msg::LogLevel level = ompl::msg::getLogLevel();
    QuietOmpl() { ompl::msg::setLogLevel(ompl::msg::LOG_NONE); }
    ~QuietOmpl() { ompl::msg::setLogLevel(level); }
  } quiet;
  for (const auto& kv : params.yaml()) {
    const std::string key = kv.first.as<std::string>();
    TERRANAV_REQUIRE(planner.params().hasParam(key), params.source(), params.keyPath(key),
                     "unknown parameter of " + planner.getName() + "; valid: " + valid_text, key);
    const std::string value = params.child(key).as<std::string>();
    checkPlannerValue(planner, key, value, params);
    bool accepted = false;
    try {
      accepted = planner.params().setParam(key, value);
    } catch (const std::exception&) {
      accepted = false;  // OMPL 1.5 throws when a real-valued parameter does not parse
    }
    TERRANAV_REQUIRE(accepted, params.source(), params.keyPath(key),
                     "value rejected by " + planner.getName(), value);
  }
}

}  // namespace terranav
