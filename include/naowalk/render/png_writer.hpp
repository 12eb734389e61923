#pragma once
// Writing an Image as a PNG file (libpng).

#include <string>

#include "naowalk/render/image.hpp"

namespace naowalk::render {

// Writes image to path as an 8-bit RGB PNG, compressed for speed (a 640x480 frame in ~4 ms), with
// no timestamp, so the same image gives the same bytes.
// InputError naming the path and the reason when it cannot be written, or for an empty image.
void WritePng(const Image& image, const std::string& path);

}  // namespace naowalk::render
