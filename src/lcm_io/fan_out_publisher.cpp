#include "naowalk/lcm_io/fan_out_publisher.hpp"

namespace naowalk::lcm_io {

Publisher& FanOutPublisher::Add(std::unique_ptr<Publisher> target) {
  NAOWALK_INVARIANT(target != nullptr, "a fan-out target is a publisher, not null");
  targets_.push_back(std::move(target));
  return *targets_.back();
}

void FanOutPublisher::Publish(std::string_view channel, std::int64_t utime,
                              std::span<const std::uint8_t> data) {
  for (const auto& target : targets_) target->Publish(channel, utime, data);
}

}  // namespace naowalk::lcm_io
