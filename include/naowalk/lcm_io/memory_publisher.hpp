#pragma once
// Keeps every message in memory: the recorder for tests of code that publishes.

#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "naowalk/lcm_io/event.hpp"
#include "naowalk/lcm_io/publisher.hpp"

namespace naowalk::lcm_io {

// Records each published message as an Event, in publishing order.
class MemoryPublisher final : public Publisher {
 public:
  void Publish(std::string_view channel, std::int64_t utime,
               std::span<const std::uint8_t> data) override;

  // Every event published so far.
  const std::vector<Event>& events() const { return events_; }

 private:
  std::vector<Event> events_;
};

}  // namespace naowalk::lcm_io
