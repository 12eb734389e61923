#include "naowalk/kinematics/chain.hpp"

#include <cmath>

#include "naowalk/common/error.hpp"

namespace naowalk::kinematics {

ChainJoint& Chain::Append(JointType type) {
  RequireInput(joint_count_ < kMaxChainJoints, "chain joint count", "< 24 (kMaxChainJoints)",
               joint_count_ + 1);
  ChainJoint& joint = joints_[static_cast<std::size_t>(joint_count_++)];
  joint = ChainJoint{};
  joint.type = type;
  return joint;
}

int Chain::AddRevolute(const DhParameters& dh) {
  RequireInput(variable_count_ < kMaxChainVariables, "chain variable count",
               "<= 12 (kMaxChainVariables)", variable_count_ + 1);
  ChainJoint& joint = Append(JointType::kRevolute);
  joint.dh = dh;
  joint.cos_alpha = std::cos(dh.alpha);
  joint.sin_alpha = std::sin(dh.alpha);
  joint.variable = variable_count_++;
  return joint.variable;
}

void Chain::AddAlias(const DhParameters& dh, int variable) {
  RequireInput(variable >= 0 && variable < variable_count_, "alias variable",
               "an existing chain variable", variable);
  ChainJoint& joint = Append(JointType::kAlias);
  joint.dh = dh;
  joint.cos_alpha = std::cos(dh.alpha);
  joint.sin_alpha = std::sin(dh.alpha);
  joint.variable = variable;
}

void Chain::AddStatic(const Iso3& X_prev_this) {
  ChainJoint& joint = Append(JointType::kStatic);
  joint.transform = X_prev_this;
}

int Chain::AddEndEffector() {
  RequireInput(end_effector_count_ < kMaxEndEffectors, "chain end effector count",
               "<= 2 (kMaxEndEffectors)", end_effector_count_ + 1);
  end_effector_joint_counts_[static_cast<std::size_t>(end_effector_count_)] = joint_count_;
  return end_effector_count_++;
}

}  // namespace naowalk::kinematics
