#pragma once
// The MPPI follower of a scenario as `follow` and `sim` build it: the preset (--controller, else
// the scenario's, else authors_sr) resolved against the scenario's robot, its terrain and cost
// model, the controller, and the safety predicate (the scenario's robot with the paper's
// analysis, whatever the preset).

#include <cstdint>
#include <memory>
#include <string>

#include "terranav/costs/terrain_model.hpp"
#include "terranav/costs/trajectory_cost.hpp"
#include "terranav/navigation/scenario.hpp"
#include "terranav/planners/local/controller_preset.hpp"
#include "terranav/planners/local/mppi.hpp"

namespace terranav {

/// Everything a follower run needs; built once, not copied (the parts refer to each other).
struct FollowerSetup {
  ControllerPreset preset;
  ControllerSetup setup;
  std::unique_ptr<TerrainModel> terrain;
  std::unique_ptr<TrajectoryCost> cost;
  std::unique_ptr<MppiController> controller;
  std::unique_ptr<TerrainModel> safety;
};

/// Builds it; `command` names the command in errors about --controller.
std::unique_ptr<FollowerSetup> makeFollowerSetup(const Scenario& scenario,
                                                 const std::string& controller,
                                                 const std::string& source_dir, std::uint64_t seed,
                                                 const std::string& command);

}  // namespace terranav
