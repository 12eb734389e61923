#include "naowalk/lcm_io/lcm_publisher.hpp"

#include <catch2/catch.hpp>
#include <lcm/lcm-cpp.hpp>
#include <string>
#include <vector>

#include "naowalk/lcm_io/channels.hpp"
#include "sample_messages.hpp"

using naowalk::lcm_io::LcmPublisher;
using naowalk::testing::Encoded;

namespace {

// Collects the messages LCM decodes and hands to a subscriber. A plain function with a context
// (subscribeFunction), not LCM's member-function subscribe: GCC 12's -fsanitize=vptr check of the
// member-function-pointer call inside LCM's callback reads a wrong object and crashes the
// sanitizer build; the subscription itself is sound.
template <class Msg>
struct Received {
  std::vector<Msg> messages;
  std::vector<std::string> channels;
  static void Handle(const lcm::ReceiveBuffer*, const std::string& channel, const Msg* msg,
                     Received* received) {
    received->messages.push_back(*msg);
    received->channels.push_back(channel);
  }
};

// Publishes `sent` through memq:// with the typed helper and returns what a subscriber got.
template <class Msg>
Received<Msg> RoundTrip(LcmPublisher& publisher, std::string_view channel,
                        const std::vector<Msg>& sent) {
  Received<Msg> received;
  lcm::Subscription* subscription =
      publisher.lcm().subscribeFunction(std::string(channel), &Received<Msg>::Handle, &received);
  for (const Msg& msg : sent) {
    naowalk::lcm_io::Publish(publisher, channel, msg);
    REQUIRE(publisher.lcm().handleTimeout(1000) > 0);
  }
  publisher.lcm().unsubscribe(subscription);
  return received;
}

template <class Msg>
void CheckSame(const Received<Msg>& received, std::string_view channel,
               const std::vector<Msg>& sent) {
  REQUIRE(received.messages.size() == sent.size());
  for (std::size_t i = 0; i < sent.size(); ++i) {
    CHECK(received.channels[i] == channel);
    CHECK(received.messages[i].utime == sent[i].utime);
    CHECK(Encoded(received.messages[i]) == Encoded(sent[i]));
  }
}

}  // namespace

TEST_CASE("Every naowalk type survives a round trip through LCM memq://", "[lcm_io]") {
  auto rng = naowalk::testing::SeededRng(3);
  LcmPublisher publisher("memq://");
  REQUIRE(publisher.url() == "memq://");

  const std::vector<naowalk::walk_params_t> params = {naowalk::testing::SampleParams(rng, 0)};
  std::vector<naowalk::walk_state_t> states;
  std::vector<naowalk::stability_t> stabilities;
  std::vector<naowalk::controller_timing_t> timings;
  std::vector<naowalk::sim_truth_t> truths;
  for (std::int64_t k = 0; k < 3; ++k) {
    states.push_back(naowalk::testing::SampleState(rng, 20000 * k));
    stabilities.push_back(naowalk::testing::SampleStability(rng, 20000 * k));
    timings.push_back(naowalk::testing::SampleTiming(rng, 20000 * k));
    truths.push_back(naowalk::testing::SampleTruth(rng, 20000 * k));
  }
  using naowalk::lcm_io::kParamsChannel, naowalk::lcm_io::kStateChannel,
      naowalk::lcm_io::kStabilityChannel, naowalk::lcm_io::kTimingChannel,
      naowalk::lcm_io::kTruthChannel;
  CheckSame(RoundTrip(publisher, kParamsChannel, params), kParamsChannel, params);
  CheckSame(RoundTrip(publisher, kStateChannel, states), kStateChannel, states);
  CheckSame(RoundTrip(publisher, kStabilityChannel, stabilities), kStabilityChannel, stabilities);
  CheckSame(RoundTrip(publisher, kTimingChannel, timings), kTimingChannel, timings);
  CheckSame(RoundTrip(publisher, kTruthChannel, truths), kTruthChannel, truths);

  // Spot checks that the fields themselves (not only the bytes) came through.
  const auto state = RoundTrip(publisher, kStateChannel, states).messages.at(1);
  CHECK(state.num_joints == 12);
  CHECK(state.joint_names.at(6) == "RHipYawPitch");
  CHECK(state.q_measured.at(11) == states[1].q_measured[11]);
  CHECK(state.p_W_torso[2] == states[1].p_W_torso[2]);
  const auto stability = RoundTrip(publisher, kStabilityChannel, stabilities).messages.at(2);
  CHECK(stability.aos_S.size() == static_cast<std::size_t>(stabilities[2].num_aos_points));
  CHECK(stability.margin == stabilities[2].margin);
}

TEST_CASE("LcmPublisher rejects a URL LCM cannot open, naming it", "[lcm_io]") {
  REQUIRE_THROWS_AS(LcmPublisher("nosuchprovider://x"), naowalk::InputError);
  REQUIRE_THROWS_WITH(LcmPublisher("nosuchprovider://x"), Catch::Contains("nosuchprovider://x"));
}
