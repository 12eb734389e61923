#pragma once
// The parts of a controller cycle both walk controllers share: solving the IK for the cycle's
// desired poses (the last good targets kept on a failure), measuring CoP, area of support and
// margin (paper §4.2, Algorithms 4-5), and the cycle's wall-clock timing.

#include <chrono>

#include "naowalk/control/controller_options.hpp"
#include "naowalk/control/cycle_record.hpp"
#include "naowalk/ik/foot_to_foot_ik.hpp"

namespace naowalk::control {

using CycleClock = std::chrono::steady_clock;

// µs from `from` to `to`.
double MicrosecondsBetween(CycleClock::time_point from, CycleClock::time_point to);

// Solves record.desired from record.q_warm (§3.1: the reference angles are the initial guess):
// fills ik, ik_errors and ik_ok, and sets q_command to the solution, or to last_good after a
// failure (counted in ik_failures). last_good becomes the solution when it is accepted.
void SolveTargets(ik::FootToFootIk& ik, Foot support, const ControllerOptions& options,
                  LegAngles& last_good, CycleRecord& record);

// FK of record.q_measured, and with options.measure the moving foot's sensors placed by FK of the
// angles options.angles names (§4.3) and the stability of record.fsr; without it no sensors and
// UnmeasuredStability().
void MeasureCycle(Foot support, const ControllerOptions& options, CycleRecord& record);

}  // namespace naowalk::control
