#pragma once

#include <BulletCollision/CollisionDispatch/btCollisionCreateFunc.h>

#include "terranav/terrain/elevation_map.hpp"

class btCollisionDispatcher;

namespace terranav {

/// Bullet's contacts between a cylinder wheel and the terrain heightfield, computed from the
/// heightfield's own samples (wheelGroundContacts) instead of one convex-triangle pair at a time:
/// at most one contact per rim edge, each kept in the same manifold slot from step to step so the
/// solver warm-starts it. Register it for every cylinder-terrain pair of a dispatcher; `ground`
/// must hold the heightfield's samples in world coordinates and outlive the dispatcher's pairs.
class WheelGroundCollision {
 public:
  explicit WheelGroundCollision(const ElevationMap& ground);
  ~WheelGroundCollision();
  WheelGroundCollision(const WheelGroundCollision&) = delete;
  WheelGroundCollision& operator=(const WheelGroundCollision&) = delete;

  void registerWith(btCollisionDispatcher& dispatcher);

 private:
  struct CreateFunc : btCollisionAlgorithmCreateFunc {
    const ElevationMap* ground = nullptr;
    btCollisionAlgorithm* CreateCollisionAlgorithm(btCollisionAlgorithmConstructionInfo& info,
                                                   const btCollisionObjectWrapper* body0,
                                                   const btCollisionObjectWrapper* body1) override;
  };
  CreateFunc wheel_first_;
  CreateFunc ground_first_;
};

}  // namespace terranav
