#pragma once
// Base and end transforms applied explicitly (paper eqs. 64-68) instead of as static joints: the
// DH joints alone give F(q) and J(q) in DH frame 0 for frame n, and the constant transforms are
// applied afterwards. Equal to the static-joint Chain of the same DhChain (the tests check it);
// the production code uses the static joints.

#include "naowalk/common/types.hpp"
#include "naowalk/kinematics/chain.hpp"
#include "naowalk/kinematics/dh_chain.hpp"

namespace naowalk::kinematics {

// 7 x n with n <= kMaxChainVariables, never heap-allocated.
using ExplicitJacobian = Eigen::Matrix<double, 7, Eigen::Dynamic, 0, 7, kMaxChainVariables>;

// Eq. 64: F_be(q) = T^b_0 F(q) T^n_e. q has one entry per DH joint (rad).
Iso3 ExplicitForwardKinematics(const DhChain& chain, const Eigen::Ref<const Eigen::VectorXd>& q);

// Eq. 68: J_be = [I 0; 0 H(r)] [I, -R^b_n cpm(p^n_e) R^b_n^T; 0 I] [R^b_0 0; 0 R^b_0] J(q),
// J(q) the eq. 57 Jacobian of frame n in frame 0. r is the quaternion of F_be(q) with the sign
// used in p.
ExplicitJacobian ExplicitPoseJacobian(const DhChain& chain,
                                      const Eigen::Ref<const Eigen::VectorXd>& q, const Vec4& r);

}  // namespace naowalk::kinematics
