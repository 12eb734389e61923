#pragma once
// When is an IK solution good enough to send? With the joint limits on, the default walk's p_d is
// not exactly reachable for a third of its samples (the swing AnkleRoll limit, 22.79°, binds while
// the torso sways over the support foot): Levenberg-Marquardt then stops at the best pose the
// limits allow. The controller sends such a solution when the achieved poses are within this
// tolerance of p_d, and counts an IK failure otherwise.

#include "naowalk/kinematics/nao_legs.hpp"

namespace naowalk::control {

// How far the achieved torso and swing-sole poses may be from p_d (eq. 81).
struct PoseTolerance {
  double position_m = 0.002;       // torso and swing sole, m
  double torso_angle_rad = 0.035;  // about 2°: the torso stays upright (eq. 80)
  double swing_angle_rad = 0.21;   // about 12°: the lifted foot may tilt (AnkleRoll limit)
};

// Position and rotation-angle errors of achieved vs desired poses.
struct PoseErrors {
  double torso_position_m = 0.0;
  double torso_angle_rad = 0.0;
  double swing_position_m = 0.0;
  double swing_angle_rad = 0.0;
};

// The errors of `achieved` against `desired` (both in the support-sole frame).
PoseErrors ComputePoseErrors(const kinematics::FootToFootPoses& desired,
                             const kinematics::FootToFootPoses& achieved);

// True when every error is within its tolerance.
bool Within(const PoseErrors& errors, const PoseTolerance& tolerance);

}  // namespace naowalk::control
