// The divergence check (src/sim/divergence) on the simulated NAO: a standing robot is healthy,
// and each limit, tightened below what the motion reaches, stops Advance with its reason.
#include "naowalk/sim/divergence.hpp"

#include <catch2/catch.hpp>

#include "naowalk/common/error.hpp"
#include "naowalk/model/standing_pose.hpp"
#include "naowalk/sim/nao_sim.hpp"

namespace naowalk::sim {
namespace {

constexpr double kStandingHeight = 0.30;

std::string DivergenceOf(const SimOptions& options, double seconds) {
  NaoSim nao(options);
  nao.PlaceStanding(model::StandingLegAngles(nao.Model(), kStandingHeight));
  nao.SetJointTarget("LShoulderPitch", 0.5, 1.0);  // some motion to measure
  try {
    nao.Advance(seconds);
  } catch (const SimulationDiverged& e) {
    CHECK(e.TimeS() == Approx(nao.TimeS()));  // the step that blew up, not later
    CHECK(e.TimeS() <= seconds);
    return e.what();
  }
  return "";
}

TEST_CASE("a standing NAO is no divergence, and each tightened limit is one", "[sim]") {
  SimOptions options;
  CHECK(DivergenceOf(options, 0.5).empty());
  options.divergence.max_joint_speed = 0.5;  // the shoulder swings faster
  CHECK_THAT(DivergenceOf(options, 0.5), Catch::StartsWith("simulation diverged at t = ") &&
                                             Catch::Contains("turns at") &&
                                             Catch::Contains("rad/s (limit 0.5 rad/s)"));
  options = SimOptions{};
  options.divergence.max_penetration = 1e-7;  // resting contacts sit a little in the ground
  CHECK_THAT(DivergenceOf(options, 0.5), Catch::Contains("deep in the ground (limit 0.0001 mm)"));
  options = SimOptions{};
  options.divergence.max_link_speed = 1e-4;  // the base settles at more than 0.1 mm/s
  CHECK_THAT(DivergenceOf(options, 0.5), Catch::Contains("the base moves at"));
}

TEST_CASE("bad divergence limits are refused by name", "[sim]") {
  DivergenceLimits limits;
  limits.max_penetration = 0.0;
  CHECK_THROWS_WITH(Validate(limits), Catch::Contains("divergence max_penetration"));
  SimOptions options;
  options.divergence.max_joint_speed = -1.0;
  CHECK_THROWS_AS(NaoSim(options), InputError);
}

}  // namespace
}  // namespace naowalk::sim
