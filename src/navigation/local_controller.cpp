#include "terranav/navigation/local_controller.hpp"

#include <algorithm>

#include "terranav/core/error.hpp"
#include "terranav/costs/trajectory_cost.hpp"
#include "terranav/planners/local/mppi.hpp"

namespace terranav {
namespace {

class MppiLocalController final : public LocalController {
 public:
  MppiLocalController(std::string name, const ControllerSetup& setup, std::uint64_t seed)
      : name_(std::move(name)), setup_(setup.terrain), params_(setup.mppi) {
    // Each terrain term reads the live map's unknown cells as its unknown_cells says. The
    // default keeps them untraversable, so a footprint that reaches unseen ground is a
    // collision: beyond a drop (the platform's edge seen from above) the lower ground stays
    // unseen, and a fit over the known cells alone would call the edge flat (in Bullet the robot
    // then drove off it).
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
    return {c.twist, c.status == MppiStatus::kAllCollision, c.escaping};
  }

 private:
  std::string name_;
  TerrainSetup setup_;
  MppiParams params_;
  std::unique_ptr<TerrainModel> terrain_;
  std::unique_ptr<TrajectoryCost> cost_;
  std::unique_ptr<MppiController> controller_;
};

class DwaLocalController final : public LocalController {
 public:
  DwaLocalController(std::string name, const TerrainSetup& binarise, const DwaParams& params)
      : name_(std::move(name)), binarise_(binarise), dwa_(params) {
    // Unknown cells are blocked by the mask itself; the Sock test at the known cells next to them
    // then uses the known neighbours only instead of blocking them too.
    binarise_.analysis.unknown_is_traversable = true;
  }

  const std::string& name() const override { return name_; }

  void setMap(const ElevationMap& live_map) override {
    const TerrainModel model(live_map, binarise_);
    dwa_.setMap(live_map.geometry(), binarisedFreeMask(model));
    has_map_ = true;
  }

  LocalCommand computeCommand(const Pose2& pose, const Twist& current, const Path& reference,
                              const Pose2& goal) override {
    TERRANAV_REQUIRE(has_map_, name_, "map", "setMap() was not called", "");
    const DwaCommand c = dwa_.computeCommand(pose, current, reference, goal);
    return {c.twist, c.status == DwaStatus::kNoValidTrajectory};
  }

 private:
  std::string name_;
  TerrainSetup binarise_;
  DwaController dwa_;
  bool has_map_ = false;
};

}  // namespace

MaskLayer binarisedFreeMask(const TerrainModel& model) {
  const ElevationMap& map = model.map();
  const MaskLayer& traversable = model.layers().traversable;
  MaskLayer free = MaskLayer::Zero(map.sizeX(), map.sizeY());
  for (int iy = 0; iy < map.sizeY(); ++iy)
    for (int ix = 0; ix < map.sizeX(); ++ix)
      free(ix, iy) = map.isKnown(ix, iy) && traversable(ix, iy) != 0 ? 1 : 0;
  return free;
}

DwaParams dwaParamsFor(const RobotParams& robot) {
  DwaParams p;
  p.limits = robot.driveLimits();
  p.robot_radius_m = 0.5 * std::min(robot.length_m, robot.width_m);
  return p;
}

std::unique_ptr<LocalController> makeDwaLocalController(const std::string& name,
                                                        const TerrainSetup& binarise,
                                                        const DwaParams& params) {
  return std::make_unique<DwaLocalController>(name, binarise, params);
}

std::unique_ptr<LocalController> makeMppiLocalController(const std::string& name,
                                                         const ControllerSetup& setup,
                                                         std::uint64_t seed) {
  return std::make_unique<MppiLocalController>(name, setup, seed);
}

}  // namespace terranav
