#include "terranav/navigation/local_controller.hpp"

#include "terranav/core/error.hpp"
#include "terranav/costs/trajectory_cost.hpp"
#include "terranav/planners/local/mppi.hpp"

namespace terranav {
namespace {

class MppiLocalController final : public LocalController {
 public:
  MppiLocalController(std::string name, const ControllerSetup& setup, std::uint64_t seed)
      : name_(std::move(name)), setup_(setup.terrain), params_(setup.mppi) {
    params_.seed = seed;
  }

  const std::string& name() const override { return name_; }

  void setMap(const ElevationMap& live_map) override {
    // The controller keeps its optimal sequence across maps (warm start); the old model lives
    // until the new cost is in place.
    auto terrain = std::make_unique<TerrainModel>(live_map, setup_);
    auto cost = std::make_unique<TrajectoryCost>(terrain->costModel());
    if (!controller_)
      controller_ = std::make_unique<MppiController>(*cost, params_);
    else
      controller_->setCost(*cost);
    cost_ = std::move(cost);
    terrain_ = std::move(terrain);
  }

  LocalCommand computeCommand(const Pose2& pose, const Twist& current, const Path& reference,
                              const Pose2& goal) override {
    TERRANAV_REQUIRE(controller_ != nullptr, name_, "map", "setMap() was not called", "");
    const MppiCommand c = controller_->computeCommand(pose, current, reference, goal);
    return {c.twist, c.status == MppiStatus::kAllCollision};
  }

 private:
  std::string name_;
  TerrainSetup setup_;
  MppiParams params_;
  std::unique_ptr<TerrainModel> terrain_;
  std::unique_ptr<TrajectoryCost> cost_;
  std::unique_ptr<MppiController> controller_;
};

}  // namespace

std::unique_ptr<LocalController> makeMppiLocalController(const std::string& name,
                                                         const ControllerSetup& setup,
                                                         std::uint64_t seed) {
  return std::make_unique<MppiLocalController>(name, setup, seed);
}

}  // namespace terranav
