#include "terranav/sim/bullet_world.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <BulletCollision/CollisionShapes/btHeightfieldTerrainShape.h>
#include <btBulletDynamicsCommon.h>

#include "bullet_conversions.hpp"
#include "driven_wheel_solver.hpp"
#include "terranav/core/error.hpp"
#include "terranav/robot/stability.hpp"
#include "terranav/sim/wheel_ground_contact.hpp"
#include "wheel_ground_algorithm.hpp"

namespace terranav {
namespace {

// Unit normal of the terrain at p from central differences of the bilinear height (+z where a
// neighbour is unknown or off the map).
Eigen::Vector3d terrainNormal(const ElevationMap& map, const Eigen::Vector2d& p) {
  const double h = map.resolution();
  const auto z = [&](double dx, double dy) { return map.heightAt(p + Eigen::Vector2d(dx, dy)); };
  const auto xp = z(h, 0), xm = z(-h, 0), yp = z(0, h), ym = z(0, -h);
  if (!(xp && xm && yp && ym)) return Eigen::Vector3d::UnitZ();
  return Eigen::Vector3d(-(*xp - *xm) / (2 * h), -(*yp - *ym) / (2 * h), 1.0).normalized();
}

// Wheel k's axle centre in the chassis frame (x forward, y left): FL, FR, RL, RR.
Eigen::Vector2d wheelPosition(const RobotParams& robot, int k) {
  return {(k < 2 ? 0.5 : -0.5) * robot.wheel_base_m,
          (k % 2 == 0 ? 0.5 : -0.5) * robot.track_width_m};
}

}  // namespace

void BulletRobotParams::validate(const char* source) const {
  const std::pair<const char*, double> positive[] = {
      {"chassis_mass_kg", chassis_mass_kg},         {"wheel_mass_kg", wheel_mass_kg},
      {"wheel_radius_m", wheel_radius_m},           {"wheel_width_m", wheel_width_m},
      {"max_wheel_torque_nm", max_wheel_torque_nm}, {"friction", friction},
      {"chassis_friction", chassis_friction},       {"time_step_s", time_step_s}};
  for (const auto& [key, value] : positive)
    TERRANAV_REQUIRE(std::isfinite(value) && value > 0.0, source, key, "must be positive",
                     toText(value));
  TERRANAV_REQUIRE(solver_iterations >= 1 && solver_iterations <= 10000, source,
                   "solver_iterations", "must be between 1 and 10000", toText(solver_iterations));
}

double chassisComHeight(const RobotParams& robot, const BulletRobotParams& params) {
  const double wheels = 4.0 * params.wheel_mass_kg;
  const double h =
      (robot.com_height_m * (params.chassis_mass_kg + wheels) - wheels * params.wheel_radius_m) /
      params.chassis_mass_kg;
  TERRANAV_REQUIRE(
      h >= robot.clearance_m && h <= robot.clearance_m + robot.height_m,
      robot.source_file.empty() ? "robot" : robot.source_file.c_str(), "com_height_m",
      "puts the chassis' own centre of mass (with the Bullet wheels' mass) outside its "
      "box, at " +
          toText(h) + " m",
      toText(robot.com_height_m));
  return h;
}

RobotParams bulletSupportRobot(const RobotParams& robot, const BulletRobotParams& params) {
  RobotParams model = robot;
  model.track_width_m = robot.track_width_m + params.wheel_width_m;
  return model;
}

struct BulletWorld::Impl {
  // Members are destroyed in reverse order, so the world outlives the bodies, shapes and
  // constraints declared after it; ~Impl takes them out of the world first.
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  DrivenWheelSolver solver;  // Coulomb cones; drives the wheels
  btDiscreteDynamicsWorld world{&dispatcher, &broadphase, &solver, &config};

  // The heightfield's samples (unknown cells filled, the border run on), also for the tilt.
  ElevationMap terrain;
  GridGeometry map_geometry;                   // the map's own rectangle: leaving it is an event
  WheelGroundCollision wheel_ground{terrain};  // the wheels' contacts with the heightfield
  std::unique_ptr<btHeightfieldTerrainShape> terrain_shape;
  std::unique_ptr<btBoxShape> chassis_shape;
  std::unique_ptr<btCylinderShape> wheel_shape;
  std::unique_ptr<btCompoundShape> robot_shape;  // the chassis box and the four wheels
  double box_above_com_m = 0.0;                  // chassis box centre above the robot's COM
  std::vector<std::unique_ptr<btBoxShape>> solid_shapes;
  btRigidBody* robot_body = nullptr;
  std::vector<std::unique_ptr<btDefaultMotionState>> motion_states;
  std::vector<std::unique_ptr<btRigidBody>> bodies;  // terrain, solids, robot
  BulletRobotParams params;
  double track_width_m = 0.0;

  btRigidBody* addBody(double mass, btCollisionShape* shape, const btTransform& pose) {
    btVector3 inertia(0, 0, 0);
    if (mass > 0) shape->calculateLocalInertia(btScalar(mass), inertia);
    return addBody(mass, shape, pose, inertia);
  }
  btRigidBody* addBody(double mass, btCollisionShape* shape, const btTransform& pose,
                       const btVector3& inertia) {
    motion_states.push_back(std::make_unique<btDefaultMotionState>(pose));
    btRigidBody::btRigidBodyConstructionInfo info(btScalar(mass), motion_states.back().get(), shape,
                                                  inertia);
    info.m_friction = btScalar(params.friction);
    bodies.push_back(std::make_unique<btRigidBody>(info));
    bodies.back()->setActivationState(DISABLE_DEACTIVATION);
    world.addRigidBody(bodies.back().get());
    return bodies.back().get();
  }

  void addTerrain(const ElevationMap& map, float lowest, float highest, double margin_m);
  void addSolid(const SolidBox& solid, std::size_t index);
  void addRobot(const ElevationMap& map, const std::vector<SolidBox>& solids,
                const RobotParams& robot, const Pose2& start, double cell_ground);
  double wheelClearance(const Eigen::Isometry3d& base, const RobotParams& robot,
                        const std::vector<SolidBox>& solids) const;

  ~Impl() {
    for (auto& b : bodies) world.removeRigidBody(b.get());
  }
};

void BulletWorld::Impl::addTerrain(const ElevationMap& map, float lowest, float highest,
                                   double margin_m) {
  // The map's border cells run on for margin_m beyond it, as the kinematic side reads a map
  // (heights clamp at the border): a robot at the edge does not fall off the end of the world,
  // it leaves the map (an event of its own).
  map_geometry = map.geometry();
  const int pad = static_cast<int>(std::ceil(margin_m / map_geometry.resolution));
  GridGeometry g = map_geometry;
  g.size_x += 2 * pad;
  g.size_y += 2 * pad;
  g.origin -= Eigen::Vector2d::Constant(pad * map_geometry.resolution);
  terrain = ElevationMap(g);
  Eigen::MatrixXf& heights = terrain.elevation();
  for (int iy = 0; iy < g.size_y; ++iy)
    for (int ix = 0; ix < g.size_x; ++ix) {
      const float h = map.at(std::clamp(ix - pad, 0, map.sizeX() - 1),
                             std::clamp(iy - pad, 0, map.sizeY() - 1));
      heights(ix, iy) = std::isnan(h) ? lowest : h;
    }
  // Heightfield: one sample per cell centre, read in place from the layer (x fastest, as Bullet
  // expects). Bullet centres the shape on its bounding box, so the body sits at the middle of
  // the samples' extent.
  terrain_shape = std::make_unique<btHeightfieldTerrainShape>(
      g.size_x, g.size_y, heights.data(), btScalar(1), btScalar(lowest), btScalar(highest), 2,
      PHY_FLOAT, false);
  terrain_shape->setLocalScaling(btVector3(btScalar(g.resolution), btScalar(g.resolution), 1));
  const Eigen::Vector3d centre(g.origin.x() + 0.5 * g.lengthX(), g.origin.y() + 0.5 * g.lengthY(),
                               0.5 * (lowest + highest));
  addBody(0.0, terrain_shape.get(), toBt(Eigen::Isometry3d(Eigen::Translation3d(centre))));
}

void BulletWorld::Impl::addSolid(const SolidBox& solid, std::size_t index) {
  const Eigen::Vector3d lo(solid.footprint.min.x(), solid.footprint.min.y(), solid.bottom_m);
  const Eigen::Vector3d hi(solid.footprint.max.x(), solid.footprint.max.y(), solid.top_m);
  const bool finite = lo.allFinite() && hi.allFinite();
  TERRANAV_REQUIRE(finite && (hi - lo).minCoeff() > 0.0, "bullet world",
                   "solids[" + toText(static_cast<int>(index)) + "]",
                   "expected finite max > min in x, y and z",
                   toText(lo.x()) + "," + toText(lo.y()) + "," + toText(lo.z()) + " .. " +
                       toText(hi.x()) + "," + toText(hi.y()) + "," + toText(hi.z()));
  solid_shapes.push_back(std::make_unique<btBoxShape>(toBt(0.5 * (hi - lo))));
  solid_shapes.back()->setMargin(btScalar(0.002));
  addBody(0.0, solid_shapes.back().get(),
          toBt(Eigen::Isometry3d(Eigen::Translation3d(0.5 * (lo + hi)))));
}

// Smallest height of the robot's wheel edges above the heightfield (along its normal) and above
// the tops of the solids under them, for a robot whose wheels' contact plane is `base`.
double BulletWorld::Impl::wheelClearance(const Eigen::Isometry3d& base, const RobotParams& robot,
                                         const std::vector<SolidBox>& solids) const {
  double clearance = std::numeric_limits<double>::infinity();
  WheelGeometry wheel;
  wheel.radius_m = params.wheel_radius_m;
  wheel.width_m = params.wheel_width_m;
  wheel.axle = base.linear().col(1);
  Eigen::Vector3d down = -Eigen::Vector3d::UnitZ();
  down = (down - down.dot(wheel.axle) * wheel.axle).normalized();
  for (int k = 0; k < 4; ++k) {
    const Eigen::Vector2d xy = wheelPosition(robot, k);
    wheel.centre = base * Eigen::Vector3d(xy.x(), xy.y(), wheel.radius_m);
    for (const WheelGroundContact& c : wheelGroundContacts(terrain, wheel))
      if (c.valid) clearance = std::min(clearance, c.distance_m);
    for (const double side : {-0.5, 0.5}) {
      const Eigen::Vector3d lowest =
          wheel.centre + side * wheel.width_m * wheel.axle + wheel.radius_m * down;
      for (const SolidBox& solid : solids)
        if (solid.footprint.contains(lowest.head<2>()) && lowest.z() > solid.bottom_m)
          clearance = std::min(clearance, lowest.z() - solid.top_m);
    }
  }
  return std::isfinite(clearance) ? clearance : 0.0;
}

void BulletWorld::Impl::addRobot(const ElevationMap& map, const std::vector<SolidBox>& solids,
                                 const RobotParams& robot, const Pose2& start, double cell_ground) {
  // One rigid body: the chassis box with its underside clearance_m above the wheels' contact
  // plane, and the wheels at the corners of the wheel_base x track_width rectangle, axles along
  // the body's y axis, driven by the solver. The body's frame sits at the robot's centre of mass,
  // com_height_m above the contact plane.
  const double r = params.wheel_radius_m, com = robot.com_height_m;
  box_above_com_m = chassisCentreHeight(robot) - com;
  chassis_shape = std::make_unique<btBoxShape>(btVector3(btScalar(0.5 * robot.length_m),
                                                         btScalar(0.5 * robot.width_m),
                                                         btScalar(0.5 * robot.height_m)));
  wheel_shape = std::make_unique<btCylinderShape>(
      btVector3(btScalar(r), btScalar(0.5 * params.wheel_width_m), btScalar(r)));
  // Bullet's default collision margin (4 cm) would round the 4 cm wheels into balls and move
  // their contacts; a few millimetres keep the contact geometry of the real parts.
  chassis_shape->setMargin(btScalar(0.002));
  wheel_shape->setMargin(btScalar(0.002));
  robot_shape = std::make_unique<btCompoundShape>(false, 5);
  btTransform child;
  child.setIdentity();
  child.setOrigin(btVector3(0, 0, btScalar(box_above_com_m)));
  robot_shape->addChildShape(child, chassis_shape.get());
  solver.robot.chassis_child = robot_shape->getNumChildShapes() - 1;
  solver.robot.chassis_friction = params.chassis_friction;
  // Inertia about the robot's centre of mass (parallel axes; the layout is symmetric, so the
  // axes are principal): the chassis a box with its own centre of mass chassisComHeight above
  // the ground, the wheels solid cylinders.
  const double mc = params.chassis_mass_kg, mw = params.wheel_mass_kg;
  const double lx = robot.length_m, ly = robot.width_m, lz = robot.height_m;
  const double dc = chassisComHeight(robot, params) - com;  // chassis COM above the robot's
  const double db = box_above_com_m - dc;                   // box centre above the chassis COM
  Eigen::Vector3d inertia(mc * ((ly * ly + lz * lz) / 12.0 + db * db + dc * dc),
                          mc * ((lx * lx + lz * lz) / 12.0 + db * db + dc * dc),
                          mc * (lx * lx + ly * ly) / 12.0);
  const double w = params.wheel_width_m;
  const Eigen::Vector3d wheel_own(mw * (3 * r * r + w * w) / 12.0, 0.5 * mw * r * r,
                                  mw * (3 * r * r + w * w) / 12.0);
  for (int k = 0; k < 4; ++k) {
    const Eigen::Vector2d xy = wheelPosition(robot, k);
    const Eigen::Vector3d c(xy.x(), xy.y(), r - com);
    inertia += wheel_own + mw * Eigen::Vector3d(c.y() * c.y() + c.z() * c.z(),
                                                c.x() * c.x() + c.z() * c.z(),
                                                c.x() * c.x() + c.y() * c.y());
    child.setOrigin(toBt(c));
    robot_shape->addChildShape(child, wheel_shape.get());
    solver.robot.wheel_child[static_cast<std::size_t>(k)] = robot_shape->getNumChildShapes() - 1;
    solver.robot.centre[static_cast<std::size_t>(k)] = toBt(c);
  }
  solver.robot.max_rim_force_n = params.max_wheel_torque_nm / r;
  // The robot starts on the terrain's tangent plane at the start, its heading kept.
  const Eigen::Vector3d up = terrainNormal(map, start.position());
  const Eigen::Vector3d heading(std::cos(start.yaw), std::sin(start.yaw), 0.0);
  const Eigen::Vector3d forward = (heading - heading.dot(up) * up).normalized();
  Eigen::Matrix3d axes;
  axes << forward, up.cross(forward), up;
  const double ground_z = map.heightAt(start.position()).value_or(cell_ground);
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  base.linear() = axes;
  base.translation() = Eigen::Vector3d(start.x, start.y, ground_z);
  // Resting, not dropped: the lowest wheel edge touches the ground or a solid's top. (A drop
  // of even 2 mm lands with a kick that tips a robot on a slope below its static limit.)
  base.translation() -= wheelClearance(base, robot, solids) * up;
  robot_body = addBody(mc + 4 * mw, robot_shape.get(), toBt(base * Eigen::Translation3d(0, 0, com)),
                       toBt(inertia));
  solver.robot.body = robot_body;
}

BulletWorld::BulletWorld(const ElevationMap& terrain, const RobotParams& robot, const Pose2& start,
                         const BulletRobotParams& params)
    : BulletWorld(terrain, {}, robot, start, params) {}

BulletWorld::BulletWorld(const ElevationMap& terrain, const std::vector<SolidBox>& solids,
                         const RobotParams& robot, const Pose2& start,
                         const BulletRobotParams& params, const EventThresholds& thresholds)
    : impl_(std::make_unique<Impl>()), monitor_(thresholds) {
  params.validate();
  robot.validate();
  const auto range = terrain.heightRange();
  TERRANAV_REQUIRE(range.has_value(), "bullet world", "terrain", "has no known cell", "");
  const auto ground = terrain.cellHeightAt(start.position());
  TERRANAV_REQUIRE(ground.has_value(), "bullet world", "start",
                   "is off the map or on an unknown cell", toText(start.x) + "," + toText(start.y));
  Impl& w = *impl_;
  w.params = params;
  // Skid steering: in a turn at rate w every wheel slides sideways at (wheel_base / 2) w, and
  // with Coulomb friction the moment of the wheels' traction balances that side friction only
  // when the two sides' speeds differ as for a track t + b^2 / t wide. Wheel speeds from that
  // track give the commanded turn rate.
  w.track_width_m =
      robot.track_width_m + robot.wheel_base_m * robot.wheel_base_m / robot.track_width_m;
  w.wheel_ground.registerWith(w.dispatcher);
  w.world.setGravity(toBt(standardGravity()));
  w.world.getSolverInfo().m_numIterations = params.solver_iterations;
  DrivenWheelSolver::configure(w.world.getSolverInfo());
  w.addTerrain(terrain, range->first, range->second, std::hypot(robot.length_m, robot.width_m));
  for (std::size_t i = 0; i < solids.size(); ++i) w.addSolid(solids[i], i);
  w.addRobot(terrain, solids, robot, start, *ground);
}

BulletWorld::~BulletWorld() = default;

void BulletWorld::drive(const Twist& command, double duration_s) {
  TERRANAV_REQUIRE(std::isfinite(command.v) && std::isfinite(command.w), "bullet world", "command",
                   "must be finite", toText(command.v) + "," + toText(command.w));
  TERRANAV_REQUIRE(std::isfinite(duration_s) && duration_s >= 0.0, "bullet world", "duration_s",
                   "must be zero or positive", toText(duration_s));
  Impl& w = *impl_;
  const double dt = w.params.time_step_s;
  const double half_track = 0.5 * w.track_width_m;
  // Left wheels (y > 0) are on the inside of a counter-clockwise turn.
  const double left = (command.v - command.w * half_track) / w.params.wheel_radius_m;
  const double right = (command.v + command.w * half_track) / w.params.wheel_radius_m;
  for (std::size_t k = 0; k < 4; ++k) w.solver.robot.spin_rad_s[k] = k % 2 == 0 ? left : right;
  const long steps = std::lround(duration_s / dt);
  ChassisSample sample;
  sample.command = command;
  for (long i = 0; i < steps; ++i) {
    w.world.stepSimulation(btScalar(dt), 0, btScalar(dt));
    time_s_ += dt;
    // Checked every step: a robot that rolls over keeps tumbling and may end upright.
    sample.time_s = time_s_;
    sample.pose = chassisPose();
    sample.velocity = chassisVelocity();
    sample.terrain_normal = terrainNormal(w.terrain, sample.pose.translation().head<2>());
    sample.chassis_contact = chassisTouches();
    sample.on_map = w.map_geometry.contains(Eigen::Vector2d(sample.pose.translation().head<2>()));
    monitor_.update(sample, dt);
  }
}

void BulletWorld::setGravity(const Eigen::Vector3d& gravity) {
  TERRANAV_REQUIRE(gravity.allFinite(), "bullet world", "gravity", "must be finite",
                   toText(gravity.x()) + "," + toText(gravity.y()) + "," + toText(gravity.z()));
  impl_->world.setGravity(toBt(gravity));
  for (auto& b : impl_->bodies)
    if (!b->isStaticObject()) b->setGravity(toBt(gravity));
}

Eigen::Isometry3d BulletWorld::chassisPose() const {
  btTransform t;
  impl_->robot_body->getMotionState()->getWorldTransform(t);
  return fromBt(t) * Eigen::Translation3d(0, 0, impl_->box_above_com_m);
}

Eigen::Vector3d BulletWorld::chassisVelocity() const {
  return fromBt(impl_->robot_body->getLinearVelocity());
}

bool BulletWorld::chassisTouches() const {
  btDispatcher* dispatcher = impl_->world.getDispatcher();
  const btCollisionObject* robot = impl_->robot_body;
  for (int m = 0; m < dispatcher->getNumManifolds(); ++m) {
    const btPersistentManifold* manifold = dispatcher->getManifoldByIndexInternal(m);
    const bool robot_first = manifold->getBody0() == robot;
    const btCollisionObject* other = robot_first                     ? manifold->getBody1()
                                     : manifold->getBody1() == robot ? manifold->getBody0()
                                                                     : nullptr;
    if (other == nullptr || !other->isStaticObject()) continue;
    for (int c = 0; c < manifold->getNumContacts(); ++c) {
      const btManifoldPoint& point = manifold->getContactPoint(c);
      const int child = robot_first ? point.m_index0 : point.m_index1;
      if (child == impl_->solver.robot.chassis_child && point.getDistance() < btScalar(0.001))
        return true;
    }
  }
  return false;
}

Pose2 BulletWorld::planarPose() const {
  const Eigen::Isometry3d t = chassisPose();
  const Eigen::Vector3d forward = t.linear().col(0);
  return {t.translation().x(), t.translation().y(), std::atan2(forward.y(), forward.x())};
}

double BulletWorld::tiltFromTerrainRad() const {
  const Eigen::Isometry3d t = chassisPose();
  const Eigen::Vector3d normal = terrainNormal(impl_->terrain, t.translation().head<2>());
  const double c = std::clamp(t.linear().col(2).dot(normal), -1.0, 1.0);
  return std::acos(c);
}

}  // namespace terranav
