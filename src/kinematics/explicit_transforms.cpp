#include "naowalk/kinematics/explicit_transforms.hpp"

#include <array>

#include "naowalk/common/error.hpp"
#include "naowalk/kinematics/quaternion.hpp"

namespace naowalk::kinematics {
namespace {

// T^0_i for i = 1..n (eq. 53 partial products of the DH joints alone).
std::array<Iso3, kMaxChainVariables> DhFrames(const DhChain& chain,
                                              const Eigen::Ref<const Eigen::VectorXd>& q) {
  RequireInput(static_cast<std::size_t>(q.size()) == chain.joints.size(), "joint vector size",
               "the DH joint count", static_cast<double>(q.size()));
  RequireInput(chain.joints.size() <= static_cast<std::size_t>(kMaxChainVariables),
               "DH joint count", "<= 12 (kMaxChainVariables)",
               static_cast<double>(chain.joints.size()));
  std::array<Iso3, kMaxChainVariables> frames;
  Iso3 X = Iso3::Identity();
  for (std::size_t i = 0; i < chain.joints.size(); ++i) {
    X = X * DhTransform(chain.joints[i], q(static_cast<Eigen::Index>(i)));
    frames[i] = X;
  }
  return frames;
}

}  // namespace

Iso3 ExplicitForwardKinematics(const DhChain& chain, const Eigen::Ref<const Eigen::VectorXd>& q) {
  const auto frames = DhFrames(chain, q);
  const Iso3 F = chain.joints.empty() ? Iso3::Identity() : frames[chain.joints.size() - 1];
  return chain.base * F * chain.end;  // eq. 64
}

ExplicitJacobian ExplicitPoseJacobian(const DhChain& chain,
                                      const Eigen::Ref<const Eigen::VectorXd>& q, const Vec4& r) {
  const auto frames = DhFrames(chain, q);
  const auto n = static_cast<Eigen::Index>(chain.joints.size());
  const Iso3 X_0_n = n == 0 ? Iso3::Identity() : frames[chain.joints.size() - 1];
  // Eq. 57 in frame 0 for the origin of frame n. Frame i's z axis and origin are those of the
  // joint's own DH frame (RotZ(theta) TransZ(d) keep the joint axis on z).
  Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, kMaxChainVariables> J(6, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const Iso3& X = frames[static_cast<std::size_t>(i)];
    const Vec3 z = X.linear().col(2);
    J.col(i) << z.cross(X_0_n.translation() - X.translation()), z;
  }
  const Mat3 R_b_0 = chain.base.linear();
  const Mat3 R_b_n = R_b_0 * X_0_n.linear();
  // Eq. 65: rotate both blocks into the base frame b.
  Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, kMaxChainVariables> J_b(6, n);
  J_b.topRows<3>() = R_b_0 * J.topRows<3>();
  J_b.bottomRows<3>() = R_b_0 * J.bottomRows<3>();
  // Eq. 67: move the linear velocity from the origin of frame n to that of frame e.
  J_b.topRows<3>() -=
      R_b_n * CrossProductMatrix(chain.end.translation()) * R_b_n.transpose() * J_b.bottomRows<3>();
  // Eq. 68: the quaternion rate map of eq. 60.
  ExplicitJacobian J_be(7, n);
  J_be.topRows<3>() = J_b.topRows<3>();
  J_be.bottomRows<4>() = QuaternionRateMatrix(r) * J_b.bottomRows<3>();
  return J_be;
}

}  // namespace naowalk::kinematics
