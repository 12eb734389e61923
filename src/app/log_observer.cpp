#include "log_observer.hpp"

#include "naowalk/lcm_io/channels.hpp"
#include "naowalk/lcm_io/cycle_messages.hpp"

namespace naowalk::app {

void LogObserver::OnCycle(const WalkCycle& cycle) {
  lcm_io::FillState(cycle.record, cycle.truth_S, cycle.utime, state_);
  lcm_io::FillStability(cycle.record, cycle.truth_S, cycle.utime, stability_);
  lcm_io::FillTiming(cycle.record, method_, cycle.utime, timing_);
  lcm_io::FillTruth(cycle.truth, cycle.utime, truth_);
  lcm_io::Publish(publisher_, lcm_io::kStateChannel, state_);
  lcm_io::Publish(publisher_, lcm_io::kStabilityChannel, stability_);
  lcm_io::Publish(publisher_, lcm_io::kTimingChannel, timing_);
  lcm_io::Publish(publisher_, lcm_io::kTruthChannel, truth_);
}

}  // namespace naowalk::app
