#include "naowalk/kinematics/quaternion.hpp"

#include <Eigen/Eigenvalues>
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>
#include <vector>

#include "kinematics/kinematics_test_support.hpp"

namespace nk = naowalk::kinematics;
using naowalk::Mat3;
using naowalk::Vec3;
using naowalk::Vec4;
using naowalk::testing::MaxAbsDiff;
using naowalk::testing::RandomRotation;
using naowalk::testing::SeededRng;
using naowalk::testing::Uniform;

namespace {

constexpr double kPi = std::numbers::pi;

Mat3 AxisAngle(const Vec3& axis, double angle) {
  return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
}

// Appendix B, independently: axis v = unit eigenvector of M for eigenvalue 1, angle
// phi = atan2(vect(M).v, (tr M - 1) / 2), quaternion by eq. 54.
Vec4 AppendixBQuaternion(const Mat3& M) {
  Eigen::EigenSolver<Mat3> solver(M);
  int best = 0;
  (solver.eigenvalues().array() - 1.0).abs().minCoeff(&best);
  const Vec3 v = solver.eigenvectors().col(best).real().normalized();
  const Vec3 vect = 0.5 * Vec3(M(2, 1) - M(1, 2), M(0, 2) - M(2, 0), M(1, 0) - M(0, 1));
  const double phi = std::atan2(vect.dot(v), 0.5 * (M.trace() - 1.0));
  Vec4 r;
  r << v * std::sin(phi / 2.0), std::cos(phi / 2.0);
  return r;
}

// Equal up to the sign ambiguity r ~ -r.
double QuaternionDistance(const Vec4& a, const Vec4& b) {
  return std::min((a - b).norm(), (a + b).norm());
}

}  // namespace

TEST_CASE("Quaternion round trip for random rotations", "[kinematics]") {
  auto rng = SeededRng(2);
  for (int n = 0; n < 10000; ++n) {
    const Mat3 R = RandomRotation(rng);
    const Vec4 r = nk::QuaternionFromRotation(R);
    REQUIRE(std::abs(r.norm() - 1.0) < 1e-15);
    REQUIRE(r(3) >= 0.0);
    REQUIRE(MaxAbsDiff(nk::RotationFromQuaternion(r), R) < 1e-14);
  }
}

TEST_CASE("Quaternion round trip at angles near 0 and near pi", "[kinematics]") {
  auto rng = SeededRng(3);
  const std::vector<double> angles = {0.0,        1e-15,      1e-12,       1e-8,        1e-4,
                                      kPi - 1e-4, kPi - 1e-8, kPi - 1e-12, kPi - 1e-15, kPi};
  std::vector<Vec3> axes = {Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ(), Vec3(1, 1, 1),
                            Vec3(-1, 2, 0.5)};
  for (int n = 0; n < 200; ++n) {
    axes.push_back(RandomRotation(rng).col(0));
  }
  for (const Vec3& axis : axes) {
    for (const double angle : angles) {
      const Mat3 R = AxisAngle(axis, angle);
      const Vec4 r = nk::QuaternionFromRotation(R);
      Vec4 expected;
      expected << axis.normalized() * std::sin(angle / 2.0), std::cos(angle / 2.0);  // eq. 54
      INFO("angle " << angle << " axis " << axis.transpose());
      REQUIRE(MaxAbsDiff(nk::RotationFromQuaternion(r), R) < 1e-14);
      REQUIRE(QuaternionDistance(r, expected) < 1e-14);
    }
  }
}

TEST_CASE("QuaternionFromRotation agrees with Appendix B's eigenvector method", "[kinematics]") {
  auto rng = SeededRng(4);
  for (int n = 0; n < 2000; ++n) {
    const Mat3 R = AxisAngle(RandomRotation(rng).col(0), Uniform(rng, 1e-3, kPi));
    REQUIRE(QuaternionDistance(nk::QuaternionFromRotation(R), AppendixBQuaternion(R)) < 1e-10);
  }
}

TEST_CASE("AlignedQuaternion picks the representative nearer the reference", "[kinematics]") {
  const Vec4 r(0.1, -0.2, 0.3, -0.9);
  const Vec4 reference(0.0, 0.0, 0.0, 1.0);
  REQUIRE(MaxAbsDiff(nk::AlignedQuaternion(r, reference), -r) == 0.0);
  REQUIRE(MaxAbsDiff(nk::AlignedQuaternion(-r, reference), -r) == 0.0);
  REQUIRE(nk::AlignedQuaternion(r, reference).dot(reference) >= 0.0);
}

TEST_CASE("CrossProductMatrix times x is the cross product (eq. 59)", "[kinematics]") {
  auto rng = SeededRng(5);
  for (int n = 0; n < 100; ++n) {
    const Vec3 v = RandomRotation(rng).col(0) * Uniform(rng, 0.1, 3.0);
    const Vec3 x = RandomRotation(rng).col(1) * Uniform(rng, 0.1, 3.0);
    REQUIRE(MaxAbsDiff(nk::CrossProductMatrix(v) * x, v.cross(x)) < 1e-15);
  }
}

TEST_CASE("H(r) maps the angular velocity to the quaternion rate (eq. 60)", "[kinematics]") {
  auto rng = SeededRng(6);
  const double h = 1e-6;
  for (int n = 0; n < 1000; ++n) {
    const Mat3 R = RandomRotation(rng);
    const Vec3 omega = RandomRotation(rng).col(2) * Uniform(rng, 0.1, 2.0);
    const Vec4 r = nk::QuaternionFromRotation(R);
    // R(t) = exp(cpm(omega) t) R: omega is expressed in the frame R maps into.
    const Vec4 r_plus = nk::AlignedQuaternion(
        nk::QuaternionFromRotation(AxisAngle(omega, omega.norm() * h) * R), r);
    const Vec4 r_minus = nk::AlignedQuaternion(
        nk::QuaternionFromRotation(AxisAngle(omega, -omega.norm() * h) * R), r);
    const Vec4 rate = (r_plus - r_minus) / (2.0 * h);
    REQUIRE(MaxAbsDiff(nk::QuaternionRateMatrix(r) * omega, rate) < 1e-8);
  }
}
