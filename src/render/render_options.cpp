#include "naowalk/render/render_options.hpp"

#include <algorithm>
#include <cmath>

#include "naowalk/common/error.hpp"

namespace naowalk::render {

namespace {
constexpr int kMaxImageSize = 8192;
}  // namespace

void Validate(const RenderOptions& options) {
  RequireInput(options.width >= 1 && options.width <= kMaxImageSize, "render width",
               "in [1, 8192] pixels", options.width);
  RequireInput(options.height >= 1 && options.height <= kMaxImageSize, "render height",
               "in [1, 8192] pixels", options.height);
  RequireInput(options.fov_deg > 0.0 && options.fov_deg <= 170.0, "render fov_deg",
               "in (0, 170] degrees", options.fov_deg);
  RequireInput(std::isfinite(options.near_m) && options.near_m > 0.0, "render near_m",
               "finite and > 0 m", options.near_m);
  RequireInput(std::isfinite(options.far_m) && options.far_m > options.near_m, "render far_m",
               "finite and > near_m", options.far_m);
  RequireInput(options.text_scale >= 0, "render text_scale", ">= 0", options.text_scale);
  RequireColour(options.background, "render background");
}

int EffectiveTextScale(const RenderOptions& options) {
  return options.text_scale > 0 ? options.text_scale : std::max(1, options.height / 240);
}

}  // namespace naowalk::render
