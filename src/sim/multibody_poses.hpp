#pragma once
// World poses of a btMultiBody's rigid bodies (private to src/sim): the base, then Bullet's links
// in order; each body frame is at its CoM along its principal axes. Computed down the tree from
// the cached parent-to-link rotations and CoM offsets, as Bullet itself places the colliders.

#include <BulletDynamics/Featherstone/btMultiBody.h>

#include <vector>

#include "bullet_conversions.hpp"

namespace naowalk::sim {

// Fills X_W_B (1 + links entries); world_to_local is scratch.
inline void MultiBodyPoses(const btMultiBody& body, std::vector<btQuaternion>& world_to_local,
                           std::vector<Iso3>& X_W_B) {
  const size_t n = static_cast<size_t>(body.getNumLinks()) + 1;
  world_to_local.resize(n);
  X_W_B.resize(n);
  world_to_local[0] = body.getWorldToBaseRot();
  X_W_B[0].linear() = ToEigen(world_to_local[0].inverse());
  X_W_B[0].translation() = ToEigen(body.getBasePos());
  for (int k = 0; k < body.getNumLinks(); ++k) {
    const size_t parent = static_cast<size_t>(body.getParent(k) + 1);
    const size_t self = static_cast<size_t>(k) + 1;
    world_to_local[self] = body.getParentToLocalRot(k) * world_to_local[parent];
    X_W_B[self].linear() = ToEigen(world_to_local[self].inverse());
    X_W_B[self].translation() =
        X_W_B[parent].translation() + X_W_B[self].linear() * ToEigen(body.getRVector(k));
  }
}

}  // namespace naowalk::sim
