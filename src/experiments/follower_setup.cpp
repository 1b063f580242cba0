#include "follower_setup.hpp"

#include "terranav/navigation/run_setup.hpp"

namespace terranav {

std::unique_ptr<FollowerSetup> makeFollowerSetup(const Scenario& scenario,
                                                 const std::string& controller,
                                                 const std::string& source_dir, std::uint64_t seed,
                                                 const std::string& command) {
  const std::string file =
      controller.empty() && !scenario.controller_file.empty()
          ? scenario.controller_file
          : controllerPresetPath(controller.empty() ? "authors_sr" : controller, source_dir,
                                 command, "--controller");
  auto f = std::make_unique<FollowerSetup>();
  f->preset = loadControllerPreset(file);
  f->setup = resolveController(f->preset, scenario.robot);
  f->terrain = std::make_unique<TerrainModel>(scenario.map, f->setup.terrain);
  f->cost = std::make_unique<TrajectoryCost>(f->terrain->costModel());
  MppiParams params = f->setup.mppi;
  params.seed = seed;
  f->controller = std::make_unique<MppiController>(*f->cost, params);
  TerrainSetup safety;
  safety.robot = scenario.robot;
  f->safety = std::make_unique<TerrainModel>(scenario.map, safety);
  return f;
}

}  // namespace terranav
