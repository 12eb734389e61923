#include "naowalk/lcm_io/memory_publisher.hpp"

#include <catch2/catch.hpp>
#include <cstdint>
#include <vector>

TEST_CASE("MemoryPublisher records channel, utime and bytes in publishing order", "[lcm_io]") {
  naowalk::lcm_io::MemoryPublisher out;
  const std::vector<std::uint8_t> first = {1, 2, 3};
  const std::vector<std::uint8_t> second = {};
  out.Publish("A", 5, first);
  out.Publish("B", 3, second);
  REQUIRE(out.events().size() == 2);
  CHECK(out.events()[0].channel == "A");
  CHECK(out.events()[0].utime == 5);
  CHECK(out.events()[0].data == first);
  CHECK(out.events()[1].channel == "B");
  CHECK(out.events()[1].utime == 3);
  CHECK(out.events()[1].data.empty());
}
