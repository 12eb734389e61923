#pragma once
// An 8-bit RGB picture, rows stored top row first.

#include <array>
#include <cstdint>
#include <vector>

namespace naowalk::render {

// A width x height RGB8 image: rgb[3 * (y * width + x) + c], y = 0 is the top row, x = 0 the left
// column, c = 0, 1, 2 for red, green, blue.
struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;

  Image() = default;
  // A black image; width and height must be >= 1 (InputError otherwise).
  Image(int width, int height);

  // The pixel at column x, row y (from the top); InputError outside the image.
  std::array<std::uint8_t, 3> Pixel(int x, int y) const;
};

}  // namespace naowalk::render
