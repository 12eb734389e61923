#include "naowalk/render/png_writer.hpp"

#include <catch2/catch.hpp>
#include <fstream>
#include <iterator>

#include "naowalk/common/error.hpp"
#include "render_test_support.hpp"

using naowalk::render::Image;

namespace {
Image Gradient(int width, int height) {
  Image image(width, height);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      std::uint8_t* p = image.rgb.data() + 3 * (y * width + x);
      p[0] = static_cast<std::uint8_t>(x * 7);
      p[1] = static_cast<std::uint8_t>(y * 11);
      p[2] = static_cast<std::uint8_t>((x * y) % 256);
    }
  }
  return image;
}

std::string Bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}
}  // namespace

TEST_CASE("WritePng writes a PNG that libpng decodes to the same pixels", "[render]") {
  const naowalk::testing::TempDir dir("png");
  const Image image = Gradient(37, 21);
  const std::string path = dir.File("gradient.png");
  naowalk::render::WritePng(image, path);
  const Image decoded = naowalk::testing::ReadPng(path);
  CHECK(decoded.width == 37);
  CHECK(decoded.height == 21);
  CHECK(decoded.rgb == image.rgb);
  // No timestamp: the same image gives the same file.
  const std::string again = dir.File("again.png");
  naowalk::render::WritePng(image, again);
  CHECK(Bytes(path) == Bytes(again));
}

TEST_CASE("WritePng names an unwritable path", "[render]") {
  const naowalk::testing::TempDir dir("png");
  const std::string path = dir.File("missing-dir/frame.png");
  REQUIRE_THROWS_MATCHES(
      naowalk::render::WritePng(Gradient(4, 4), path), naowalk::InputError,
      Catch::Message("cannot write PNG file '" + path + "': No such file or directory"));
  REQUIRE_THROWS_AS(naowalk::render::WritePng(Image{}, dir.File("empty.png")), naowalk::InputError);
}
