#pragma once
// Sends every message to several publishers, e.g. the log file and a live LCM URL.

#include <cstdint>
#include <memory>
#include <span>
#include <string_view>
#include <vector>

#include "naowalk/lcm_io/publisher.hpp"

namespace naowalk::lcm_io {

// Owns its targets and forwards each message to all of them, in the order they were added.
class FanOutPublisher final : public Publisher {
 public:
  // Adds a target (not null) and returns it.
  Publisher& Add(std::unique_ptr<Publisher> target);

  // Forwards to every target; the first failure propagates and later targets miss the message.
  void Publish(std::string_view channel, std::int64_t utime,
               std::span<const std::uint8_t> data) override;

  // Number of targets.
  std::size_t size() const { return targets_.size(); }

 private:
  std::vector<std::unique_ptr<Publisher>> targets_;
};

}  // namespace naowalk::lcm_io
