#pragma once
// Forward kinematics of a Chain (paper eq. 53) and the 7-vector pose of eq. 55.

#include <array>

#include "naowalk/common/types.hpp"
#include "naowalk/kinematics/chain.hpp"

namespace naowalk::kinematics {

// Workspace filled by ForwardKinematics: the pose of every joint frame in the chain's base frame.
// Fixed-size, so it can live on the stack; filling it never allocates.
struct ChainData {
  ChainData();  // every pose starts at the identity
  // X_base_joint[i]: pose of the frame after joint i, in the base frame (eq. 53 partial products).
  std::array<Iso3, kMaxChainJoints> X_base_joint;
};

// Eq. 53 with static and alias joints: fills data with T^0_i for every joint i. q holds the
// chain's variables (size chain.variable_count(), rad); throws InputError on a size mismatch.
void ForwardKinematics(const Chain& chain, const Eigen::Ref<const Eigen::VectorXd>& q,
                       ChainData& data);

// Pose of end effector k in the base frame after ForwardKinematics (identity if no joint precedes
// it).
Iso3 EndEffectorPose(const Chain& chain, const ChainData& data, int k);

// Eq. 55: p = [o; r], o in m and r the unit quaternion [x y z w] (eq. 54), both of the pose X.
using PoseVector = Eigen::Matrix<double, 7, 1>;

// Eq. 55 for the pose X; r is the representative of AlignedQuaternion(r, sign_reference).
PoseVector ToPoseVector(const Iso3& X, const Vec4& sign_reference = Vec4(0.0, 0.0, 0.0, 1.0));

}  // namespace naowalk::kinematics
