#include "naowalk/stability/sensor_positions.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "test_support.hpp"

using naowalk::Foot;
using naowalk::FsrOffset;
using naowalk::Iso3;
using naowalk::kFsrPerFoot;
using naowalk::kFsrPositionsInSole;
using naowalk::Vec3;
using naowalk::stability::SensorPositions;

TEST_CASE("Support sensors sit at their sole positions", "[stability]") {
  for (const Foot support : {Foot::kLeft, Foot::kRight}) {
    Iso3 X_S_swing = Iso3::Identity();
    X_S_swing.translation() = Vec3(0.02, support == Foot::kLeft ? -0.1 : 0.1, 0.03);
    const auto p = SensorPositions(support, X_S_swing);
    for (int k = 0; k < kFsrPerFoot; ++k) {
      const int i = FsrOffset(support) + k;
      CHECK(p[i] == Vec3(kFsrPositionsInSole[i][0], kFsrPositionsInSole[i][1], 0.0));
    }
  }
}

TEST_CASE("Swing sensors follow a yawed and shifted swing sole", "[stability]") {
  // Swing sole turned 90 degrees left and moved to (0.01, -0.1, 0.02): (x, y, 0) -> (0.01 - y,
  // -0.1 + x, 0.02).
  Iso3 X_S_swing = Iso3::Identity();
  X_S_swing.rotate(Eigen::AngleAxisd(std::numbers::pi / 2, Vec3::UnitZ()));
  X_S_swing.pretranslate(Vec3(0.01, -0.1, 0.02));
  const auto p = SensorPositions(Foot::kLeft, X_S_swing);
  for (int k = 0; k < kFsrPerFoot; ++k) {
    const int i = FsrOffset(Foot::kRight) + k;
    const Vec3 expected(0.01 - kFsrPositionsInSole[i][1], -0.1 + kFsrPositionsInSole[i][0], 0.02);
    CHECK(naowalk::testing::MaxAbsDiff(p[i], expected) < 1e-15);
  }
}

TEST_CASE("Swing sensors keep their in-sole distances under a random pose", "[stability]") {
  auto rng = naowalk::testing::SeededRng(56);
  for (int trial = 0; trial < 100; ++trial) {
    const auto random_vec3 = [&rng] {
      return Vec3(naowalk::testing::Uniform(rng, -1, 1), naowalk::testing::Uniform(rng, -1, 1),
                  naowalk::testing::Uniform(rng, -1, 1));
    };
    Iso3 X_S_swing = Iso3::Identity();
    X_S_swing.rotate(
        Eigen::AngleAxisd(naowalk::testing::Uniform(rng, -1, 1), random_vec3().normalized()));
    X_S_swing.pretranslate(0.1 * random_vec3());
    const Foot support = trial % 2 == 0 ? Foot::kLeft : Foot::kRight;
    const auto p = SensorPositions(support, X_S_swing);
    const int o = FsrOffset(naowalk::Other(support));
    for (int a = 0; a < kFsrPerFoot; ++a) {
      for (int b = a + 1; b < kFsrPerFoot; ++b) {
        const double in_sole =
            std::hypot(kFsrPositionsInSole[o + a][0] - kFsrPositionsInSole[o + b][0],
                       kFsrPositionsInSole[o + a][1] - kFsrPositionsInSole[o + b][1]);
        REQUIRE((p[o + a] - p[o + b]).norm() == Approx(in_sole).epsilon(1e-12));
      }
    }
  }
}
