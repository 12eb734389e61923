#pragma once
// Orientation as a unit quaternion in the paper's 4-vector order r = [x y z w] = [r; r0]
// (eq. 54: r = v sin(phi/2), r0 = cos(phi/2) for a rotation by phi about the unit axis v),
// the cross-product matrix (eq. 59) and the quaternion-rate map H(r) (eq. 60).
//
// Sign: r and -r are the same rotation. QuaternionFromRotation returns the representative with
// r0 >= 0 (at r0 = 0, phi = pi, the one whose largest-magnitude component is positive).
// Code that subtracts quaternions (the IK residual p(q) - p_d) first maps r(q) with
// AlignedQuaternion(r, r_d) onto the hemisphere of the target, so the difference is always the
// shorter of r - r_d and -r - r_d: it never jumps by a sign flip while the rotation error stays
// below pi, and its norm is continuous everywhere. The Jacobian of that aligned r uses the same
// sign (H(-r) = -H(r)), so residual and Jacobian always agree.

#include "naowalk/common/types.hpp"

namespace naowalk::kinematics {

// Unit quaternion [x y z w] of a rotation matrix (Appendix B's result, eq. 54). Computed by
// Shepperd's method (square root of the largest of 1 + tr, 1 + 2 R_ii - tr), which is accurate for
// every rotation including angles near 0 and near pi; Appendix B's eigenvector/atan2 route gives
// the same quaternion (the tests compare them). R must be a rotation matrix.
Vec4 QuaternionFromRotation(const Mat3& R);

// The rotation matrix of a unit quaternion [x y z w].
Mat3 RotationFromQuaternion(const Vec4& r);

// r or -r, whichever has a non-negative dot product with reference (see the sign note above).
Vec4 AlignedQuaternion(const Vec4& r, const Vec4& reference);

// Eq. 59: cpm(v) with cpm(v) x = v x x.
Mat3 CrossProductMatrix(const Vec3& v);

// Eq. 60: H(r) with dr/dt = H(r) omega for the angular velocity omega expressed in the frame the
// rotation maps into (the base frame). H = 1/2 [r0 I - cpm(r); -r^T]. The paper prints +r^T in
// the last row; d/dt cos(phi/2) = -1/2 sin(phi/2) dphi/dt gives the minus sign, and the
// finite-difference tests confirm it.
Eigen::Matrix<double, 4, 3> QuaternionRateMatrix(const Vec4& r);

}  // namespace naowalk::kinematics
