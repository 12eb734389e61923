#pragma once
// Checking a Scene before it is drawn.

#include "naowalk/render/scene.hpp"

namespace naowalk::render {

// Throws InputError naming the first bad item (e.g. "shape 2 box half_extents.x must be > 0 m,
// got -0.1"): non-finite poses or points, non-positive sizes, radii or line widths, colour channels
// outside [0, 1], an empty mesh path, a zero mesh scale, a floor half_size outside (0, 100] m
// or a negative minor_half_size.
void Validate(const Scene& scene);

}  // namespace naowalk::render
