#include "naowalk/render/image.hpp"

#include <cstddef>

#include "naowalk/common/error.hpp"

namespace naowalk::render {

Image::Image(int width_px, int height_px) : width(width_px), height(height_px) {
  RequireInput(width_px >= 1, "image width", ">= 1", width_px);
  RequireInput(height_px >= 1, "image height", ">= 1", height_px);
  rgb.assign(static_cast<std::size_t>(width_px) * static_cast<std::size_t>(height_px) * 3U, 0);
}

std::array<std::uint8_t, 3> Image::Pixel(int x, int y) const {
  RequireInput(x >= 0 && x < width, "pixel x", "inside the image width", x);
  RequireInput(y >= 0 && y < height, "pixel y", "inside the image height", y);
  const std::size_t i = 3U * (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                              static_cast<std::size_t>(x));
  return {rgb[i], rgb[i + 1], rgb[i + 2]};
}

}  // namespace naowalk::render
