#include "driven_wheel_solver.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

#include <BulletCollision/NarrowPhaseCollision/btPersistentManifold.h>

namespace terranav {
namespace {

void apply(btSolverBody& a, btSolverBody& b, btSolverConstraint& c, btScalar delta) {
  c.m_appliedImpulse = btScalar(c.m_appliedImpulse) + delta;
  a.internalApplyImpulse(c.m_contactNormal1 * a.internalGetInvMass(), c.m_angularComponentA, delta);
  b.internalApplyImpulse(c.m_contactNormal2 * b.internalGetInvMass(), c.m_angularComponentB, delta);
}

}  // namespace

void DrivenWheelSolver::configure(btContactSolverInfo& info) {
  info.m_solverMode |= SOLVER_USE_2_FRICTION_DIRECTIONS | SOLVER_ENABLE_FRICTION_DIRECTION_CACHING;
  info.m_solverMode &=
      ~(SOLVER_RANDMIZE_ORDER | SOLVER_INTERLEAVE_CONTACT_AND_FRICTION_CONSTRAINTS);
}

void DrivenWheelSolver::convertContacts(btPersistentManifold** manifolds, int num_manifolds,
                                        const btContactSolverInfo& info) {
  driven_points_.clear();
  if (robot.body != nullptr) prepareRobotContacts(manifolds, num_manifolds);
  btSequentialImpulseConstraintSolver::convertContacts(manifolds, num_manifolds, info);
}

void DrivenWheelSolver::prepareRobotContacts(btPersistentManifold** manifolds, int num_manifolds) {
  // A wheel's contact sticks where the ground moves at the wheel's surface velocity relative to
  // the body, omega axle x (p - centre); its first friction row rolls (perpendicular to the axle),
  // the second slides sideways.
  std::array<int, 4> contacts_of{};
  const btTransform& pose = robot.body->getWorldTransform();
  const btVector3 axle = pose.getBasis() * robot.axle;
  for (int m = 0; m < num_manifolds; ++m) {
    btPersistentManifold* manifold = manifolds[m];
    const bool robot_a = manifold->getBody0() == robot.body;
    const bool robot_b = !robot_a && manifold->getBody1() == robot.body;
    const btCollisionObject* other = robot_a ? manifold->getBody1() : manifold->getBody0();
    for (int i = 0; i < manifold->getNumContacts(); ++i) {
      btManifoldPoint& cp = manifold->getContactPoint(i);
      cp.m_contactPointFlags &= ~BT_CONTACT_FLAG_LATERAL_FRICTION_INITIALIZED;
      if (!(robot_a || robot_b) || cp.getDistance() > manifold->getContactProcessingThreshold())
        continue;
      const int child = robot_a ? cp.m_index0 : cp.m_index1;
      if (child == robot.chassis_child) {  // as btManifoldResult combines, with its clamp
        cp.m_combinedFriction =
            std::min(btScalar(robot.chassis_friction) * other->getFriction(), btScalar(10));
        continue;
      }
      const auto wheel = std::find(robot.wheel_child.begin(), robot.wheel_child.end(), child);
      if (wheel == robot.wheel_child.end()) continue;
      const auto k = static_cast<std::size_t>(wheel - robot.wheel_child.begin());
      const btVector3& normal = cp.m_normalWorldOnB;
      btVector3 rolling = axle.cross(normal);
      if (rolling.length2() < btScalar(1e-6)) continue;  // the wheel's side face: plain friction
      rolling.normalize();
      const btVector3 side = normal.cross(rolling);
      const btVector3 on_robot = robot_a ? cp.getPositionWorldOnA() : cp.getPositionWorldOnB();
      const btVector3 surface =
          btScalar(robot.spin_rad_s[k]) * axle.cross(on_robot - pose * robot.centre[k]);
      // Friction rows target dir . (v_A - v_B); sticking means v_robot + surface = 0.
      const btScalar sign = robot_a ? btScalar(-1) : btScalar(1);
      cp.m_lateralFrictionDir1 = rolling;
      cp.m_lateralFrictionDir2 = side;
      cp.m_contactMotion1 = sign * rolling.dot(surface);
      cp.m_contactMotion2 = sign * side.dot(surface);
      cp.m_frictionCFM = 0;
      cp.m_contactPointFlags |= BT_CONTACT_FLAG_LATERAL_FRICTION_INITIALIZED;
      ++contacts_of[k];
      driven_points_.push_back({&cp, k, 0});
    }
  }
  // The motor's force is shared by the wheel's contacts.
  for (DrivenPoint& d : driven_points_)
    d.rolling_limit = btScalar(robot.max_rim_force_n / contacts_of[d.wheel]);
}

btScalar DrivenWheelSolver::solveGroupCacheFriendlySetup(
    btCollisionObject** bodies, int num_bodies, btPersistentManifold** manifolds, int num_manifolds,
    btTypedConstraint** constraints, int num_constraints, const btContactSolverInfo& info,
    btIDebugDraw* debug) {
  const btScalar out = btSequentialImpulseConstraintSolver::solveGroupCacheFriendlySetup(
      bodies, num_bodies, manifolds, num_manifolds, constraints, num_constraints, info, debug);
  const int rows = m_tmpSolverContactFrictionConstraintPool.size();
  rolling_limits_.assign(static_cast<std::size_t>(rows / 2),
                         std::numeric_limits<btScalar>::infinity());
  for (int j = 0; j + 1 < rows; j += 2) {
    const btSolverConstraint& contact =
        m_tmpSolverContactConstraintPool[m_tmpSolverContactFrictionConstraintPool[j]
                                             .m_frictionIndex];
    for (const DrivenPoint& d : driven_points_)
      if (d.point == contact.m_originalContactPoint)
        rolling_limits_[static_cast<std::size_t>(j / 2)] = d.rolling_limit;
  }
  return out;
}

btScalar DrivenWheelSolver::solveFrictionPair(btSolverConstraint& rolling, btSolverConstraint& side,
                                              btScalar normal_impulse, btScalar rolling_limit) {
  btSolverBody& a = m_tmpSolverBodyPool[rolling.m_solverBodyIdA];
  btSolverBody& b = m_tmpSolverBodyPool[rolling.m_solverBodyIdB];
  // The pair's velocity response to unit impulses (the 2 x 2 Delassus block W), from the same
  // terms the solver applies impulses with.
  const auto response = [&](const btSolverConstraint& i, const btSolverConstraint& j) {
    return double((i.m_contactNormal1 * a.internalGetInvMass()).dot(j.m_contactNormal1) +
                  i.m_relpos1CrossNormal.dot(j.m_angularComponentA) +
                  (i.m_contactNormal2 * b.internalGetInvMass()).dot(j.m_contactNormal2) +
                  i.m_relpos2CrossNormal.dot(j.m_angularComponentB));
  };
  const double w11 = response(rolling, rolling), w22 = response(side, side);
  const double w12 = 0.5 * (response(rolling, side) + response(side, rolling));
  // Each row's velocity error: its velocity change so far against its target, rhs /
  // jacDiagABInv (friction rows have no relaxation or CFM).
  const auto error = [&](const btSolverConstraint& c) {
    const btScalar v = c.m_contactNormal1.dot(a.m_deltaLinearVelocity) +
                       c.m_relpos1CrossNormal.dot(a.m_deltaAngularVelocity) +
                       c.m_contactNormal2.dot(b.m_deltaLinearVelocity) +
                       c.m_relpos2CrossNormal.dot(b.m_deltaAngularVelocity);
    return double(v) - double(c.m_rhs) / double(c.m_jacDiagABInv);
  };
  const double e1 = error(rolling), e2 = error(side);
  const double l1 = rolling.m_appliedImpulse, l2 = side.m_appliedImpulse;
  const double det = w11 * w22 - w12 * w12;
  if (!(det > 1e-12 * w11 * w22)) return 0;
  // Unconstrained: the impulse that brings both rows' velocity errors to zero.
  double n1 = l1 - (w22 * e1 - w12 * e2) / det;
  double n2 = l2 - (w11 * e2 - w12 * e1) / det;
  const double limit = double(rolling.m_friction) * double(normal_impulse);
  if (n1 * n1 + n2 * n2 > limit * limit) {
    // The point x of the circle |x| = limit nearest u in W's metric: (W + m I) x = W u for the
    // multiplier m > 0. Newton on 1/|x(m)| - 1/limit, concave in m, climbs to it from m = 0.
    const double wu1 = w11 * n1 + w12 * n2, wu2 = w12 * n1 + w22 * n2;
    double m = 0;
    for (int it = 0; it < 30; ++it) {
      const double d11 = w11 + m, d22 = w22 + m, dd = d11 * d22 - w12 * w12;
      n1 = (d22 * wu1 - w12 * wu2) / dd;
      n2 = (d11 * wu2 - w12 * wu1) / dd;
      const double norm = std::sqrt(n1 * n1 + n2 * n2);
      if (std::abs(norm - limit) <= 1e-9 * limit) break;
      // d/dm 1/|x| = x' (W + m I)^-1 x / |x|^3
      const double q1 = (d22 * n1 - w12 * n2) / dd, q2 = (d11 * n2 - w12 * n1) / dd;
      const double slope = (n1 * q1 + n2 * q2) / (norm * norm * norm);
      if (!(slope > 0)) break;
      m = std::max(0.0, m - (1.0 / norm - 1.0 / limit) / slope);
    }
    const double scale = limit / std::sqrt(n1 * n1 + n2 * n2);  // on the circle
    n1 *= scale;
    n2 *= scale;
  }
  n1 = std::clamp(n1, -double(rolling_limit), double(rolling_limit));  // the wheel's motor
  const btScalar d1 = btScalar(n1 - l1), d2 = btScalar(n2 - l2);
  apply(a, b, rolling, d1);
  apply(a, b, side, d2);
  // Squared velocity change, as Bullet's rows report it (impulse / jacDiagABInv).
  const btScalar v1 = d1 / rolling.m_jacDiagABInv, v2 = d2 / side.m_jacDiagABInv;
  return v1 * v1 + v2 * v2;
}

btScalar DrivenWheelSolver::solveSingleIteration(int iteration, btCollisionObject**, int,
                                                 btPersistentManifold**, int, btTypedConstraint**,
                                                 int, const btContactSolverInfo& info,
                                                 btIDebugDraw*) {
  btScalar residual = 0;
  for (int j = 0; j < m_tmpSolverNonContactConstraintPool.size(); ++j) {
    btSolverConstraint& c = m_tmpSolverNonContactConstraintPool[m_orderNonContactConstraintPool[j]];
    if (iteration >= c.m_overrideNumSolverIterations) continue;
    const btScalar r = resolveSingleConstraintRowGeneric(m_tmpSolverBodyPool[c.m_solverBodyIdA],
                                                         m_tmpSolverBodyPool[c.m_solverBodyIdB], c);
    residual = btMax(residual, r * r);
  }
  if (iteration >= info.m_numIterations) return residual;
  for (int j = 0; j < m_tmpSolverContactConstraintPool.size(); ++j) {
    const btSolverConstraint& c = m_tmpSolverContactConstraintPool[m_orderTmpConstraintPool[j]];
    const btScalar r = resolveSingleConstraintRowLowerLimit(
        m_tmpSolverBodyPool[c.m_solverBodyIdA], m_tmpSolverBodyPool[c.m_solverBodyIdB], c);
    residual = btMax(residual, r * r);
  }
  // Bullet puts a contact's two friction rows next to each other, each pointing at its contact.
  const int rows = m_tmpSolverContactFrictionConstraintPool.size();
  assert(rows % 2 == 0 && m_tmpSolverContactRollingFrictionConstraintPool.size() == 0);
  for (int j = 0; j + 1 < rows; j += 2) {
    btSolverConstraint& rolling = m_tmpSolverContactFrictionConstraintPool[j];
    btSolverConstraint& side = m_tmpSolverContactFrictionConstraintPool[j + 1];
    assert(rolling.m_frictionIndex == side.m_frictionIndex);
    const btScalar normal_impulse =
        btScalar(m_tmpSolverContactConstraintPool[rolling.m_frictionIndex].m_appliedImpulse);
    if (normal_impulse > btScalar(0))
      residual =
          btMax(residual, solveFrictionPair(rolling, side, normal_impulse,
                                            rolling_limits_[static_cast<std::size_t>(j / 2)]));
  }
  return residual;
}

}  // namespace terranav
