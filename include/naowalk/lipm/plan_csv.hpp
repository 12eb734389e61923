#pragma once
// The walk plan as a CSV table, one row per sample (what `naowalk plan` writes).

#include <ostream>
#include <string_view>

#include "naowalk/lipm/walk_plan.hpp"

namespace naowalk::lipm {

// The header line (without newline). Columns: t [s], step (0-based), phase (Name(Phase)),
// support ("left"/"right"); world frame W [m]: torso_x..z, swing_x..z; world velocities
// [m/s]: torso_vx..vz, swing_vx..vz; the support sole in W [m]: support_x..z; the
// support-frame positions of eq. 81 [m]: torso_x_S..torso_z_S, swing_x_S..swing_z_S.
std::string_view PlanCsvHeader();

// Writes the header and one row per sample at t = i / rate_hz, i = 0, 1, ... while
// t <= Duration(), and one more row at t = Duration() when the grid misses the end (so the
// final pose is always the last row). Throws InputError unless rate_hz is in (0, 10000] Hz.
void WritePlanCsv(const WalkPlan& plan, double rate_hz, std::ostream& out);

}  // namespace naowalk::lipm
