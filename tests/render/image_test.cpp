#include "naowalk/render/image.hpp"

#include <catch2/catch.hpp>

#include "naowalk/common/error.hpp"

using naowalk::InputError;
using naowalk::render::Image;

TEST_CASE("An image starts black with three bytes per pixel", "[render]") {
  const Image image(5, 3);
  CHECK(image.width == 5);
  CHECK(image.height == 3);
  REQUIRE(image.rgb.size() == 45U);
  for (const auto byte : image.rgb) CHECK(byte == 0);
}

TEST_CASE("Pixel reads row y from the top, column x from the left", "[render]") {
  Image image(4, 3);
  // Pixel (x = 2, y = 1) is at byte 3 * (1 * 4 + 2) = 18.
  image.rgb[18] = 10;
  image.rgb[19] = 20;
  image.rgb[20] = 30;
  CHECK(image.Pixel(2, 1) == std::array<std::uint8_t, 3>{10, 20, 30});
  CHECK(image.Pixel(1, 2) == std::array<std::uint8_t, 3>{0, 0, 0});
}

TEST_CASE("An image rejects empty sizes and pixels outside it", "[render]") {
  REQUIRE_THROWS_AS(Image(0, 3), InputError);
  REQUIRE_THROWS_AS(Image(3, -1), InputError);
  const Image image(4, 3);
  REQUIRE_THROWS_AS(image.Pixel(4, 0), InputError);
  REQUIRE_THROWS_AS(image.Pixel(0, 3), InputError);
  REQUIRE_THROWS_AS(image.Pixel(-1, 0), InputError);
}
