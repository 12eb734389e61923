#include "naowalk/lcm_io/fan_out_publisher.hpp"

#include <catch2/catch.hpp>
#include <memory>
#include <stdexcept>
#include <vector>

#include "naowalk/lcm_io/memory_publisher.hpp"

using naowalk::lcm_io::FanOutPublisher;
using naowalk::lcm_io::MemoryPublisher;

namespace {

// A target whose every publish fails.
class FailingPublisher final : public naowalk::lcm_io::Publisher {
 public:
  void Publish(std::string_view, std::int64_t, std::span<const std::uint8_t>) override {
    throw std::runtime_error("target down");
  }
};

}  // namespace

TEST_CASE("FanOutPublisher gives every target every message", "[lcm_io]") {
  FanOutPublisher fan_out;
  auto& first = static_cast<MemoryPublisher&>(fan_out.Add(std::make_unique<MemoryPublisher>()));
  auto& second = static_cast<MemoryPublisher&>(fan_out.Add(std::make_unique<MemoryPublisher>()));
  REQUIRE(fan_out.size() == 2);
  const std::vector<std::uint8_t> a = {9, 8}, b = {7};
  fan_out.Publish("NAOWALK_STATE", 0, a);
  fan_out.Publish("NAOWALK_TIMING", 20000, b);
  for (const MemoryPublisher* target : {&first, &second}) {
    REQUIRE(target->events().size() == 2);
    CHECK(target->events()[0].channel == "NAOWALK_STATE");
    CHECK(target->events()[0].data == a);
    CHECK(target->events()[1].utime == 20000);
    CHECK(target->events()[1].data == b);
  }
}

TEST_CASE("FanOutPublisher with no targets accepts messages", "[lcm_io]") {
  FanOutPublisher fan_out;
  const std::vector<std::uint8_t> a = {1};
  REQUIRE_NOTHROW(fan_out.Publish("X", 0, a));
  CHECK(fan_out.size() == 0);
}

TEST_CASE("FanOutPublisher propagates a target's failure", "[lcm_io]") {
  FanOutPublisher fan_out;
  auto& before = static_cast<MemoryPublisher&>(fan_out.Add(std::make_unique<MemoryPublisher>()));
  fan_out.Add(std::make_unique<FailingPublisher>());
  const std::vector<std::uint8_t> a = {1};
  REQUIRE_THROWS_WITH(fan_out.Publish("X", 0, a), "target down");
  CHECK(before.events().size() == 1);
}
