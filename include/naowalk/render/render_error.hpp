#pragma once
// The renderer's failures that are not caller mistakes: no OpenGL context, ffmpeg missing or
// failing.

#include <stdexcept>

namespace naowalk::render {

// An environment or subprocess failure; what() is one line naming the failing piece (OSMesa,
// ffmpeg).
class RenderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace naowalk::render
