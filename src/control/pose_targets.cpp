#include "naowalk/control/pose_targets.hpp"

namespace naowalk::control {

kinematics::FootToFootPoses DesiredPoses(const lipm::WalkSample& sample) {
  kinematics::FootToFootPoses desired{Iso3::Identity(), Iso3::Identity()};  // r_d, eq. 80
  desired.X_S_torso.translation() = sample.p_S_torso;                       // eq. 81, rows 1-3
  desired.X_S_swing.translation() = sample.p_S_swing;                       // eq. 81, rows 8-10
  return desired;
}

}  // namespace naowalk::control
