#include "naowalk/kinematics/dh.hpp"

#include <cmath>

namespace naowalk::kinematics {

Iso3 DhTransform(double a, double alpha, double d, double theta) {
  const double ct = std::cos(theta);
  const double st = std::sin(theta);
  const double ca = std::cos(alpha);
  const double sa = std::sin(alpha);
  Iso3 T = Iso3::Identity();
  // Eq. 52, row by row.
  T.linear() << ct, -st, 0.0,  //
      st * ca, ct * ca, -sa,   //
      st * sa, ct * sa, ca;
  T.translation() << a, -sa * d, ca * d;
  return T;
}

Iso3 DhTransform(const DhParameters& dh, double q) {
  return DhTransform(dh.a, dh.alpha, dh.d, q + dh.theta_offset);
}

}  // namespace naowalk::kinematics
