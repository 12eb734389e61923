#pragma once
// A small walk-shaped log: one walk_params_t, then `cycles` controller cycles at 50 Hz, each
// publishing walk_state_t, stability_t, controller_timing_t and sim_truth_t. Seeded: always the
// same bytes.

#include <cstdint>

#include "naowalk/lcm_io/channels.hpp"
#include "naowalk/lcm_io/publisher.hpp"
#include "sample_messages.hpp"

namespace naowalk::testing {

inline constexpr std::int64_t kSampleCycleUs = 20000;  // 50 Hz
inline constexpr int kSampleMessagesPerCycle = 4;

// Publishes the sample walk into `out`; cycle k has utime k * kSampleCycleUs.
inline void PublishSampleWalk(lcm_io::Publisher& out, int cycles, std::uint64_t seed = 7) {
  auto rng = SeededRng(seed);
  lcm_io::Publish(out, lcm_io::kParamsChannel, SampleParams(rng, 0));
  for (int k = 0; k < cycles; ++k) {
    const std::int64_t utime = k * kSampleCycleUs;
    lcm_io::Publish(out, lcm_io::kStateChannel, SampleState(rng, utime));
    lcm_io::Publish(out, lcm_io::kStabilityChannel, SampleStability(rng, utime));
    lcm_io::Publish(out, lcm_io::kTimingChannel, SampleTiming(rng, utime));
    lcm_io::Publish(out, lcm_io::kTruthChannel, SampleTruth(rng, utime));
  }
}

}  // namespace naowalk::testing
