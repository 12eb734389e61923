#include "naowalk/kinematics/chain_reversal.hpp"

#include <catch2/catch.hpp>

#include "kinematics/kinematics_test_support.hpp"
#include "naowalk/kinematics/explicit_transforms.hpp"
#include "naowalk/kinematics/nao_legs.hpp"

namespace nk = naowalk::kinematics;
using naowalk::Foot;
using naowalk::Iso3;
using naowalk::testing::MaxAbsDiff;
using naowalk::testing::RandomDhChain;
using naowalk::testing::RandomVector;
using naowalk::testing::SeededRng;

namespace {

// FK of a DhChain through its static-joint Chain.
Iso3 Fk(const nk::DhChain& dh, const Eigen::VectorXd& q) {
  const nk::Chain chain = nk::ToChain(dh);
  nk::ChainData data;
  nk::ForwardKinematics(chain, q, data);
  return nk::EndEffectorPose(chain, data, 0);
}

// Worst |FK_reversed(q reversed) - FK(q)^-1| over 1000 random q.
double WorstReversalError(const nk::DhChain& dh, std::uint64_t seed) {
  auto rng = SeededRng(seed);
  const nk::DhChain reversed = nk::ReverseDhChain(dh);
  const int n = static_cast<int>(dh.joints.size());
  double worst = 0.0;
  for (int s = 0; s < 1000; ++s) {
    const Eigen::VectorXd q = RandomVector(rng, n, -3.2, 3.2);
    const Eigen::VectorXd q_reversed = q.reverse();
    worst = std::max(worst,
                     MaxAbsDiff(Fk(reversed, q_reversed).matrix(), Fk(dh, q).inverse().matrix()));
  }
  return worst;
}

}  // namespace

TEST_CASE("Moving the first link into the base keeps the FK (eq. 75)", "[kinematics]") {
  auto rng = SeededRng(40);
  const nk::DhChain dh = RandomDhChain(rng, 6);
  const nk::DhChain moved = nk::MoveFirstLinkIntoBase(dh);
  REQUIRE(moved.joints[0].a == 0.0);
  REQUIRE(moved.joints[0].alpha == 0.0);
  for (int s = 0; s < 100; ++s) {
    const Eigen::VectorXd q = RandomVector(rng, 6, -3.0, 3.0);
    REQUIRE(MaxAbsDiff(Fk(moved, q).matrix(), Fk(dh, q).matrix()) < 1e-13);
  }
}

TEST_CASE("The reversed chain's FK is the inverse of the original's (eqs. 69-75)", "[kinematics]") {
  auto rng = SeededRng(41);
  for (int n = 1; n <= 8; ++n) {
    INFO(n << " joints");
    REQUIRE(WorstReversalError(RandomDhChain(rng, n), 42 + static_cast<std::uint64_t>(n)) < 1e-12);
  }
  for (const Foot foot : {Foot::kLeft, Foot::kRight}) {
    INFO(naowalk::Name(foot) << " leg");
    REQUIRE(WorstReversalError(nk::LegDhChain(foot), 60) < 1e-12);
  }
}

TEST_CASE("Reversing twice gives the original pose", "[kinematics]") {
  auto rng = SeededRng(61);
  const nk::DhChain dh = RandomDhChain(rng, 5);
  const nk::DhChain twice = nk::ReverseDhChain(nk::ReverseDhChain(dh));
  for (int s = 0; s < 100; ++s) {
    const Eigen::VectorXd q = RandomVector(rng, 5, -3.0, 3.0);
    REQUIRE(MaxAbsDiff(Fk(twice, q).matrix(), Fk(dh, q).matrix()) < 1e-12);
  }
}
