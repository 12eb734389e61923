#pragma once
// A pose on the ground plane: position (x, y) and heading (yaw about z). The footstep planner's
// unit: a sole resting on the floor, or the walking body's frame.

#include <cmath>

#include "naowalk/common/types.hpp"

namespace naowalk::control {

struct GroundPose {
  double x = 0.0;    // m
  double y = 0.0;    // m
  double yaw = 0.0;  // rad

  // This pose followed by `local`, given in this pose's frame.
  GroundPose Then(const GroundPose& local) const {
    const double c = std::cos(yaw), s = std::sin(yaw);
    return {x + c * local.x - s * local.y, y + s * local.x + c * local.y, yaw + local.yaw};
  }
  // `other` in this pose's frame.
  GroundPose Local(const GroundPose& other) const {
    const double c = std::cos(yaw), s = std::sin(yaw);
    const double dx = other.x - x, dy = other.y - y;
    return {c * dx + s * dy, -s * dx + c * dy, other.yaw - yaw};
  }
  // A point given in this pose's frame, in the parent frame.
  Vec2 Apply(const Vec2& p) const {
    const double c = std::cos(yaw), s = std::sin(yaw);
    return {x + c * p.x() - s * p.y(), y + s * p.x() + c * p.y()};
  }
  // The 3D transform on the floor (z = 0).
  Iso3 ToIso3() const {
    Iso3 X = Iso3::Identity();
    X.linear() = Eigen::AngleAxisd(yaw, Vec3::UnitZ()).toRotationMatrix();
    X.translation() = Vec3(x, y, 0.0);
    return X;
  }
};

// The pose a fraction s in [0, 1] of the way from a to b (yaw along the shorter way).
inline GroundPose Interpolate(const GroundPose& a, const GroundPose& b, double s) {
  const double dyaw = std::remainder(b.yaw - a.yaw, 2.0 * M_PI);
  return {a.x + s * (b.x - a.x), a.y + s * (b.y - a.y), a.yaw + s * dyaw};
}

}  // namespace naowalk::control
