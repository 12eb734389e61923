#include "naowalk/control/controller_options.hpp"

#include <catch2/catch.hpp>

#include "naowalk/common/error.hpp"

using naowalk::InputError;
using naowalk::control::ControllerOptions;

TEST_CASE("Controller defaults are valid", "[control]") {
  REQUIRE_NOTHROW(naowalk::control::Validate(ControllerOptions{}));
}

TEST_CASE("Controller options out of range are named", "[control]") {
  ControllerOptions options;
  options.speed_fraction = 1.5;
  REQUIRE_THROWS_MATCHES(naowalk::control::Validate(options), InputError,
                         Catch::Message("speed_fraction must be in (0, 1], got 1.5"));
  options = {};
  options.speed_fraction = 0.0;
  REQUIRE_THROWS_AS(naowalk::control::Validate(options), InputError);
  options = {};
  options.stability.z_eps = -0.001;
  REQUIRE_THROWS_MATCHES(naowalk::control::Validate(options), InputError,
                         Catch::Message("z_eps must be in (0, 0.1] m, got -0.001"));
}
