#pragma once
// The walk's LCM output as an observer: every cycle's state, stability, timing and truth on their
// channels (lcm_io/channels.hpp), to the log file and, when asked, live. The log is flushed
// message by message, so it is complete after a fall, an IK failure or Ctrl-C.

#include "naowalk/controller_timing_t.hpp"
#include "naowalk/ik/ik_method.hpp"
#include "naowalk/lcm_io/publisher.hpp"
#include "naowalk/sim_truth_t.hpp"
#include "naowalk/stability_t.hpp"
#include "naowalk/walk_state_t.hpp"
#include "walk_observer.hpp"

namespace naowalk::app {

class LogObserver : public WalkObserver {
 public:
  // publisher must outlive the observer.
  LogObserver(lcm_io::Publisher& publisher, ik::IkMethod method)
      : publisher_(publisher), method_(method) {}

  void OnCycle(const WalkCycle& cycle) override;

 private:
  lcm_io::Publisher& publisher_;
  ik::IkMethod method_;
  // Reused from cycle to cycle: no allocation once they have their sizes.
  naowalk::walk_state_t state_;
  naowalk::stability_t stability_;
  naowalk::controller_timing_t timing_;
  naowalk::sim_truth_t truth_;
};

}  // namespace naowalk::app
