#pragma once
// Eigen <-> Bullet value conversions (private to src/sim; Bullet in double precision).

#include <LinearMath/btTransform.h>

#include "naowalk/common/types.hpp"

namespace naowalk::sim {

inline btVector3 ToBt(const Vec3& v) { return btVector3(v.x(), v.y(), v.z()); }
inline Vec3 ToEigen(const btVector3& v) { return Vec3(v.x(), v.y(), v.z()); }
inline btQuaternion ToBt(const Mat3& R) {
  const Quat q(R);
  return btQuaternion(q.x(), q.y(), q.z(), q.w());
}
// The rotation matrix of a unit quaternion.
inline Mat3 ToEigen(const btQuaternion& q) {
  return Quat(q.w(), q.x(), q.y(), q.z()).toRotationMatrix();
}
inline btTransform ToBt(const Iso3& X) {
  return btTransform(ToBt(Mat3(X.linear())), ToBt(Vec3(X.translation())));
}

}  // namespace naowalk::sim
