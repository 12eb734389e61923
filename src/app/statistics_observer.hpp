#pragma once
// The walk's running statistics (control::WalkStatistics) as an observer, for the summary.

#include "naowalk/control/walk_statistics.hpp"
#include "walk_observer.hpp"

namespace naowalk::app {

class StatisticsObserver : public WalkObserver {
 public:
  explicit StatisticsObserver(int expected_cycles) : statistics_(expected_cycles) {}

  void OnCycle(const WalkCycle& cycle) override { statistics_.Add(cycle.record, cycle.truth_S); }

  const control::WalkStatistics& Statistics() const { return statistics_; }

 private:
  control::WalkStatistics statistics_;
};

}  // namespace naowalk::app
