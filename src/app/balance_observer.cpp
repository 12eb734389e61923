#include "balance_observer.hpp"

#include "naowalk/lcm_io/balance_message.hpp"
#include "naowalk/lcm_io/channels.hpp"

namespace naowalk::app {

void BalanceObserver::OnCycle(const WalkCycle& cycle) {
  lcm_io::FillBalance(controller_.Balance(), cycle.truth, controller_.Omega(), cycle.utime,
                      message_);
  lcm_io::Publish(publisher_, lcm_io::kBalanceChannel, message_);
}

}  // namespace naowalk::app
