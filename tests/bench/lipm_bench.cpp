// bench_lipm: nanoseconds per WalkPlan::Sample() (median of repeated batches at random times),
// next to the cost of one std::exp in the same run, and a check that Sample() never allocates.
// Exits 1 if a timed loop allocated. Usage: bench_lipm

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "allocation_counter.hpp"
#include "naowalk/lipm/walk_plan.hpp"

namespace {

using Clock = std::chrono::steady_clock;
constexpr int kBatches = 41;
constexpr int kCallsPerBatch = 100000;

struct Timing {
  double median_ns;  // median over kBatches of the ns per call
  long allocations;  // operator new calls inside the timed loops
};

// Times kBatches batches of `body(i)`, i = 0 .. kCallsPerBatch - 1.
template <typename Body>
Timing Time(Body&& body) {
  std::vector<double> ns(kBatches);
  long allocations = 0;
  for (double& batch_ns : ns) {
    const long before = naowalk::testing::AllocationCount();
    const auto start = Clock::now();
    for (int i = 0; i < kCallsPerBatch; ++i) body(i);
    const auto stop = Clock::now();
    allocations += naowalk::testing::AllocationCount() - before;
    batch_ns = std::chrono::duration<double, std::nano>(stop - start).count() / kCallsPerBatch;
  }
  std::nth_element(ns.begin(), ns.begin() + kBatches / 2, ns.end());
  return {ns[kBatches / 2], allocations};
}

}  // namespace

int main() {
  std::mt19937_64 rng(20261213);
  volatile double sink = 0;

  std::vector<double> args(4096);
  std::uniform_real_distribution<double> exp_arg(-10.0, 0.0);
  for (double& a : args) a = exp_arg(rng);
  const double exp_ns = Time([&](int i) { sink = sink + std::exp(args[i & 4095]); }).median_ns;
  std::printf("std::exp                      %7.1f ns per call (reference)\n", exp_ns);

  bool allocated = false;
  struct Case {
    const char* name;
    double ts, td;
  };
  for (const Case& c :
       {Case{"defaults (ts 1.5, td 0.75)", 1.5, 0.75}, Case{"paper (ts 7.5, td 3.75)", 7.5, 3.75},
        Case{"extreme (ts 300, td 20)", 300.0, 20.0}}) {
    naowalk::lipm::WalkParams params;
    params.ts = c.ts;
    params.td = c.td;
    const naowalk::lipm::WalkPlan plan(params);
    std::vector<double> times(4096);
    std::uniform_real_distribution<double> t_dist(0.0, plan.Duration());
    for (double& t : times) t = t_dist(rng);
    const Timing timing =
        Time([&](int i) { sink = sink + plan.Sample(times[i & 4095]).p_W_torso.y(); });
    allocated = allocated || timing.allocations != 0;
    std::printf("Sample, %-26s %7.1f ns per call (%.1f x std::exp), %ld allocations in %d calls\n",
                c.name, timing.median_ns, timing.median_ns / exp_ns, timing.allocations,
                kBatches * kCallsPerBatch);
  }
  // In time order, as the 50 Hz controller asks (branches predictable).
  const naowalk::lipm::WalkPlan plan{naowalk::lipm::WalkParams{}};
  const double dt = plan.Duration() / kCallsPerBatch;
  const Timing ordered = Time([&](int i) { sink = sink + plan.Sample(i * dt).p_W_torso.y(); });
  allocated = allocated || ordered.allocations != 0;
  std::printf("Sample, %-26s %7.1f ns per call (%.1f x std::exp), %ld allocations\n",
              "defaults, in time order", ordered.median_ns, ordered.median_ns / exp_ns,
              ordered.allocations);
  return allocated ? 1 : 0;
}
