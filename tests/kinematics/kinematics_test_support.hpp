#pragma once
// Helpers shared by the kinematics and ik tests: random rotations and poses, rotation distance,
// random joint vectors and central finite differences of a pose vector.

#include <cmath>
#include <random>

#include "naowalk/common/types.hpp"
#include "naowalk/kinematics/dh_chain.hpp"
#include "naowalk/kinematics/forward_kinematics.hpp"
#include "naowalk/kinematics/quaternion.hpp"
#include "test_support.hpp"

namespace naowalk::testing {

// A rotation drawn uniformly (normalised 4-D Gaussian quaternion).
inline Mat3 RandomRotation(std::mt19937_64& rng) {
  std::normal_distribution<double> normal(0.0, 1.0);
  Quat r(normal(rng), normal(rng), normal(rng), normal(rng));
  return r.normalized().toRotationMatrix();
}

// A pose with a uniform rotation and a translation in [-0.5, 0.5]^3 m.
inline Iso3 RandomPose(std::mt19937_64& rng) {
  Iso3 X = Iso3::Identity();
  X.linear() = RandomRotation(rng);
  X.translation() << Uniform(rng, -0.5, 0.5), Uniform(rng, -0.5, 0.5), Uniform(rng, -0.5, 0.5);
  return X;
}

// Angle (rad) of the rotation between R_a and R_b, accurate near 0 and pi.
inline double RotationAngle(const Mat3& R_a, const Mat3& R_b) {
  const Quat r(R_a.transpose() * R_b);
  return 2.0 * std::atan2(r.vec().norm(), std::abs(r.w()));
}

// A vector of n entries uniform in [lo, hi].
inline Eigen::VectorXd RandomVector(std::mt19937_64& rng, int n, double lo, double hi) {
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i) {
    v(i) = Uniform(rng, lo, hi);
  }
  return v;
}

// A DH chain of n joints with random parameters (|a|, |d| <= 0.15 m, any angles) and random base
// and end transforms.
inline kinematics::DhChain RandomDhChain(std::mt19937_64& rng, int n) {
  kinematics::DhChain chain;
  chain.base = RandomPose(rng);
  chain.end = RandomPose(rng);
  for (int i = 0; i < n; ++i) {
    chain.joints.push_back({Uniform(rng, -0.15, 0.15), Uniform(rng, -3.2, 3.2),
                            Uniform(rng, -0.15, 0.15), Uniform(rng, -3.2, 3.2)});
  }
  return chain;
}

// Central differences (step h) of the pose vector of pose(q), quaternion sign aligned with
// sign_reference; returns 7 x q.size().
template <typename PoseOfQ>
Eigen::MatrixXd FiniteDifferencePoseJacobian(const PoseOfQ& pose, const Eigen::VectorXd& q,
                                             const Vec4& sign_reference, double h = 1e-6) {
  Eigen::MatrixXd J(7, q.size());
  for (Eigen::Index k = 0; k < q.size(); ++k) {
    Eigen::VectorXd plus = q;
    Eigen::VectorXd minus = q;
    plus(k) += h;
    minus(k) -= h;
    J.col(k) = (kinematics::ToPoseVector(pose(plus), sign_reference) -
                kinematics::ToPoseVector(pose(minus), sign_reference)) /
               (2.0 * h);
  }
  return J;
}

}  // namespace naowalk::testing
