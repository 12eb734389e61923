#include "naowalk/kinematics/jacobian.hpp"

#include <catch2/catch.hpp>
#include <numbers>
#include <string>

#include "kinematics/kinematics_test_support.hpp"
#include "naowalk/common/error.hpp"
#include "naowalk/kinematics/chain_reversal.hpp"
#include "naowalk/kinematics/dh_chain.hpp"
#include "naowalk/kinematics/nao_legs.hpp"

namespace nk = naowalk::kinematics;
using naowalk::Foot;
using naowalk::Iso3;
using naowalk::Vec4;
using naowalk::testing::FiniteDifferencePoseJacobian;
using naowalk::testing::RandomVector;
using naowalk::testing::SeededRng;

namespace {

constexpr double kPi = std::numbers::pi;

// Largest relative error ||Jr - J_fd|| / ||Jr|| of every end effector of `chain` over 1000 seeded
// random q in [-pi, pi].
double WorstRelativeError(const nk::Chain& chain, std::uint64_t seed) {
  auto rng = SeededRng(seed);
  nk::ChainData data;
  double worst = 0.0;
  for (int n = 0; n < 1000; ++n) {
    const Eigen::VectorXd q = RandomVector(rng, chain.variable_count(), -kPi, kPi);
    nk::ForwardKinematics(chain, q, data);
    for (int k = 0; k < chain.end_effector_count(); ++k) {
      const Vec4 r = nk::ToPoseVector(nk::EndEffectorPose(chain, data, k)).tail<4>();
      Eigen::MatrixXd Jr(7, chain.variable_count());
      nk::PoseJacobian(chain, data, k, r, Jr);
      const auto pose = [&](const Eigen::VectorXd& qq) {
        nk::ChainData d;
        nk::ForwardKinematics(chain, qq, d);
        return nk::EndEffectorPose(chain, d, k);
      };
      const Eigen::MatrixXd J_fd = FiniteDifferencePoseJacobian(pose, q, r);
      worst = std::max(worst, (Jr - J_fd).norm() / Jr.norm());
    }
  }
  return worst;
}

}  // namespace

TEST_CASE("Leg Jacobians match central finite differences (eqs. 57, 61)", "[kinematics]") {
  for (const Foot foot : {Foot::kLeft, Foot::kRight}) {
    INFO(naowalk::Name(foot) << " leg");
    REQUIRE(WorstRelativeError(nk::LegChain(foot), 20) < 1e-6);
    REQUIRE(WorstRelativeError(nk::ToChain(nk::ReverseDhChain(nk::LegDhChain(foot))), 21) < 1e-6);
  }
}

TEST_CASE("Foot-to-foot Jacobians match finite differences, alias column included",
          "[kinematics]") {
  for (const Foot support : {Foot::kLeft, Foot::kRight}) {
    INFO(naowalk::Name(support) << " support");
    const nk::Chain& chain = nk::FootToFootChain(support);
    REQUIRE(chain.variable_count() == nk::kFootToFootVariableCount);
    REQUIRE(WorstRelativeError(chain, 22) < 1e-6);
  }
}

TEST_CASE("A random chain with an alias joint and two end effectors matches finite differences",
          "[kinematics]") {
  auto rng = SeededRng(23);
  nk::Chain chain;
  const nk::DhChain first = naowalk::testing::RandomDhChain(rng, 4);
  const nk::DhChain second = naowalk::testing::RandomDhChain(rng, 3);
  nk::AppendDhChain(first, {}, chain);
  chain.AddEndEffector();
  const std::array<int, 3> alias_of = {-1, 2, -1};
  nk::AppendDhChain(second, alias_of, chain);
  chain.AddEndEffector();
  REQUIRE(chain.variable_count() == 6);
  REQUIRE(WorstRelativeError(chain, 24) < 1e-6);
}

TEST_CASE("The torso block has zero swing-leg columns (eq. 63)", "[kinematics]") {
  const nk::Chain& chain = nk::FootToFootChain(Foot::kLeft);
  auto rng = SeededRng(25);
  nk::ChainData data;
  nk::ForwardKinematics(chain, RandomVector(rng, 11, -1.0, 1.0), data);
  Eigen::Matrix<double, 6, 11> J;
  nk::GeometricJacobian(chain, data, nk::kTorsoEndEffector, J);
  REQUIRE(J.rightCols<5>().isZero(0.0));
  REQUIRE(J.leftCols<6>().colwise().norm().minCoeff() > 0.5);  // each support joint moves it
  Eigen::Matrix<double, 6, 10> wrong;
  REQUIRE_THROWS_AS(nk::GeometricJacobian(chain, data, 0, wrong), naowalk::InputError);
}
