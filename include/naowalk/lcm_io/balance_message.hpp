#pragma once
// The balance walk's record (control::BalanceRecord) as naowalk::balance_state_t, with the
// simulation's truth next to the estimates.

#include <cstdint>

#include "naowalk/balance_state_t.hpp"
#include "naowalk/control/balance_controller.hpp"
#include "naowalk/sim/ground_truth.hpp"

namespace naowalk::lcm_io {

// omega: the walk's LIPM omega, 1/s (the truth's capture point uses the same). Reuses msg's
// storage: no allocation once planned has reached its largest size.
void FillBalance(const control::BalanceRecord& record, const sim::GroundTruth& truth, double omega,
                 std::int64_t utime, naowalk::balance_state_t& msg);

}  // namespace naowalk::lcm_io
