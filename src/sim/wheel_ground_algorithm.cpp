#include "wheel_ground_algorithm.hpp"

#include <new>

#include <BulletCollision/CollisionDispatch/btActivatingCollisionAlgorithm.h>
#include <BulletCollision/CollisionDispatch/btCollisionDispatcher.h>
#include <BulletCollision/CollisionDispatch/btCollisionObjectWrapper.h>
#include <BulletCollision/CollisionDispatch/btManifoldResult.h>
#include <BulletCollision/CollisionShapes/btCylinderShape.h>

#include "bullet_conversions.hpp"
#include "terranav/sim/wheel_ground_contact.hpp"

namespace terranav {
namespace {

class WheelGroundAlgorithm : public btActivatingCollisionAlgorithm {
 public:
  WheelGroundAlgorithm(const btCollisionAlgorithmConstructionInfo& info,
                       const btCollisionObjectWrapper* wheel,
                       const btCollisionObjectWrapper* ground, const ElevationMap& map,
                       bool ground_first)
      : btActivatingCollisionAlgorithm(info, wheel, ground),
        map_(map),
        ground_first_(ground_first),
        manifold_(m_dispatcher->getNewManifold(wheel->getCollisionObject(),
                                               ground->getCollisionObject())) {}

  ~WheelGroundAlgorithm() override { m_dispatcher->releaseManifold(manifold_); }

  void processCollision(const btCollisionObjectWrapper* body0,
                        const btCollisionObjectWrapper* body1, const btDispatcherInfo&,
                        btManifoldResult* result) override {
    const btCollisionObjectWrapper* wheel = ground_first_ ? body1 : body0;
    const btCollisionObjectWrapper* ground = ground_first_ ? body0 : body1;
    const auto* shape = static_cast<const btCylinderShape*>(wheel->getCollisionShape());
    const int axis = shape->getUpAxis();
    const btTransform& pose = wheel->getWorldTransform();
    WheelGeometry geometry;
    geometry.centre = fromBt(pose.getOrigin());
    geometry.axle = fromBt(pose.getBasis().getColumn(axis));
    const btVector3 half = shape->getHalfExtentsWithMargin();
    geometry.radius_m = half[(axis + 1) % 3];
    geometry.width_m = 2.0 * half[axis];
    const auto contacts = wheelGroundContacts(map_, geometry);

    result->setPersistentManifold(manifold_);
    const btScalar reach = manifold_->getContactBreakingThreshold();
    const btCollisionObject* a = wheel->getCollisionObject();
    const btCollisionObject* b = ground->getCollisionObject();
    for (int edge = 0; edge < 2; ++edge) {
      const WheelGroundContact& c = contacts[static_cast<std::size_t>(edge)];
      const int slot = slotOf(edge);
      if (!c.valid || c.distance_m > reach) {
        if (slot >= 0) manifold_->removeContactPoint(slot);
        continue;
      }
      const btVector3 on_a = toBt(c.point_on_wheel);
      const btVector3 normal = toBt(c.normal);
      const btVector3 on_b = on_a - normal * btScalar(c.distance_m);
      // Local points in the collision objects' frames: the wheel may be a child of the robot's
      // compound shape, and Bullet refreshes the manifold with the objects' transforms.
      btManifoldPoint point(a->getWorldTransform().invXform(on_a),
                            b->getWorldTransform().invXform(on_b), normal, btScalar(c.distance_m));
      point.m_positionWorldOnA = on_a;
      point.m_positionWorldOnB = on_b;
      point.m_combinedFriction = btManifoldResult::calculateCombinedFriction(a, b);
      point.m_combinedRestitution = btManifoldResult::calculateCombinedRestitution(a, b);
      point.m_combinedRollingFriction = btManifoldResult::calculateCombinedRollingFriction(a, b);
      point.m_combinedSpinningFriction = btManifoldResult::calculateCombinedSpinningFriction(a, b);
      point.m_partId0 = edge;
      point.m_index0 = wheel->m_index;  // the wheel's child index in a compound, else -1
      if (slot >= 0)
        manifold_->replaceContactPoint(point, slot);
      else
        manifold_->addManifoldPoint(point);
    }
  }

  btScalar calculateTimeOfImpact(btCollisionObject*, btCollisionObject*, const btDispatcherInfo&,
                                 btManifoldResult*) override {
    return btScalar(1);  // no continuous collision detection
  }

  void getAllContactManifolds(btManifoldArray& manifolds) override {
    manifolds.push_back(manifold_);
  }

 private:
  int slotOf(int edge) const {
    for (int i = 0; i < manifold_->getNumContacts(); ++i)
      if (manifold_->getContactPoint(i).m_partId0 == edge) return i;
    return -1;
  }

  const ElevationMap& map_;
  bool ground_first_;
  btPersistentManifold* manifold_;
};

}  // namespace

WheelGroundCollision::WheelGroundCollision(const ElevationMap& ground) {
  wheel_first_.ground = &ground;
  ground_first_.ground = &ground;
  ground_first_.m_swapped = true;
}

WheelGroundCollision::~WheelGroundCollision() = default;

void WheelGroundCollision::registerWith(btCollisionDispatcher& dispatcher) {
  dispatcher.registerCollisionCreateFunc(CYLINDER_SHAPE_PROXYTYPE, TERRAIN_SHAPE_PROXYTYPE,
                                         &wheel_first_);
  dispatcher.registerCollisionCreateFunc(TERRAIN_SHAPE_PROXYTYPE, CYLINDER_SHAPE_PROXYTYPE,
                                         &ground_first_);
}

btCollisionAlgorithm* WheelGroundCollision::CreateFunc::CreateCollisionAlgorithm(
    btCollisionAlgorithmConstructionInfo& info, const btCollisionObjectWrapper* body0,
    const btCollisionObjectWrapper* body1) {
  void* memory = info.m_dispatcher1->allocateCollisionAlgorithm(sizeof(WheelGroundAlgorithm));
  return m_swapped ? new (memory) WheelGroundAlgorithm(info, body1, body0, *ground, true)
                   : new (memory) WheelGroundAlgorithm(info, body0, body1, *ground, false);
}

}  // namespace terranav
