#pragma once
// `--seed`: a decimal integer in [0, 2^64 - 1]. CLI11's own integer conversion saturates out of
// range values and reads hex and octal, so the flag is read as text and converted here.

#include <cstdint>
#include <string_view>

namespace naowalk::app {

// The seed written as `text`; InputError naming --seed and the range otherwise.
std::uint64_t ParseSeed(std::string_view text);

}  // namespace naowalk::app
