#include "naowalk/sim/fsr_model.hpp"

#include <catch2/catch.hpp>

#include "naowalk/common/error.hpp"
#include "test_support.hpp"

namespace naowalk::sim {
namespace {

Vec2 Sensor(Foot foot, int k) {
  const auto& p = kFsrPositionsInSole[static_cast<size_t>(FsrOffset(foot) + k)];
  return Vec2(p[0], p[1]);
}

Vec2 WeightedCentre(Foot foot, const std::array<double, kFsrPerFoot>& w) {
  Vec2 c = Vec2::Zero();
  for (int k = 0; k < kFsrPerFoot; ++k) c += w[static_cast<size_t>(k)] * Sensor(foot, k);
  return c;
}

TEST_CASE("inside the sensor quadrilateral the weights reproduce the CoP", "[sim]") {
  auto rng = testing::SeededRng();
  for (Foot foot : {Foot::kLeft, Foot::kRight}) {
    for (int trial = 0; trial < 500; ++trial) {
      // A random convex combination of the four sensors lies inside their quadrilateral.
      std::array<double, 4> mix{};
      double total = 0.0;
      for (double& m : mix) total += (m = testing::Uniform(rng, 0.0, 1.0));
      Vec2 cop = Vec2::Zero();
      for (int k = 0; k < 4; ++k) cop += mix[static_cast<size_t>(k)] / total * Sensor(foot, k);
      const auto w = FsrWeights(foot, cop);
      double sum = 0.0;
      for (double x : w) {
        REQUIRE(x >= 0.0);
        sum += x;
      }
      REQUIRE(sum == Approx(1.0).epsilon(1e-12));
      REQUIRE(testing::MaxAbsDiff(WeightedCentre(foot, w), cop) < 1e-12);
    }
  }
}

TEST_CASE("a CoP on a sensor puts all the force on that sensor", "[sim]") {
  for (int k = 0; k < kFsrPerFoot; ++k) {
    const auto w = FsrWeights(Foot::kRight, Sensor(Foot::kRight, k));
    for (int j = 0; j < kFsrPerFoot; ++j) {
      CHECK(w[static_cast<size_t>(j)] == Approx(j == k ? 1.0 : 0.0).margin(1e-12));
    }
  }
}

TEST_CASE("a CoP outside the quadrilateral moves onto its edge", "[sim]") {
  // Far in front of the left foot: only the two front sensors carry load.
  const auto w = FsrWeights(Foot::kLeft, Vec2(0.2, 0.003));
  CHECK(w[0] + w[1] == Approx(1.0));
  CHECK(w[2] == 0.0);
  CHECK(w[3] == 0.0);
}

constexpr double kNoSaturation = 0.0;

TEST_CASE("without noise the readings are the distributed contact forces", "[sim]") {
  FsrModel model(FsrNoise{}, kNoSaturation, 7);
  const Vec2 cop_left(0.01, 0.002);
  const Vec2 cop_right(0.03, -0.004);
  const FsrForces f = model.Read({20.0, 31.0}, {cop_left, cop_right});
  CHECK(f.head<4>().sum() == Approx(20.0));
  CHECK(f.tail<4>().sum() == Approx(31.0));
  Vec2 centre = Vec2::Zero();
  for (int k = 0; k < 4; ++k) centre += f[k] / 20.0 * Sensor(Foot::kLeft, k);
  CHECK(testing::MaxAbsDiff(centre, cop_left) < 1e-12);
  CHECK(model.Read({0.0, 0.0}, {cop_left, cop_right}).isZero());
}

TEST_CASE("the FSR CoP of both feet is eq. 82 over the sensors placed by the sole poses", "[sim]") {
  FsrForces f = FsrForces::Zero();
  f[0] = 10.0;  // LFsrFL
  f[7] = 30.0;  // RFsrRR
  Iso3 X_left = Iso3::Identity();
  X_left.translation() = Vec3(0.0, 0.05, 0.0);
  Iso3 X_right = Iso3::Identity();
  X_right.translation() = Vec3(0.1, -0.05, 0.0);
  X_right.linear() = Eigen::AngleAxisd(0.3, Vec3::UnitZ()).toRotationMatrix();
  const Vec3 fl = X_left * Vec3(Sensor(Foot::kLeft, 0).x(), Sensor(Foot::kLeft, 0).y(), 0.0);
  const Vec3 rr = X_right * Vec3(Sensor(Foot::kRight, 3).x(), Sensor(Foot::kRight, 3).y(), 0.0);
  const Vec3 cop = FsrCentreOfPressure(f, {X_left, X_right});
  CHECK(testing::MaxAbsDiff(cop, Vec3(0.25 * fl + 0.75 * rr)) < 1e-15);
  CHECK_THROWS_AS(FsrCentreOfPressure(FsrForces::Zero(), {X_left, X_right}), InputError);
}

TEST_CASE("noise: a foot in the air reads a small positive force, reproducibly", "[sim]") {
  const FsrNoise noise{0.3, 0.05};
  FsrModel a(noise, kNoSaturation, 42);
  FsrModel b(noise, kNoSaturation, 42);
  FsrModel c(noise, kNoSaturation, 43);
  const Vec2 cop(0.02, 0.0);
  for (int i = 0; i < kFsrCount; ++i) {
    CHECK(a.Bias()[i] >= 0.0);
    CHECK(a.Bias()[i] <= 0.3);
  }
  CHECK(a.Bias() != c.Bias());
  double air_sum = 0.0;
  const int reads = 200;
  for (int k = 0; k < reads; ++k) {
    const FsrForces fa = a.Read({0.0, 25.0}, {cop, cop});
    const FsrForces fb = b.Read({0.0, 25.0}, {cop, cop});
    REQUIRE(fa == fb);
    REQUIRE((fa.array() >= 0.0).all());
    air_sum += fa.head<4>().sum();
  }
  // The mean air reading is the bias sum (noise averages out, clamping adds a little).
  CHECK(air_sum / reads == Approx(a.Bias().head<4>().sum()).margin(0.1));
  CHECK(air_sum / reads > 0.0);
  CHECK_THROWS_AS(FsrModel(FsrNoise{-1.0, 0.0}, kNoSaturation, 1), InputError);
}

TEST_CASE("readings saturate at the sensor's working range", "[sim]") {
  FsrModel exact(FsrNoise{}, kNoSaturation, 7);
  FsrModel nao(FsrNoise{}, 25.0, 7);
  // The left foot's CoP on its front-left sensor: 40 N there, more than the sensor reads.
  const Vec2 on_sensor = Sensor(Foot::kLeft, 0);
  const Vec2 centre(0.02, 0.0);
  const FsrForces f_exact = exact.Read({40.0, 20.0}, {on_sensor, centre});
  const FsrForces f_nao = nao.Read({40.0, 20.0}, {on_sensor, centre});
  CHECK(f_exact[0] == Approx(40.0));
  CHECK(f_nao[0] == 25.0);
  for (int i = 1; i < kFsrCount; ++i) CHECK(f_nao[i] == f_exact[i]);  // below the range
  CHECK(f_nao.maxCoeff() <= 25.0);
  CHECK_THROWS_AS(FsrModel(FsrNoise{}, -1.0, 1), InputError);
}

}  // namespace
}  // namespace naowalk::sim
