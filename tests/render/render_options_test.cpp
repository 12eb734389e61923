#include "naowalk/render/render_options.hpp"

#include <catch2/catch.hpp>

#include "naowalk/common/error.hpp"

using naowalk::InputError;
using naowalk::render::RenderOptions;

TEST_CASE("Default render options are valid", "[render]") {
  REQUIRE_NOTHROW(naowalk::render::Validate(RenderOptions{}));
}

TEST_CASE("Render options out of range are rejected by name", "[render]") {
  RenderOptions options;
  options.width = 0;
  REQUIRE_THROWS_MATCHES(naowalk::render::Validate(options), InputError,
                         Catch::Message("render width must be in [1, 8192] pixels, got 0"));
  options = {};
  options.fov_deg = 0.0;
  REQUIRE_THROWS_AS(naowalk::render::Validate(options), InputError);
  options = {};
  options.far_m = options.near_m;
  REQUIRE_THROWS_AS(naowalk::render::Validate(options), InputError);
  options = {};
  options.background.b = 2.0F;
  REQUIRE_THROWS_AS(naowalk::render::Validate(options), InputError);
  options = {};
  options.text_scale = -1;
  REQUIRE_THROWS_AS(naowalk::render::Validate(options), InputError);
}

TEST_CASE("The automatic text scale grows with the image height", "[render]") {
  RenderOptions options;
  options.height = 200;
  CHECK(naowalk::render::EffectiveTextScale(options) == 1);
  options.height = 480;
  CHECK(naowalk::render::EffectiveTextScale(options) == 2);
  options.height = 720;
  CHECK(naowalk::render::EffectiveTextScale(options) == 3);
  options.text_scale = 5;
  CHECK(naowalk::render::EffectiveTextScale(options) == 5);
}
