#include "naowalk/render/colour.hpp"

#include <catch2/catch.hpp>

#include "naowalk/common/error.hpp"

using naowalk::InputError;
using naowalk::render::RequireColour;
using naowalk::render::Rgba;

TEST_CASE("RequireColour accepts channels in [0, 1] and names a bad one", "[render]") {
  REQUIRE_NOTHROW(RequireColour(Rgba{0.0F, 1.0F, 0.5F, 1.0F}, "box colour"));
  REQUIRE_THROWS_MATCHES(
      RequireColour(Rgba{0.0F, 1.5F, 0.5F, 1.0F}, "box colour"), InputError,
      Catch::Message("box colour must be a colour with channels in [0, 1], got 1.5"));
  REQUIRE_THROWS_AS(RequireColour(Rgba{0.0F, 0.0F, 0.0F, -0.1F}, "fill"), InputError);
}

TEST_CASE("The two CoP colours of the palette are far apart", "[render]") {
  using naowalk::render::palette::kMeasuredCop;
  using naowalk::render::palette::kTrueCop;
  const float distance = std::abs(kMeasuredCop.r - kTrueCop.r) +
                         std::abs(kMeasuredCop.g - kTrueCop.g) +
                         std::abs(kMeasuredCop.b - kTrueCop.b);
  CHECK(distance > 1.0F);
}
