#include "naowalk/kinematics/forward_kinematics.hpp"

#include <cmath>

#include "naowalk/common/error.hpp"
#include "naowalk/kinematics/quaternion.hpp"

namespace naowalk::kinematics {

ChainData::ChainData() {
  for (Iso3& X : X_base_joint) {
    X.setIdentity();
  }
}

void ForwardKinematics(const Chain& chain, const Eigen::Ref<const Eigen::VectorXd>& q,
                       ChainData& data) {
  RequireInput(q.size() == chain.variable_count(), "joint vector size",
               "the chain's variable count", static_cast<double>(q.size()));
  Mat3 R_prev = Mat3::Identity();
  Vec3 p_prev = Vec3::Zero();
  for (int i = 0; i < chain.joint_count(); ++i) {
    const ChainJoint& joint = chain.joint(i);
    Iso3& X = data.X_base_joint[static_cast<std::size_t>(i)];
    if (joint.type == JointType::kStatic) {
      X.linear().noalias() = R_prev * joint.transform.linear();
      X.translation().noalias() = R_prev * joint.transform.translation();
      X.translation() += p_prev;
    } else {
      // Eq. 52 applied to the previous frame: R_prev RotX(alpha) gives the columns c0, c1, c2;
      // TransX(a) moves along c0, RotZ(theta) turns c0 and c1, TransZ(d) moves along c2.
      const double theta = q(joint.variable) + joint.dh.theta_offset;
      const double ct = std::cos(theta);
      const double st = std::sin(theta);
      const Vec3 c0 = R_prev.col(0);
      const Vec3 c1 = joint.cos_alpha * R_prev.col(1) + joint.sin_alpha * R_prev.col(2);
      const Vec3 c2 = joint.cos_alpha * R_prev.col(2) - joint.sin_alpha * R_prev.col(1);
      X.linear().col(0) = ct * c0 + st * c1;
      X.linear().col(1) = ct * c1 - st * c0;
      X.linear().col(2) = c2;
      X.translation() = p_prev + joint.dh.a * c0 + joint.dh.d * c2;
    }
    R_prev = X.linear();
    p_prev = X.translation();
  }
}

Iso3 EndEffectorPose(const Chain& chain, const ChainData& data, int k) {
  const int count = chain.end_effector_joint_count(k);
  return count == 0 ? Iso3::Identity() : data.X_base_joint[static_cast<std::size_t>(count - 1)];
}

PoseVector ToPoseVector(const Iso3& X, const Vec4& sign_reference) {
  PoseVector p;
  p.head<3>() = X.translation();
  p.tail<4>() = AlignedQuaternion(QuaternionFromRotation(X.linear()), sign_reference);
  return p;
}

}  // namespace naowalk::kinematics
