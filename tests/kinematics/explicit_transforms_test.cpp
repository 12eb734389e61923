#include "naowalk/kinematics/explicit_transforms.hpp"

#include <catch2/catch.hpp>

#include "kinematics/kinematics_test_support.hpp"
#include "naowalk/kinematics/chain_reversal.hpp"
#include "naowalk/kinematics/jacobian.hpp"
#include "naowalk/kinematics/nao_legs.hpp"

namespace nk = naowalk::kinematics;
using naowalk::Foot;
using naowalk::Iso3;
using naowalk::Vec4;
using naowalk::testing::MaxAbsDiff;
using naowalk::testing::RandomDhChain;
using naowalk::testing::RandomVector;
using naowalk::testing::SeededRng;

namespace {

// Worst pose and Jacobian differences between static joints and eqs. 64-68 over 1000 random q.
std::pair<double, double> WorstDifference(const nk::DhChain& dh, std::uint64_t seed) {
  auto rng = SeededRng(seed);
  const nk::Chain chain = nk::ToChain(dh);
  const int n = chain.variable_count();
  nk::ChainData data;
  double pose_error = 0.0;
  double jacobian_error = 0.0;
  for (int s = 0; s < 1000; ++s) {
    const Eigen::VectorXd q = RandomVector(rng, n, -3.2, 3.2);
    nk::ForwardKinematics(chain, q, data);
    const Iso3 X_static = nk::EndEffectorPose(chain, data, 0);
    const Iso3 X_explicit = nk::ExplicitForwardKinematics(dh, q);
    pose_error = std::max(pose_error, MaxAbsDiff(X_static.matrix(), X_explicit.matrix()));
    const Vec4 r = nk::ToPoseVector(X_static).tail<4>();
    Eigen::MatrixXd J_static(7, n);
    nk::PoseJacobian(chain, data, 0, r, J_static);
    jacobian_error =
        std::max(jacobian_error, MaxAbsDiff(J_static, nk::ExplicitPoseJacobian(dh, q, r)));
  }
  return {pose_error, jacobian_error};
}

}  // namespace

TEST_CASE("Static joints and explicit base/end transforms agree (eqs. 64-68)", "[kinematics]") {
  auto rng = SeededRng(70);
  for (int n = 1; n <= 8; ++n) {
    INFO(n << " joints");
    const auto [pose_error, jacobian_error] =
        WorstDifference(RandomDhChain(rng, n), 71 + static_cast<std::uint64_t>(n));
    REQUIRE(pose_error < 1e-12);
    REQUIRE(jacobian_error < 1e-12);
  }
  for (const Foot foot : {Foot::kLeft, Foot::kRight}) {
    for (const bool reversed : {false, true}) {
      INFO(naowalk::Name(foot) << " leg, reversed " << reversed);
      const nk::DhChain leg = nk::LegDhChain(foot);
      const auto [pose_error, jacobian_error] =
          WorstDifference(reversed ? nk::ReverseDhChain(leg) : leg, 80);
      REQUIRE(pose_error < 1e-12);
      REQUIRE(jacobian_error < 1e-12);
    }
  }
}
