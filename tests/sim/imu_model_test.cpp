#include "naowalk/sim/imu_model.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "naowalk/common/error.hpp"

namespace naowalk::sim {
namespace {

constexpr double kDt = 0.001;

// Time of physics step k, s.
double T(int k) { return k * kDt; }

TEST_CASE("with its errors off the IMU reads the truth at once", "[sim]") {
  ImuModel imu(ImuOptions{}, kDt, 7);
  for (int k = 0; k < 50; ++k) {
    const Vec3 gyro(0.1 * k, -0.2, 0.3), accel(1.0, 2.0, 9.81 + 0.01 * k);
    imu.Update(T(k), gyro, accel);
    REQUIRE(imu.Reading().t_s == T(k));
    REQUIRE(imu.Reading().gyro == gyro);
    REQUIRE(imu.Reading().accel == accel);
  }
}

TEST_CASE("delivering between samples reads as updating every step", "[sim]") {
  ImuOptions options;
  options.sample_period_s = 0.01;
  options.latency_s = 0.02;
  options.gyro_noise = Vec3(0.01, 0.02, 0.03);
  ImuModel every_step(options, kDt, 7), when_due(options, kDt, 7);
  int samples = 0;
  for (int k = 0; k <= 200; ++k) {
    const Vec3 gyro(std::sin(0.1 * k), 0.0, 0.5), accel(0.0, 0.0, 9.81 + 0.01 * k);
    every_step.Update(T(k), gyro, accel);
    if (when_due.SampleDue(T(k))) {
      when_due.Update(T(k), gyro, accel);
      ++samples;
    } else {
      when_due.Deliver(T(k));
    }
    REQUIRE(when_due.Reading().t_s == every_step.Reading().t_s);
    REQUIRE(when_due.Reading().gyro == every_step.Reading().gyro);
    REQUIRE(when_due.Reading().accel == every_step.Reading().accel);
  }
  REQUIRE(samples == 21);  // 0 to 0.2 s every 10 ms
}

TEST_CASE("a step of the truth reaches the reading after the latency, on the sample grid",
          "[sim]") {
  ImuOptions options;
  options.sample_period_s = 0.01;
  options.latency_s = 0.02;
  ImuModel imu(options, kDt, 7);
  const Vec3 before = Vec3::Zero(), after(1.0, 0.0, 0.0);
  int first_seen = -1;
  for (int k = 0; k <= 100; ++k) {
    // The truth steps at 0.045 s, between two samples: the 0.05 s sample is the first to see it.
    imu.Update(T(k), T(k) >= 0.045 - 1e-12 ? after : before, Vec3::Zero());
    const ImuReading& r = imu.Reading();
    // Every reading is a sample of the 10 ms grid, at least the latency old.
    CHECK(std::abs(r.t_s / 0.01 - std::round(r.t_s / 0.01)) < 1e-9);
    if (k >= 20) CHECK(T(k) - r.t_s >= 0.02 - 1e-9);
    if (k >= 20) CHECK(T(k) - r.t_s < 0.03 - 1e-9);
    if (first_seen < 0 && r.gyro == after) first_seen = k;
  }
  CHECK(first_seen == 70);  // sampled at 0.05 s, delivered 0.02 s later
}

TEST_CASE("IMU noise, bias and gain errors stay within their figures; the range clips", "[sim]") {
  ImuOptions options;
  options.gyro_noise = Vec3(0.002, 0.003, 0.004);
  options.gyro_bias_max = 0.01;
  ImuModel imu(options, kDt, 11);
  const int n = 40000;
  Vec3 sum = Vec3::Zero(), sum_sq = Vec3::Zero();
  for (int k = 0; k < n; ++k) {
    imu.Update(T(k), Vec3::Zero(), Vec3::Zero());
    sum += imu.Reading().gyro;
    sum_sq += imu.Reading().gyro.cwiseAbs2();
  }
  const Vec3 mean = sum / n;
  for (int i = 0; i < 3; ++i) {
    CHECK(std::abs(imu.GyroBias()[i]) <= 0.01);
    CHECK(mean[i] == Approx(imu.GyroBias()[i]).margin(4.0 * options.gyro_noise[i] / std::sqrt(n)));
    const double sigma = std::sqrt(sum_sq[i] / n - mean[i] * mean[i]);
    CHECK(sigma == Approx(options.gyro_noise[i]).epsilon(0.03));
  }
  CHECK(imu.GyroBias() != Vec3::Zero());

  ImuOptions scaled;
  scaled.accel_scale_error_max = 0.05;
  scaled.accel_range = 15.0;
  ImuModel scaled_imu(scaled, kDt, 3);
  scaled_imu.Update(0.0, Vec3::Zero(), Vec3(1.0, -2.0, 30.0));
  const Vec3 a = scaled_imu.Reading().accel;
  CHECK(a.x() >= 0.95);
  CHECK(a.x() <= 1.05);
  CHECK(a.x() != 1.0);
  CHECK(a.y() <= -1.9);
  CHECK(a.y() >= -2.1);
  CHECK(a.z() == 15.0);  // 30 m/s^2 is beyond the range
}

TEST_CASE("the IMU is deterministic in its seed", "[sim]") {
  ImuOptions options;
  options.accel_noise = Vec3::Constant(0.02);
  options.accel_bias_max = 0.1;
  const auto readings = [&](std::uint64_t seed) {
    ImuModel imu(options, kDt, seed);
    std::vector<double> out;
    for (int k = 0; k < 20; ++k) {
      imu.Update(T(k), Vec3::Zero(), Vec3(0.0, 0.0, 9.81));
      out.push_back(imu.Reading().accel.z());
    }
    return out;
  };
  CHECK(readings(5) == readings(5));
  CHECK(readings(5) != readings(6));
}

TEST_CASE("after a reset the IMU samples at once and forgets what was in flight", "[sim]") {
  ImuOptions options;
  options.sample_period_s = 0.01;
  options.latency_s = 0.02;
  ImuModel imu(options, kDt, 1);
  for (int k = 0; k < 30; ++k) imu.Update(T(k), Vec3::Constant(1.0), Vec3::Zero());
  imu.Reset();
  imu.Update(T(30), Vec3::Constant(2.0), Vec3::Zero());
  CHECK(imu.Reading().gyro == Vec3::Constant(2.0));  // the first sample stands in until delivery
  CHECK(imu.Reading().t_s == T(30));
}

TEST_CASE("negative or non-finite IMU figures are refused by name", "[sim]") {
  ImuOptions options;
  options.latency_s = -0.01;
  CHECK_THROWS_WITH(ImuModel(options, kDt, 0), Catch::Contains("imu latency"));
  options = ImuOptions{};
  options.gyro_noise.y() = std::nan("");
  CHECK_THROWS_AS(ImuModel(options, kDt, 0), InputError);
}

}  // namespace
}  // namespace naowalk::sim
