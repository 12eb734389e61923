#include "naowalk/common/error.hpp"

#include <catch2/catch.hpp>
#include <limits>

using naowalk::InputError;

TEST_CASE("RequireInput passes when the condition holds", "[common]") {
  REQUIRE_NOTHROW(naowalk::RequireInput(true, "ts", "> 0", 1.0));
}

TEST_CASE("RequireInput names the parameter, the requirement and the value", "[common]") {
  REQUIRE_THROWS_MATCHES(naowalk::RequireInput(false, "ts", "> 0", -1.0), InputError,
                         Catch::Message("ts must be > 0, got -1"));
}

TEST_CASE("ChooseBetween: true for the first word, false for the second, else names both",
          "[common]") {
  CHECK(naowalk::ChooseBetween("--timing", "wall", "wall", "off"));
  CHECK_FALSE(naowalk::ChooseBetween("--timing", "off", "wall", "off"));
  REQUIRE_THROWS_MATCHES(naowalk::ChooseBetween("--timing", "Wall", "wall", "off"), InputError,
                         Catch::Message("--timing must be wall or off, got 'Wall'"));
}

TEST_CASE("RequireFinite rejects NaN and infinity", "[common]") {
  REQUIRE_THROWS_MATCHES(naowalk::RequireFinite("zc", std::numeric_limits<double>::infinity()),
                         InputError, Catch::Message("zc must be finite, got inf"));
  REQUIRE_THROWS_AS(naowalk::RequireFinite("zc", std::nan("")), InputError);
  REQUIRE_NOTHROW(naowalk::RequireFinite("zc", 0.3));
}
