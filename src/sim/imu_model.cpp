#include "naowalk/sim/imu_model.hpp"

#include <algorithm>
#include <cmath>

#include "naowalk/common/error.hpp"

namespace naowalk::sim {

namespace {

// Slack for comparing times that are sums of physics steps, s.
constexpr double kTimeSlack = 1e-9;

void RequireFigure(const char* name, double value) {
  RequireFinite(name, value);
  RequireInput(value >= 0.0, name, ">= 0", value);
}

}  // namespace

void Validate(const ImuOptions& o) {
  RequireFigure("imu sample_period", o.sample_period_s);
  RequireFigure("imu latency", o.latency_s);
  for (int i = 0; i < 3; ++i) {
    RequireFigure("imu gyro_noise", o.gyro_noise[i]);
    RequireFigure("imu accel_noise", o.accel_noise[i]);
  }
  RequireFigure("imu gyro_bias_max", o.gyro_bias_max);
  RequireFigure("imu accel_bias_max", o.accel_bias_max);
  RequireFigure("imu gyro_scale_error_max", o.gyro_scale_error_max);
  RequireFigure("imu accel_scale_error_max", o.accel_scale_error_max);
  RequireFigure("imu gyro_range", o.gyro_range);
  RequireFigure("imu accel_range", o.accel_range);
}

ImuModel::ImuModel(const ImuOptions& options, double dt, std::uint64_t seed)
    : options_(options), dt_(dt), rng_(seed) {
  Validate(options_);
  RequireInput(dt > 0.0, "imu physics step", "> 0 s", dt);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int i = 0; i < 3; ++i) gyro_scale_[i] = 1.0 + options_.gyro_scale_error_max * unit(rng_);
  for (int i = 0; i < 3; ++i) accel_scale_[i] = 1.0 + options_.accel_scale_error_max * unit(rng_);
  for (int i = 0; i < 3; ++i) gyro_bias_[i] = options_.gyro_bias_max * unit(rng_);
  for (int i = 0; i < 3; ++i) accel_bias_[i] = options_.accel_bias_max * unit(rng_);
  // At most latency / period + 2 samples are in flight at once (period at least one step).
  const double period = std::max(options_.sample_period_s, dt);
  in_flight_.resize(static_cast<std::size_t>(std::ceil(options_.latency_s / period)) + 2);
}

void ImuModel::Reset() {
  head_ = 0;
  count_ = 0;
  sampled_ = false;
}

Vec3 ImuModel::Measure(const Vec3& truth, const Vec3& scale, const Vec3& bias, const Vec3& noise,
                       double range) {
  Vec3 out;
  for (int i = 0; i < 3; ++i) {
    out[i] = scale[i] * truth[i] + bias[i] + noise[i] * normal_(rng_);
    if (range > 0.0) out[i] = std::clamp(out[i], -range, range);
  }
  return out;
}

bool ImuModel::SampleDue(double t) const { return !sampled_ || t + kTimeSlack >= next_sample_t_; }

void ImuModel::Update(double t, const Vec3& gyro_true, const Vec3& accel_true) {
  if (SampleDue(t)) {
    const ImuReading sample{
        t, Measure(gyro_true, gyro_scale_, gyro_bias_, options_.gyro_noise, options_.gyro_range),
        Measure(accel_true, accel_scale_, accel_bias_, options_.accel_noise, options_.accel_range)};
    next_sample_t_ = (sampled_ ? next_sample_t_ : t) + std::max(options_.sample_period_s, dt_);
    if (!sampled_) reading_ = sample;  // until the first sample arrives
    sampled_ = true;
    NAOWALK_INVARIANT(count_ < in_flight_.size(), "IMU samples in flight fit their ring");
    in_flight_[(head_ + count_) % in_flight_.size()] = sample;
    ++count_;
  }
  Deliver(t);
}

void ImuModel::Deliver(double t) {
  while (count_ > 0 && in_flight_[head_].t_s + options_.latency_s <= t + kTimeSlack) {
    reading_ = in_flight_[head_];
    head_ = (head_ + 1) % in_flight_.size();
    --count_;
  }
}

}  // namespace naowalk::sim
