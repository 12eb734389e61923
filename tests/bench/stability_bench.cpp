// Timing of the stability measurement: ns per call, median over repeated batches, for
// Measure on 8 sensors and for its pieces on the same inputs. Not a ctest; run it by hand:
//   build/tests/bench/stability_bench
#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <random>
#include <vector>

#include "naowalk/stability/center_of_pressure.hpp"
#include "naowalk/stability/convex_hull.hpp"
#include "naowalk/stability/sensor_positions.hpp"
#include "naowalk/stability/stability_margin.hpp"

namespace {

using naowalk::FsrForces;
using naowalk::Iso3;
using naowalk::kFsrCount;
using naowalk::Vec2;
using naowalk::Vec3;
namespace stability = naowalk::stability;

// One measurement input: a swing pose (on the ground or lifted) and 8 forces.
struct Sample {
  Iso3 X_S_swing;
  std::array<Vec3, kFsrCount> p_S_sensors;
  FsrForces forces;
};

std::vector<Sample> MakeSamples(int count) {
  std::mt19937_64 rng(20261213);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<Sample> samples(count);
  for (Sample& s : samples) {
    s.X_S_swing = Iso3::Identity();
    s.X_S_swing.rotate(Eigen::AngleAxisd(0.4 * unit(rng) - 0.2, Vec3::UnitZ()));
    // Half the samples in double support (swing sole on the ground), half with it lifted.
    s.X_S_swing.pretranslate(
        Vec3(0.16 * unit(rng) - 0.08, -0.1, unit(rng) < 0.5 ? 0.0 : 0.02 * unit(rng) + 0.01));
    s.p_S_sensors = stability::SensorPositions(naowalk::Foot::kLeft, s.X_S_swing);
    for (int i = 0; i < kFsrCount; ++i) s.forces[i] = 25.0 * unit(rng);
  }
  return samples;
}

// Median over repetitions of the mean ns per call in a batch of calls over all samples.
template <typename Call>
double MedianNsPerCall(const std::vector<Sample>& samples, Call call) {
  constexpr int kRepetitions = 201;
  constexpr int kPasses = 20;
  std::vector<double> ns_per_call(kRepetitions);
  for (double& ns : ns_per_call) {
    const auto start = std::chrono::steady_clock::now();
    for (int pass = 0; pass < kPasses; ++pass) {
      for (const Sample& s : samples) call(s);
    }
    const auto stop = std::chrono::steady_clock::now();
    ns = std::chrono::duration<double, std::nano>(stop - start).count() /
         (kPasses * static_cast<double>(samples.size()));
  }
  std::nth_element(ns_per_call.begin(), ns_per_call.begin() + kRepetitions / 2, ns_per_call.end());
  return ns_per_call[kRepetitions / 2];
}

}  // namespace

int main() {
  const std::vector<Sample> samples = MakeSamples(256);
  volatile double sink = 0.0;
  const stability::MeasureOptions options;

  const double measure_ns = MedianNsPerCall(samples, [&](const Sample& s) {
    sink = sink + stability::Measure(s.p_S_sensors, s.forces, options).margin_m;
  });
  const double with_positions_ns = MedianNsPerCall(samples, [&](const Sample& s) {
    const auto p = stability::SensorPositions(naowalk::Foot::kLeft, s.X_S_swing);
    sink = sink + stability::Measure(p, s.forces, options).margin_m;
  });
  const double cop_ns = MedianNsPerCall(samples, [&](const Sample& s) {
    sink = sink + stability::CenterOfPressure(s.p_S_sensors,
                                              std::span<const double>(s.forces.data(), kFsrCount))
                      .p_cop.x();
  });
  const double hull_ns = MedianNsPerCall(samples, [&](const Sample& s) {
    std::array<Vec2, kFsrCount> points;
    for (int i = 0; i < kFsrCount; ++i) points[i] = s.p_S_sensors[i].head<2>();
    sink = sink + stability::GrahamScanInPlace(points);
  });

  std::printf("stability bench, %zu samples (half double support), median ns per call:\n",
              samples.size());
  std::printf("  Measure (CoP + hull + margin, 8 sensors)   %8.1f ns\n", measure_ns);
  std::printf("  SensorPositions + Measure                  %8.1f ns\n", with_positions_ns);
  std::printf("  CenterOfPressure alone (eq. 82)            %8.1f ns\n", cop_ns);
  std::printf("  GrahamScanInPlace of all 8 sensors alone   %8.1f ns\n", hull_ns);
  return 0;
}
