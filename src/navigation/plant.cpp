#include "terranav/navigation/plant.hpp"

#include <algorithm>
#include <cmath>

#include "terranav/core/error.hpp"
#include "terranav/sim/bullet_world.hpp"
#include "terranav/sim/kinematic_simulator.hpp"

namespace terranav {
namespace {

const std::vector<SimEvent> kNoEvents;
const std::vector<PoseSample3> kNoSamples;

class KinematicPlant final : public Plant {
 public:
  KinematicPlant(const DiffDriveLimits& limits, const Pose2& start, double dt, double delay_s)
      : sim_(DiffDriveModel(limits), start, dt, delay_s) {}
  PlantKind kind() const override { return PlantKind::kKinematic; }
  void step(const Twist& command) override { sim_.step(command); }
  Pose2 pose() const override { return sim_.pose(); }
  const Twist& velocity() const override { return sim_.velocity(); }
  const Path& trajectory() const override { return sim_.trajectory(); }
  const std::vector<PoseSample3>& trajectory3d() const override { return kNoSamples; }
  const std::vector<SimEvent>& events() const override { return kNoEvents; }
  bool failed() const override { return false; }

 private:
  KinematicSimulator sim_;
};

PoseSample3 sampleOf(const BulletWorld& world) {
  const Eigen::Isometry3d t = world.chassisPose();
  const Eigen::Matrix3d& r = t.linear();
  PoseSample3 s;
  s.time_s = world.time();
  s.x = t.translation().x();
  s.y = t.translation().y();
  s.z = t.translation().z();
  // ZYX angles of R = Rz(yaw) Ry(pitch) Rx(roll); pitch > 0 is nose down.
  s.yaw = std::atan2(r(1, 0), r(0, 0));
  s.pitch = std::asin(std::clamp(-r(2, 0), -1.0, 1.0));
  s.roll = std::atan2(r(2, 1), r(2, 2));
  const Eigen::Vector3d v = world.chassisVelocity();
  s.vx = v.x();
  s.vy = v.y();
  s.vz = v.z();
  return s;
}

BulletRobotParams bulletParams(const PlantWorld& w) {
  return w.bullet ? *w.bullet : BulletRobotParams{};
}

class BulletPlant final : public Plant {
 public:
  BulletPlant(const PlantWorld& w, const DiffDriveLimits& limits, const Pose2& start, double dt,
              double delay_s)
      : world_(*w.map, w.solids ? *w.solids : std::vector<SolidBox>{}, *w.robot, start,
               bulletParams(w), w.events ? *w.events : EventThresholds{}),
        model_(limits),
        dt_(dt) {
    TERRANAV_REQUIRE(std::isfinite(dt) && dt > 0.0, "bullet plant", "dt", "must be positive",
                     toText(dt));
    TERRANAV_REQUIRE(delay_s >= 0.0 && delay_s < dt, "bullet plant", "command_delay_s",
                     "must be in [0, dt)", toText(delay_s));
    // The split falls on whole physics steps, so a period keeps its number of steps.
    const double physics_dt = bulletParams(w).time_step_s;
    const double period_steps = static_cast<double>(std::lround(dt / physics_dt));
    delay_s_ =
        std::min(static_cast<double>(std::lround(delay_s / physics_dt)), period_steps) * physics_dt;
    rest_s_ = delay_s_ > 0.0 ? period_steps * physics_dt - delay_s_ : dt;
    trajectory_.push_back(world_.planarPose());
    samples_.push_back(sampleOf(world_));
  }
  PlantKind kind() const override { return PlantKind::kBullet; }
  void step(const Twist& command) override {
    if (delay_s_ > 0.0) world_.drive(velocity_, delay_s_);
    velocity_ = model_.limit(command, velocity_, dt_);
    world_.drive(velocity_, rest_s_);
    trajectory_.push_back(world_.planarPose());
    samples_.push_back(sampleOf(world_));
  }
  Pose2 pose() const override { return trajectory_.back(); }
  const Twist& velocity() const override { return velocity_; }
  const Path& trajectory() const override { return trajectory_; }
  const std::vector<PoseSample3>& trajectory3d() const override { return samples_; }
  const std::vector<SimEvent>& events() const override { return world_.events(); }
  bool failed() const override {
    for (const SimEvent& e : world_.events())
      if (e.kind == SimEventKind::kTipped || e.kind == SimEventKind::kLeftMap) return true;
    return false;
  }

 private:
  BulletWorld world_;
  DiffDriveModel model_;
  double dt_;
  double delay_s_ = 0.0;  ///< the part of the period before the command acts
  double rest_s_ = 0.0;   ///< the part after it (dt without a delay)
  Twist velocity_;
  Path trajectory_;
  std::vector<PoseSample3> samples_;
};

}  // namespace

const char* toString(PlantKind kind) { return kind == PlantKind::kBullet ? "bullet" : "kinematic"; }

PlantKind parsePlantKind(const std::string& text, const std::string& source,
                         const std::string& key) {
  if (text == "kinematic") return PlantKind::kKinematic;
  if (text == "bullet") return PlantKind::kBullet;
  throwInputError(source, key, "expected kinematic or bullet", text);
}

std::unique_ptr<Plant> makePlant(PlantKind kind, const PlantWorld& world,
                                 const DiffDriveLimits& limits, const Pose2& start, double dt,
                                 double command_delay_s) {
  if (kind == PlantKind::kKinematic)
    return std::make_unique<KinematicPlant>(limits, start, dt, command_delay_s);
  TERRANAV_REQUIRE(world.map && world.robot, "bullet plant", "world", "needs a map and a robot",
                   "");
  return std::make_unique<BulletPlant>(world, limits, start, dt, command_delay_s);
}

}  // namespace terranav
