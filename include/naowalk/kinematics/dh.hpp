#pragma once
// The Denavit-Hartenberg transform of one revolute joint, modified (Craig) convention
// (paper eq. 52; the NAO's tables in urdf/README.md).

#include "naowalk/common/types.hpp"

namespace naowalk::kinematics {

// Constant DH parameters of one joint: lengths a and d in m, angles alpha and theta_offset in rad.
// The joint angle that enters eq. 52 is theta = q + theta_offset, q being the joint variable.
struct DhParameters {
  double a = 0.0;
  double alpha = 0.0;
  double d = 0.0;
  double theta_offset = 0.0;
};

// Eq. 52: T^{i-1}_i(theta) = RotX(alpha) TransX(a) RotZ(theta) TransZ(d), the pose of joint frame i
// in frame i-1. theta is the full angle (offset included).
Iso3 DhTransform(double a, double alpha, double d, double theta);

// Eq. 52 for the joint variable q: DhTransform(a, alpha, d, q + theta_offset).
Iso3 DhTransform(const DhParameters& dh, double q);

}  // namespace naowalk::kinematics
