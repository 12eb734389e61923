#pragma once
// Eigen aliases used across modules. Units SI; frames x forward, y left, z up (README.md,
// Conventions).

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace naowalk {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;
using Vec4 = Eigen::Vector4d;
using Mat3 = Eigen::Matrix3d;
using Mat4 = Eigen::Matrix4d;
using Iso3 = Eigen::Isometry3d;  // a rigid transform; X_AB maps B coordinates to A coordinates
using Quat = Eigen::Quaterniond;

// Which foot a quantity belongs to.
enum class Foot { kLeft = 0, kRight = 1 };

// The other foot.
constexpr Foot Other(Foot foot) { return foot == Foot::kLeft ? Foot::kRight : Foot::kLeft; }

// "left" or "right".
constexpr const char* Name(Foot foot) { return foot == Foot::kLeft ? "left" : "right"; }

}  // namespace naowalk
