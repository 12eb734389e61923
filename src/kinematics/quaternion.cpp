#include "naowalk/kinematics/quaternion.hpp"

#include <cmath>

namespace naowalk::kinematics {

Vec4 QuaternionFromRotation(const Mat3& R) {
  const double trace = R.trace();
  // 4 w^2 = 1 + tr, 4 x^2 = 1 + 2 R00 - tr, ...: take the root of the largest (at least 1).
  Vec4 r;
  const double d0 = R(0, 0);
  const double d1 = R(1, 1);
  const double d2 = R(2, 2);
  if (trace >= d0 && trace >= d1 && trace >= d2) {
    const double s = 2.0 * std::sqrt(1.0 + trace);  // 4 w
    r << (R(2, 1) - R(1, 2)) / s, (R(0, 2) - R(2, 0)) / s, (R(1, 0) - R(0, 1)) / s, 0.25 * s;
  } else if (d0 >= d1 && d0 >= d2) {
    const double s = 2.0 * std::sqrt(1.0 + 2.0 * d0 - trace);  // 4 x
    r << 0.25 * s, (R(0, 1) + R(1, 0)) / s, (R(0, 2) + R(2, 0)) / s, (R(2, 1) - R(1, 2)) / s;
  } else if (d1 >= d2) {
    const double s = 2.0 * std::sqrt(1.0 + 2.0 * d1 - trace);  // 4 y
    r << (R(0, 1) + R(1, 0)) / s, 0.25 * s, (R(1, 2) + R(2, 1)) / s, (R(0, 2) - R(2, 0)) / s;
  } else {
    const double s = 2.0 * std::sqrt(1.0 + 2.0 * d2 - trace);  // 4 z
    r << (R(0, 2) + R(2, 0)) / s, (R(1, 2) + R(2, 1)) / s, 0.25 * s, (R(1, 0) - R(0, 1)) / s;
  }
  r.normalize();
  if (r(3) < 0.0) {
    r = -r;
  } else if (r(3) == 0.0) {
    int largest = 0;
    r.head<3>().cwiseAbs().maxCoeff(&largest);
    if (r(largest) < 0.0) {
      r = -r;
    }
  }
  return r;
}

Mat3 RotationFromQuaternion(const Vec4& r) {
  return Quat(r(3), r(0), r(1), r(2)).normalized().toRotationMatrix();
}

Vec4 AlignedQuaternion(const Vec4& r, const Vec4& reference) {
  return r.dot(reference) < 0.0 ? Vec4(-r) : r;
}

Mat3 CrossProductMatrix(const Vec3& v) {
  Mat3 m;
  m << 0.0, -v.z(), v.y(),  //
      v.z(), 0.0, -v.x(),   //
      -v.y(), v.x(), 0.0;
  return m;
}

Eigen::Matrix<double, 4, 3> QuaternionRateMatrix(const Vec4& r) {
  Eigen::Matrix<double, 4, 3> H;
  H.topRows<3>() = 0.5 * (r(3) * Mat3::Identity() - CrossProductMatrix(r.head<3>()));
  H.row(3) = -0.5 * r.head<3>().transpose();
  return H;
}

}  // namespace naowalk::kinematics
