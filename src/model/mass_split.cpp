#include "naowalk/model/mass_split.hpp"

#include <vector>

#include "naowalk/common/nao_layout.hpp"
#include "naowalk/model/standing_pose.hpp"
#include "naowalk/model/urdf_kinematics.hpp"

namespace naowalk::model {

namespace {

// The standing pose the leg offset is taken in: the torso this high over the soles, m.
constexpr double kStandingTorsoHeight = 0.30;

}  // namespace

MassSplit SplitMass(const UrdfModel& model) {
  std::vector<double> q(model.joints.size(), 0.0);
  for (const auto& [name, angle] : kNeutralUpperBody) {
    const int j = model.FindJoint(name);
    if (j >= 0) q[static_cast<std::size_t>(j)] = angle;
  }
  const LegAngles legs_standing = StandingLegAngles(model, kStandingTorsoHeight);
  for (int i = 0; i < kLegJointCount; ++i) {
    q[static_cast<std::size_t>(model.JointIndex(kLegJointNames[static_cast<std::size_t>(i)]))] =
        legs_standing[i];
  }
  const std::vector<Iso3> X_W_links = LinkPoses(model, Iso3::Identity(), q);
  const Iso3 X_torso_W = X_W_links[static_cast<std::size_t>(model.LinkIndex("torso"))].inverse();
  // A link belongs to a leg when a HipYawPitch joint lies on its way to the root.
  const int left_hip = model.JointIndex(kLegJointNames[0]);
  const int right_hip = model.JointIndex(kLegJointNames[kJointsPerLeg]);
  MassSplit split;
  double legs = 0.0;
  Vec3 upper_moment = Vec3::Zero();
  Vec3 left_moment = Vec3::Zero();
  double left = 0.0;
  for (std::size_t l = 0; l < model.links.size(); ++l) {
    const UrdfLink& link = model.links[l];
    bool in_leg = false, in_left = false;
    for (int j = link.parent_joint; j >= 0 && !in_leg;) {
      in_leg = j == left_hip || j == right_hip;
      in_left = j == left_hip;
      j = model
              .links[static_cast<std::size_t>(
                  model.joints[static_cast<std::size_t>(j)].parent_link)]
              .parent_joint;
    }
    const double m = link.inertial.mass;
    split.total += m;
    const Vec3 p_torso_com = X_torso_W * X_W_links[l] * link.inertial.p_link_com;
    if (in_leg) {
      legs += m;
      if (in_left) {
        left += m;
        left_moment += m * p_torso_com;
      }
    } else {
      upper_moment += m * p_torso_com;
    }
  }
  split.leg = legs / 2.0;
  split.p_torso_upper_com = upper_moment / (split.total - legs);
  const Vec3 sole =
      X_torso_W * X_W_links[static_cast<std::size_t>(model.LinkIndex("l_sole"))].translation();
  split.p_leg_com_offset = left_moment / left - 0.5 * sole;
  return split;
}

}  // namespace naowalk::model
