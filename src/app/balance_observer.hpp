#pragma once
// The balance walk's own state on LCM (NAOWALK_BALANCE) as an observer: its model, estimates,
// footsteps and feedback every cycle, with the truth next to the estimates.

#include "naowalk/balance_state_t.hpp"
#include "naowalk/control/balance_controller.hpp"
#include "naowalk/lcm_io/publisher.hpp"
#include "walk_observer.hpp"

namespace naowalk::app {

class BalanceObserver : public WalkObserver {
 public:
  // publisher and controller must outlive the observer.
  BalanceObserver(lcm_io::Publisher& publisher, const control::BalanceController& controller)
      : publisher_(publisher), controller_(controller) {}

  void OnCycle(const WalkCycle& cycle) override;

 private:
  lcm_io::Publisher& publisher_;
  const control::BalanceController& controller_;
  naowalk::balance_state_t message_;  // reused: no allocation once it has its size
};

}  // namespace naowalk::app
