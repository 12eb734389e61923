#pragma once
// A progress line on stderr every half second of walk time: time, step, measured margin.

#include "walk_observer.hpp"

namespace naowalk::app {

class ProgressObserver : public WalkObserver {
 public:
  explicit ProgressObserver(int step_count) : step_count_(step_count) {}

  void OnCycle(const WalkCycle& cycle) override;
  // Ends the line.
  void OnWalkEnd() override;

 private:
  int step_count_;
};

}  // namespace naowalk::app
