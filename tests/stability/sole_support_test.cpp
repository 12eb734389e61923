#include "naowalk/stability/sole_support.hpp"

#include <catch2/catch.hpp>
#include <numbers>

using naowalk::Foot;
using naowalk::Iso3;
using naowalk::SoleOutline;
using naowalk::Vec2;
using naowalk::Vec3;
using naowalk::stability::SupportMargin;
using naowalk::stability::SupportOfSoles;

namespace {
Iso3 At(double x, double y, double yaw = 0.0) {
  Iso3 X = Iso3::Identity();
  X.linear() = Eigen::AngleAxisd(yaw, Vec3::UnitZ()).toRotationMatrix();
  X.translation() = Vec3(x, y, 0.0);
  return X;
}
}  // namespace

TEST_CASE("One sole: its outline box, and the margin of a point inside it", "[stability]") {
  const SoleOutline outline;
  const auto support = SupportOfSoles({At(0, 0), At(0, -0.1)}, {true, false}, outline);
  REQUIRE(support.size == 4);
  // At the sole origin, the nearest edge of the left sole is the inner one, 38 mm away.
  CHECK(SupportMargin(support, Vec2(0.0, 0.0)) == Approx(outline.inner));
  // 1 cm behind the heel: outside by 1 cm.
  CHECK(SupportMargin(support, Vec2(-outline.back - 0.01, 0.0)) == Approx(-0.01));
}

TEST_CASE("Two soles side by side: the hull spans the gap between them", "[stability]") {
  const SoleOutline outline;
  const auto support = SupportOfSoles({At(0, 0.05), At(0, -0.05)}, {true, true}, outline);
  REQUIRE(support.size == 4);  // the two boxes' outer corners
  // Midway between the feet, the nearest edge is the heel line, 48 mm behind.
  CHECK(SupportMargin(support, Vec2(0.0, 0.0)) == Approx(outline.back));
  // Outer edge of the left sole is at y = 0.05 + 0.048.
  CHECK(SupportMargin(support, Vec2(0.033, 0.05 + 0.048 - 0.002)) == Approx(0.002));
}

TEST_CASE("Sole poses move and turn the outline; no contact gives an empty support",
          "[stability]") {
  const SoleOutline outline;
  const auto turned =
      SupportOfSoles({At(0.2, 0.0, std::numbers::pi / 2), At(0, 0)}, {true, false}, outline);
  REQUIRE(turned.size == 4);
  // Turned 90°: the toe now points to +y, so 10 cm to the left of the origin is inside the toe.
  CHECK(SupportMargin(turned, Vec2(0.2, 0.1)) == Approx(outline.front - 0.1));
  CHECK(SupportOfSoles({At(0, 0), At(0, 0)}, {false, false}, outline).size == 0);
}
