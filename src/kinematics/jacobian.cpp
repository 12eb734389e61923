#include "naowalk/kinematics/jacobian.hpp"

#include "naowalk/common/error.hpp"
#include "naowalk/kinematics/quaternion.hpp"

namespace naowalk::kinematics {

void GeometricJacobian(const Chain& chain, const ChainData& data, int k_ee,
                       Eigen::Ref<Eigen::Matrix<double, 6, Eigen::Dynamic>> J) {
  RequireInput(J.cols() == chain.variable_count(), "Jacobian column count",
               "the chain's variable count", static_cast<double>(J.cols()));
  J.setZero();
  const Vec3 o_ee = EndEffectorPose(chain, data, k_ee).translation();
  const int count = chain.end_effector_joint_count(k_ee);
  for (int i = 0; i < count; ++i) {
    const ChainJoint& joint = chain.joint(i);
    if (joint.type == JointType::kStatic) {
      continue;  // a static joint does not move: no column
    }
    const Iso3& X = data.X_base_joint[static_cast<std::size_t>(i)];
    const Vec3 z = X.linear().col(2);
    // Eq. 57; an alias joint's column is added to its variable's column.
    J.col(joint.variable).head<3>() += z.cross(o_ee - X.translation());
    J.col(joint.variable).tail<3>() += z;
  }
}

void PoseJacobian(const Chain& chain, const ChainData& data, int k_ee, const Vec4& r,
                  Eigen::Ref<Eigen::Matrix<double, 7, Eigen::Dynamic>> Jr) {
  RequireInput(Jr.cols() == chain.variable_count(), "pose Jacobian column count",
               "the chain's variable count", static_cast<double>(Jr.cols()));
  // Eq. 61 applied column by column to eq. 57: [z_i x (o_ee - o_i); H(r) z_i].
  Jr.setZero();
  const Eigen::Matrix<double, 4, 3> H = QuaternionRateMatrix(r);
  const Vec3 o_ee = EndEffectorPose(chain, data, k_ee).translation();
  const int count = chain.end_effector_joint_count(k_ee);
  for (int i = 0; i < count; ++i) {
    const ChainJoint& joint = chain.joint(i);
    if (joint.type == JointType::kStatic) {
      continue;
    }
    const Iso3& X = data.X_base_joint[static_cast<std::size_t>(i)];
    const Vec3 z = X.linear().col(2);
    Jr.col(joint.variable).head<3>() += z.cross(o_ee - X.translation());
    Jr.col(joint.variable).tail<4>() += H * z;
  }
}

}  // namespace naowalk::kinematics
