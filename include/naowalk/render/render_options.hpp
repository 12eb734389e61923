#pragma once
// Settings of the rendered image: size, lens, background, lighting and text size.

#include "naowalk/render/colour.hpp"

namespace naowalk::render {

// Image and lens settings of an OffscreenRenderer.
struct RenderOptions {
  int width = 640;        // pixels, 1..8192
  int height = 480;       // pixels, 1..8192
  double fov_deg = 45.0;  // vertical field of view (degrees), in (0, 170]
  double near_m = 0.02;   // near clipping distance (m), > 0
  double far_m = 50.0;    // far clipping distance (m), > near_m
  Rgba background = palette::kBackground;
  bool lighting = true;  // false: shapes in their flat colours (exact pixel values)
  int text_scale = 0;    // screen pixels per font pixel; 0 = max(1, height / 240)
};

// Throws InputError naming the first option out of range.
void Validate(const RenderOptions& options);

// The text scale the renderer uses: options.text_scale, or max(1, height / 240) when it is 0.
int EffectiveTextScale(const RenderOptions& options);

}  // namespace naowalk::render
