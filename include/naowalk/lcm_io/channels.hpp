#pragma once
// The LCM channels of a walk. Each carries one generated type of lcmtypes/naowalk.

#include <string_view>

namespace naowalk::lcm_io {

// naowalk::walk_params_t, once before the first cycle.
inline constexpr std::string_view kParamsChannel = "NAOWALK_PARAMS";
// naowalk::walk_state_t, every controller cycle (50 Hz).
inline constexpr std::string_view kStateChannel = "NAOWALK_STATE";
// naowalk::stability_t, every controller cycle (50 Hz).
inline constexpr std::string_view kStabilityChannel = "NAOWALK_STABILITY";
// naowalk::controller_timing_t, every controller cycle (50 Hz).
inline constexpr std::string_view kTimingChannel = "NAOWALK_TIMING";
// naowalk::sim_truth_t, every controller cycle (50 Hz): the simulation's ground truth.
inline constexpr std::string_view kTruthChannel = "NAOWALK_TRUTH";
// naowalk::balance_state_t, every cycle of the balance walk: its model, estimates and feedback.
inline constexpr std::string_view kBalanceChannel = "NAOWALK_BALANCE";

}  // namespace naowalk::lcm_io
