#include "naowalk/lcm_io/publisher.hpp"

#include <catch2/catch.hpp>

#include "naowalk/lcm_io/channels.hpp"
#include "naowalk/lcm_io/memory_publisher.hpp"
#include "sample_messages.hpp"

using naowalk::lcm_io::MemoryPublisher;
using naowalk::testing::Encoded;

TEST_CASE("Publish encodes the message and stamps it with msg.utime", "[lcm_io]") {
  auto rng = naowalk::testing::SeededRng(1);
  const naowalk::walk_state_t state = naowalk::testing::SampleState(rng, 123456789);
  const naowalk::stability_t stability = naowalk::testing::SampleStability(rng, 123476789);
  MemoryPublisher out;
  naowalk::lcm_io::Publish(out, naowalk::lcm_io::kStateChannel, state);
  naowalk::lcm_io::Publish(out, naowalk::lcm_io::kStabilityChannel, stability);

  REQUIRE(out.events().size() == 2);
  CHECK(out.events()[0].channel == "NAOWALK_STATE");
  CHECK(out.events()[0].utime == 123456789);
  CHECK(out.events()[0].data == Encoded(state));
  CHECK(out.events()[1].channel == "NAOWALK_STABILITY");
  CHECK(out.events()[1].utime == 123476789);
  CHECK(out.events()[1].data == Encoded(stability));
}

TEST_CASE("Publish reuses its buffer when a smaller message follows a larger one", "[lcm_io]") {
  auto rng = naowalk::testing::SeededRng(2);
  naowalk::stability_t big = naowalk::testing::SampleStability(rng, 0);
  naowalk::stability_t small = big;
  small.utime = 20000;
  small.num_aos_points = 1;
  small.aos_S.resize(1);
  MemoryPublisher out;
  naowalk::lcm_io::Publish(out, naowalk::lcm_io::kStabilityChannel, big);
  naowalk::lcm_io::Publish(out, naowalk::lcm_io::kStabilityChannel, small);
  REQUIRE(out.events().size() == 2);
  CHECK(out.events()[1].data == Encoded(small));
  CHECK(out.events()[1].data.size() < out.events()[0].data.size());
}
