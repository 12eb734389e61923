#include "naowalk/model/standing_pose.hpp"

#include <cmath>
#include <numbers>

#include "naowalk/common/error.hpp"

namespace naowalk::model {

LegAngles StandingLegAngles(const UrdfModel& model, double torso_height) {
  RequireFinite("torso_height", torso_height);
  const auto origin_z = [&](std::string_view joint) {
    const UrdfJoint& j = model.joints[static_cast<size_t>(model.JointIndex(joint))];
    return j.X_parent_joint.translation().z();
  };
  const double hip_offset_z = -origin_z("LHipYawPitch");
  const double thigh = -origin_z("LKneePitch");
  const double tibia = -origin_z("LAnklePitch");
  const double foot_height = -origin_z("l_sole_joint");
  // Hip (pitch axis) to ankle (pitch axis), straight down.
  const double d = torso_height - hip_offset_z - foot_height;
  RequireInput(d > std::abs(thigh - tibia) && d <= thigh + tibia, "torso_height",
               "reachable with the legs (hip to ankle " + std::to_string(std::abs(thigh - tibia)) +
                   " .. " + std::to_string(thigh + tibia) + " m)",
               torso_height);
  // Triangle hip-knee-ankle: the thigh leans forward by beta from the vertical, the knee bends by
  // the exterior angle at the knee, the ankle pitch brings the sole back parallel to the torso.
  const double beta = std::acos((thigh * thigh + d * d - tibia * tibia) / (2.0 * thigh * d));
  const double knee =
      std::numbers::pi - std::acos((thigh * thigh + tibia * tibia - d * d) / (2.0 * thigh * tibia));
  const double hip_pitch = -beta;
  const double ankle_pitch = -(hip_pitch + knee);
  LegAngles q = LegAngles::Zero();
  for (Foot foot : {Foot::kLeft, Foot::kRight}) {
    q[LegOffset(foot) + kHipPitch] = hip_pitch;
    q[LegOffset(foot) + kKneePitch] = knee;
    q[LegOffset(foot) + kAnklePitch] = ankle_pitch;
  }
  return q;
}

}  // namespace naowalk::model
