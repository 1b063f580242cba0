#pragma once
// Bullet's sequential-impulse solver with Coulomb's friction cone and driven wheels. Private to
// src/sim.

#include <array>
#include <vector>

#include <BulletDynamics/ConstraintSolver/btSequentialImpulseConstraintSolver.h>
#include <LinearMath/btVector3.h>

namespace terranav {

/// The robot as the solver sees it: one rigid body whose compound shape holds the chassis and
/// the wheels, each wheel spinning at a commanded rate relative to the body up to a motor force
/// at its rim, and the chassis with a friction coefficient of its own (Bullet gives a body one).
struct DrivenRobot {
  const btCollisionObject* body = nullptr;
  std::array<int, 4> wheel_child{};    ///< compound child index of each wheel
  std::array<btVector3, 4> centre{};   ///< wheel centres in the body frame
  btVector3 axle{0, 1, 0};             ///< spin axis in the body frame (+ spin rolls forward)
  std::array<double, 4> spin_rad_s{};  ///< commanded spin; 0 holds the wheel (brakes)
  double max_rim_force_n = 0.0;        ///< motor torque / wheel radius
  int chassis_child = 0;               ///< compound child index of the chassis
  double chassis_friction = 0.0;       ///< multiplied by the other body's, as Bullet combines
};

/// btSequentialImpulseConstraintSolver with three changes for a wheeled robot:
/// - Each contact's two friction rows are solved as one block, their impulse the point of the
///   circle of radius mu N nearest the sticking impulse in the contact's own mass metric
///   (so the slip is opposite to the friction, Coulomb's law). Bullet's own rigid solver clamps
///   the two rows separately (a box up to 1.4 mu N) and its default single row lets a braked
///   robot creep sideways.
/// - A wheel's contacts stick to the ground at the wheel's surface speed (the friction rows'
///   target velocity), the rolling row's force limited by the wheel's motor: a velocity-
///   controlled wheel whose spin inertia is left out (its mass moves with the body), without
///   separate wheel bodies and hinges, whose chassis-wheel mass ratio made the solver converge
///   slowly.
/// - The chassis' contacts take the chassis' friction, not the body's (the wheels').
/// Needs the modes set by configure; supports what the Bullet world uses (no rolling friction,
/// no randomised or interleaved order, no obsolete constraints).
class DrivenWheelSolver : public btSequentialImpulseConstraintSolver {
 public:
  /// Sets the solver modes this solver needs on `info`.
  static void configure(btContactSolverInfo& info);

  DrivenRobot robot;

 protected:
  void convertContacts(btPersistentManifold** manifolds, int num_manifolds,
                       const btContactSolverInfo& info) override;
  btScalar solveGroupCacheFriendlySetup(btCollisionObject** bodies, int num_bodies,
                                        btPersistentManifold** manifolds, int num_manifolds,
                                        btTypedConstraint** constraints, int num_constraints,
                                        const btContactSolverInfo& info,
                                        btIDebugDraw* debug) override;
  btScalar solveSingleIteration(int iteration, btCollisionObject** bodies, int num_bodies,
                                btPersistentManifold** manifolds, int num_manifolds,
                                btTypedConstraint** constraints, int num_constraints,
                                const btContactSolverInfo& info, btIDebugDraw* debug) override;

 private:
  void prepareRobotContacts(btPersistentManifold** manifolds, int num_manifolds);
  btScalar solveFrictionPair(btSolverConstraint& rolling, btSolverConstraint& side,
                             btScalar normal_impulse, btScalar rolling_limit);

  struct DrivenPoint {
    const btManifoldPoint* point;
    std::size_t wheel;
    btScalar rolling_limit;
  };
  std::vector<DrivenPoint> driven_points_;  // this step's wheel contacts
  std::vector<btScalar> rolling_limits_;    // per friction pair; infinite where not a wheel
};

}  // namespace terranav
