#include "naowalk/sim/ground_truth.hpp"

#include <catch2/catch.hpp>
#include <vector>

#include "test_support.hpp"

namespace naowalk::sim {
namespace {

ContactPoint Point(int link, const Vec3& p, double normal_force) {
  ContactPoint c;
  c.link = link;
  c.p_W = p;
  c.normal_force = normal_force;
  c.f_W = Vec3(0, 0, normal_force);
  return c;
}

TEST_CASE("a foot's CoP: force-weighted mean of its points, also in the sole frame", "[sim]") {
  const std::vector<ContactPoint> contacts = {
      Point(3, Vec3(0.1, 0.0, 0.0), 10.0), Point(3, Vec3(0.0, 0.1, 0.0), 30.0),
      Point(5, Vec3(9.0, 9.0, 0.0), 100.0)};  // another link: ignored
  Iso3 X_W_sole = Iso3::Identity();
  X_W_sole.translation() = Vec3(0.02, 0.03, 0.0);
  X_W_sole.linear() = Eigen::AngleAxisd(0.5, Vec3::UnitZ()).toRotationMatrix();
  const FootContact foot = SummariseFootContact(contacts, 3, X_W_sole);
  CHECK(foot.points == 2);
  CHECK(foot.normal_force == Approx(40.0));
  CHECK(testing::MaxAbsDiff(foot.p_W_cop, Vec3(0.025, 0.075, 0.0)) < 1e-15);
  const Vec3 back = X_W_sole * Vec3(foot.p_S_cop.x(), foot.p_S_cop.y(), 0.0);
  CHECK(testing::MaxAbsDiff(back, foot.p_W_cop) < 1e-15);
  const FootContact none = SummariseFootContact(contacts, 4, X_W_sole);
  CHECK(none.points == 0);
  CHECK(none.normal_force == 0.0);
}

TEST_CASE("at rest the ZMP is below the CoM", "[sim]") {
  Vec3 zmp;
  REQUIRE(ZmpFromMomentumRate(5.0, 9.81, Vec3(0.03, -0.01, 0.25), Vec3::Zero(), Vec3::Zero(), zmp));
  CHECK(testing::MaxAbsDiff(zmp, Vec3(0.03, -0.01, 0.0)) < 1e-15);
}

TEST_CASE("the ZMP of a point mass accelerating forward lies behind it (LIPM)", "[sim]") {
  // A point mass m at height h with horizontal acceleration a: L about the origin changes by
  // d/dt (p x m v) = p x m a; the ZMP is x - h a / g.
  const double m = 5.0, g = 9.81, h = 0.26, a = 1.5;
  const Vec3 p(0.04, 0.0, h);
  const Vec3 dP(m * a, 0.0, 0.0);
  const Vec3 dL = p.cross(dP);
  Vec3 zmp;
  REQUIRE(ZmpFromMomentumRate(m, g, p, dP, dL, zmp));
  CHECK(zmp.x() == Approx(0.04 - h * a / g));
  CHECK(zmp.y() == Approx(0.0).margin(1e-15));
}

TEST_CASE("no ZMP while falling freely", "[sim]") {
  Vec3 zmp(1, 2, 3);
  const Vec3 dP(0, 0, -5.0 * 9.81);
  CHECK_FALSE(ZmpFromMomentumRate(5.0, 9.81, Vec3(0, 0, 1), dP, Vec3::Zero(), zmp));
  CHECK(zmp == Vec3(1, 2, 3));
}

}  // namespace
}  // namespace naowalk::sim
