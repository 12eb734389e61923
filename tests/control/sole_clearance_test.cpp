#include "naowalk/control/sole_clearance.hpp"

#include <catch2/catch.hpp>

#include "naowalk/common/error.hpp"

using naowalk::SoleOutline;
using naowalk::control::CheckSoleClearance;
using naowalk::control::RequireSolesApart;
using naowalk::lipm::WalkParams;
using naowalk::lipm::WalkPlan;

TEST_CASE("The default walk keeps the soles apart", "[control]") {
  const WalkParams params;
  const auto clearance = CheckSoleClearance(WalkPlan(params), 0.02);
  CHECK(clearance.clear);
  CHECK_NOTHROW(RequireSolesApart(clearance, params));
}

TEST_CASE("Feet closer than the soles' inward reach overlap, with a message", "[control]") {
  WalkParams params;
  params.sy = 0.03;  // ankles 60 mm apart, each sole 38 mm inward: 16 mm into each other
  const auto clearance = CheckSoleClearance(WalkPlan(params), 0.02);
  REQUIRE_FALSE(clearance.clear);
  CHECK(clearance.first_overlap_t == 0.0);  // side by side from the start
  CHECK(clearance.depth_m == Approx(2 * (SoleOutline{}.inner - params.sy)).epsilon(1e-9));
  CHECK_THROWS_WITH(RequireSolesApart(clearance, params),
                    Catch::Contains("the soles overlap by 16 mm at t = 0 s") &&
                        Catch::Contains("sy must be at least 0.038 m"));
}

TEST_CASE("Soles that only touch are apart; a hair closer they overlap", "[control]") {
  WalkParams params;
  params.sy = SoleOutline{}.inner;
  CHECK(CheckSoleClearance(WalkPlan(params), 0.02).clear);
  params.sy = SoleOutline{}.inner - 1e-4;
  const auto clearance = CheckSoleClearance(WalkPlan(params), 0.02);
  CHECK_FALSE(clearance.clear);
  CHECK(clearance.depth_m == Approx(2e-4).epsilon(1e-6));
}

TEST_CASE("Sole clearance needs a positive sampling period", "[control]") {
  CHECK_THROWS_AS(CheckSoleClearance(WalkPlan(WalkParams{}), 0.0), naowalk::InputError);
}
