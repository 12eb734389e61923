#pragma once
// The torso IMU as the controller sees it: the true angular velocity and specific force of the
// imu frame (GroundTruth::imu), sampled at the sensor's period, with a per-axis scale error and
// bias drawn once, white noise per sample, the sensor's range, and the delay before a sample
// reaches the controller. Every figure is an option; the defaults are an ideal IMU (every physics
// step, exact, no delay). urdf/nao-robot.toml holds the NAO's.

#include <cstdint>
#include <random>
#include <vector>

#include "naowalk/common/imu_reading.hpp"

namespace naowalk::sim {

struct ImuOptions {
  double sample_period_s = 0.0;        // s between samples; 0: every physics step
  double latency_s = 0.0;              // s from a sample to the controller, >= 0
  Vec3 gyro_noise = Vec3::Zero();      // rad/s, standard deviation per axis
  Vec3 accel_noise = Vec3::Zero();     // m/s^2, standard deviation per axis
  double gyro_bias_max = 0.0;          // rad/s, each axis's bias uniform in [-max, max]
  double accel_bias_max = 0.0;         // m/s^2, likewise
  double gyro_scale_error_max = 0.0;   // 1, each axis's gain 1 + e, e uniform in [-max, max]
  double accel_scale_error_max = 0.0;  // 1, likewise
  double gyro_range = 0.0;             // rad/s, readings clipped to +-range; 0: no limit
  double accel_range = 0.0;            // m/s^2, likewise
};

// Throws InputError naming the option for a negative or non-finite figure.
void Validate(const ImuOptions& options);

class ImuModel {
 public:
  // dt: the physics step, s (> 0). The scale errors and biases are drawn from seed.
  ImuModel(const ImuOptions& options, double dt, std::uint64_t seed);

  // Forgets every sample: the next Update samples at once.
  void Reset();
  // The truth at time t (s, non-decreasing between Resets): samples it when a sample is due and
  // makes the samples whose delay has passed the reading.
  void Update(double t, const Vec3& gyro_true, const Vec3& accel_true);
  // Whether Update at time t would take a sample; when not, Deliver(t) does all Update would.
  bool SampleDue(double t) const;
  // Makes the samples whose delay has passed by time t the reading, without sampling.
  void Deliver(double t);
  // The latest sample that has reached the controller (before the first: the first sample).
  const ImuReading& Reading() const { return reading_; }

  const Vec3& GyroBias() const { return gyro_bias_; }
  const Vec3& AccelBias() const { return accel_bias_; }

 private:
  Vec3 Measure(const Vec3& truth, const Vec3& scale, const Vec3& bias, const Vec3& noise,
               double range);

  ImuOptions options_;
  double dt_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  Vec3 gyro_bias_, accel_bias_, gyro_scale_, accel_scale_;
  std::vector<ImuReading> in_flight_;  // ring of samples not yet delivered, oldest at head_
  std::size_t head_ = 0;
  std::size_t count_ = 0;
  bool sampled_ = false;
  double next_sample_t_ = 0.0;
  ImuReading reading_;
};

}  // namespace naowalk::sim
