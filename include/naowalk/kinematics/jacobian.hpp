#pragma once
// Jacobians of a Chain's end effectors: the explicit geometric form of eq. 57 (with alias joints
// adding to their variable's column and static joints contributing none) and the pose Jacobian of
// eq. 61, the derivative of p = [o; r] (eq. 55) with respect to the chain variables. For an
// intermediate end effector the columns of joints behind it are zero (eq. 63).

#include "naowalk/common/types.hpp"
#include "naowalk/kinematics/chain.hpp"
#include "naowalk/kinematics/forward_kinematics.hpp"

namespace naowalk::kinematics {

// Eq. 57: column k = sum over the joints i driven by variable k (preceding end effector `k_ee`)
// of [z_i x (o_ee - o_i); z_i], all in the base frame, so [v; omega] = J dq/dt for the end
// effector's origin (m/s, rad/s). J must have chain.variable_count() columns; data must come from
// ForwardKinematics. Throws InputError on a size mismatch.
void GeometricJacobian(const Chain& chain, const ChainData& data, int k_ee,
                       Eigen::Ref<Eigen::Matrix<double, 6, Eigen::Dynamic>> J);

// Eq. 61: Jr = [I 0; 0 H(r)] J, the 7 x n derivative of [o; r] where r is the end effector's
// quaternion with the sign used in p (H(-r) = -H(r)).
void PoseJacobian(const Chain& chain, const ChainData& data, int k_ee, const Vec4& r,
                  Eigen::Ref<Eigen::Matrix<double, 7, Eigen::Dynamic>> Jr);

}  // namespace naowalk::kinematics
