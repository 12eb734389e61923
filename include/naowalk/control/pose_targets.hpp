#pragma once
// The IK reference of one controller cycle (paper §3.2.3): LIPM positions in the support-sole
// frame (eqs. 76-79, done by lipm::WalkPlan) with an upright torso and a level swing foot
// (eq. 80), stacked as eq. 81.

#include "naowalk/kinematics/nao_legs.hpp"
#include "naowalk/lipm/walk_plan.hpp"

namespace naowalk::control {

// p_d of eq. 81 for one trajectory sample: torso and swing-sole poses in the support-sole frame,
// both with the identity orientation r_d of eq. 80.
kinematics::FootToFootPoses DesiredPoses(const lipm::WalkSample& sample);

}  // namespace naowalk::control
