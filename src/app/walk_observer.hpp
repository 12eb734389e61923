#pragma once
// What watches a walk: the walk loop hands every registered observer each controller cycle, as
// the controller's record and the simulation's truth, and then the end of the walk. The log,
// the video, the statistics and the progress line are observers; more (a balance monitor, a
// push) register the same way without changing the loop.

#include <cstdint>

#include "naowalk/control/cycle_record.hpp"
#include "naowalk/control/cycle_truth.hpp"
#include "naowalk/sim/ground_truth.hpp"

namespace naowalk::app {

// One controller cycle, valid for the duration of the OnCycle call.
struct WalkCycle {
  int index = 0;                       // 0-based cycle of the walk
  double t = 0.0;                      // walk time, s since the walk's start
  std::int64_t utime = 0;              // simulated time, µs (the LCM stamp)
  const control::CycleRecord& record;  // what the controller read, planned, solved and measured
  const sim::GroundTruth& truth;       // the simulation's exact state, world frame
  const control::CycleTruth& truth_S;  // the same in the cycle's support-sole frame
};

class WalkObserver {
 public:
  virtual ~WalkObserver() = default;
  // Called once per cycle, after the controller ran and before the physics advances.
  virtual void OnCycle(const WalkCycle& cycle) = 0;
  // Called once after the last cycle, whatever ended the walk (not after an exception).
  virtual void OnWalkEnd() {}
};

}  // namespace naowalk::app
