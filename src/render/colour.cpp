#include "naowalk/render/colour.hpp"

#include "naowalk/common/error.hpp"

namespace naowalk::render {

void RequireColour(const Rgba& colour, std::string_view name) {
  for (const float channel : {colour.r, colour.g, colour.b, colour.a}) {
    RequireInput(channel >= 0.0F && channel <= 1.0F, name, "a colour with channels in [0, 1]",
                 channel);
  }
}

}  // namespace naowalk::render
