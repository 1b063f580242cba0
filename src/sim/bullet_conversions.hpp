#pragma once
// Eigen <-> Bullet conversions of the sim layer's Bullet code. Private to src/sim.

#include <LinearMath/btTransform.h>
#include <Eigen/Geometry>

namespace terranav {

inline btVector3 toBt(const Eigen::Vector3d& v) {
  return {btScalar(v.x()), btScalar(v.y()), btScalar(v.z())};
}
inline Eigen::Vector3d fromBt(const btVector3& v) { return {v.x(), v.y(), v.z()}; }

inline btTransform toBt(const Eigen::Isometry3d& t) {
  const Eigen::Quaterniond q(t.linear());
  return btTransform(
      btQuaternion(btScalar(q.x()), btScalar(q.y()), btScalar(q.z()), btScalar(q.w())),
      toBt(Eigen::Vector3d(t.translation())));
}

inline Eigen::Isometry3d fromBt(const btTransform& t) {
  const btQuaternion q = t.getRotation();
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()).toRotationMatrix();
  out.translation() = fromBt(t.getOrigin());
  return out;
}

}  // namespace terranav
