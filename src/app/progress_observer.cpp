#include "progress_observer.hpp"

#include <cstdio>

namespace naowalk::app {

namespace {
constexpr int kCyclesPerLine = 25;  // 0.5 s at 50 Hz
}  // namespace

void ProgressObserver::OnCycle(const WalkCycle& cycle) {
  if (cycle.index % kCyclesPerLine != 0) return;
  std::fprintf(stderr, "\r  t %6.2f s  step %d/%d  margin %6.1f mm ", cycle.t,
               cycle.record.sample.step + 1, step_count_, 1e3 * cycle.record.stability.margin_m);
}

void ProgressObserver::OnWalkEnd() { std::fprintf(stderr, "\n"); }

}  // namespace naowalk::app
