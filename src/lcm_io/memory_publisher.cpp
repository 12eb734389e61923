#include "naowalk/lcm_io/memory_publisher.hpp"

#include <string>

namespace naowalk::lcm_io {

void MemoryPublisher::Publish(std::string_view channel, std::int64_t utime,
                              std::span<const std::uint8_t> data) {
  events_.push_back(Event{std::string(channel), utime, {data.begin(), data.end()}});
}

}  // namespace naowalk::lcm_io
