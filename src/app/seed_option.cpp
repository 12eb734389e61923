#include "seed_option.hpp"

#include <charconv>
#include <string>

#include "naowalk/common/error.hpp"

namespace naowalk::app {

std::uint64_t ParseSeed(std::string_view text) {
  std::uint64_t seed = 0;
  const char* end = text.data() + text.size();
  const auto [stop, error] = std::from_chars(text.data(), end, seed);
  if (text.empty() || error != std::errc() || stop != end) {
    throw InputError("--seed must be an integer in [0, 18446744073709551615], got '" +
                     std::string(text) + "'");
  }
  return seed;
}

}  // namespace naowalk::app
