#include "naowalk/ik/chain_ik_problem.hpp"

#include <catch2/catch.hpp>
#include <numbers>

#include "kinematics/kinematics_test_support.hpp"
#include "naowalk/common/error.hpp"
#include "naowalk/ik/ik_problem.hpp"
#include "naowalk/kinematics/nao_legs.hpp"

namespace nk = naowalk::kinematics;
namespace ni = naowalk::ik;
using naowalk::Foot;
using naowalk::Iso3;
using naowalk::Vec3;
using naowalk::testing::SeededRng;

using FootToFootProblem = ni::ChainIkProblem<2, 11>;
static_assert(ni::IkProblem<FootToFootProblem>);

TEST_CASE("The residual is zero at the target's own angles and stacks eq. 62", "[ik]") {
  auto rng = SeededRng(110);
  const nk::Chain& chain = nk::FootToFootChain(Foot::kRight);
  FootToFootProblem problem(chain);
  const FootToFootProblem::Vars x = naowalk::testing::RandomVector(rng, 11, -1.0, 1.0);
  nk::ChainData data;
  nk::ForwardKinematics(chain, x, data);
  problem.SetTarget(0, nk::EndEffectorPose(chain, data, 0));
  problem.SetTarget(1, nk::EndEffectorPose(chain, data, 1));
  FootToFootProblem::Residual e;
  REQUIRE(problem.Evaluate(x, e) < 1e-15);
  // Move the swing-foot target 1 cm up: only its z row changes.
  Iso3 X_swing = nk::EndEffectorPose(chain, data, 1);
  X_swing.translation().z() += 0.01;
  problem.SetTarget(1, X_swing);
  REQUIRE(problem.Evaluate(x, e) == Approx(0.01));
  REQUIRE(e(7 + 2) == Approx(-0.01));
}

TEST_CASE("The problem Jacobian matches finite differences of the residual", "[ik]") {
  auto rng = SeededRng(111);
  const nk::Chain& chain = nk::FootToFootChain(Foot::kLeft);
  FootToFootProblem problem(chain);
  problem.SetTarget(0, naowalk::testing::RandomPose(rng));
  problem.SetTarget(1, naowalk::testing::RandomPose(rng));
  for (int n = 0; n < 200; ++n) {
    const FootToFootProblem::Vars x = naowalk::testing::RandomVector(rng, 11, -1.0, 1.0);
    FootToFootProblem::Residual e;
    FootToFootProblem::Jacobian J;
    problem.Evaluate(x, e);
    problem.ComputeJacobian(J);
    FootToFootProblem::Jacobian J_fd;
    for (int k = 0; k < 11; ++k) {
      FootToFootProblem::Vars plus = x;
      FootToFootProblem::Vars minus = x;
      plus(k) += 1e-6;
      minus(k) -= 1e-6;
      FootToFootProblem::Residual e_plus;
      FootToFootProblem::Residual e_minus;
      problem.Evaluate(plus, e_plus);
      problem.Evaluate(minus, e_minus);
      J_fd.col(k) = (e_plus - e_minus) / 2e-6;
    }
    REQUIRE((J - J_fd).norm() < 1e-6 * J.norm());
  }
}

TEST_CASE("The residual takes the quaternion sign nearest the target", "[ik]") {
  // One joint about z: target at pi - 0.01, current at pi + 0.01. Their canonical quaternions
  // are nearly opposite; the residual must see the 0.02 rad difference, not a sign flip.
  nk::Chain chain;
  chain.AddRevolute({});
  chain.AddEndEffector();
  ni::ChainIkProblem<1, 1> problem(chain);
  problem.SetTarget(0, Iso3(Eigen::AngleAxisd(std::numbers::pi - 0.01, Vec3::UnitZ())));
  Eigen::Matrix<double, 7, 1> e;
  const double norm = problem.Evaluate(Eigen::Matrix<double, 1, 1>(std::numbers::pi + 0.01), e);
  REQUIRE(norm == Approx(2.0 * std::sin(0.005)).epsilon(1e-9));
}

TEST_CASE("ChainIkProblem rejects a chain of the wrong shape", "[ik]") {
  REQUIRE_THROWS_AS(FootToFootProblem(nk::LegChain(Foot::kLeft)), naowalk::InputError);
  REQUIRE_THROWS_AS((ni::ChainIkProblem<1, 11>(nk::FootToFootChain(Foot::kLeft))),
                    naowalk::InputError);
}
