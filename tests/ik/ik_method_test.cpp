#include "naowalk/ik/ik_method.hpp"

#include <catch2/catch.hpp>
#include <string>

#include "naowalk/common/error.hpp"

namespace ni = naowalk::ik;

TEST_CASE("ParseIkMethod accepts nr, lm, gd and round-trips ToString", "[ik]") {
  for (const ni::IkMethod method : {ni::IkMethod::kNewtonRaphson, ni::IkMethod::kLevenbergMarquardt,
                                    ni::IkMethod::kGradientDescent}) {
    REQUIRE(ni::ParseIkMethod(ni::ToString(method)) == method);
  }
  REQUIRE(ni::ParseIkMethod("lm") == ni::IkMethod::kLevenbergMarquardt);
  REQUIRE(std::string(ni::ToString(ni::IkMethod::kNewtonRaphson)) == "nr");
}

TEST_CASE("ParseIkMethod rejects other names with one clear line", "[ik]") {
  REQUIRE_THROWS_MATCHES(ni::ParseIkMethod("LM"), naowalk::InputError,
                         Catch::Message("ik method must be one of nr, lm, gd, got LM"));
  REQUIRE_THROWS_AS(ni::ParseIkMethod(""), naowalk::InputError);
}

TEST_CASE("Every IkStatus has its own name", "[ik]") {
  REQUIRE(std::string(ni::ToString(ni::IkStatus::kConverged)) == "converged");
  REQUIRE(std::string(ni::ToString(ni::IkStatus::kMaxIterations)) == "max-iterations");
  REQUIRE(std::string(ni::ToString(ni::IkStatus::kLocalMinimum)) == "local-minimum");
  REQUIRE(std::string(ni::ToString(ni::IkStatus::kSingular)) == "singular");
}
