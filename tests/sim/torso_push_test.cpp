#include "naowalk/sim/torso_push.hpp"

#include <catch2/catch.hpp>
#include <vector>

#include "naowalk/common/error.hpp"
#include "naowalk/model/standing_pose.hpp"
#include "naowalk/sim/nao_sim.hpp"

namespace naowalk::sim {
namespace {

TEST_CASE("a push string gives time, force and duration; anything else is refused", "[sim]") {
  const TorsoPush p = ParsePush("1.5:10,-4", "--push");
  CHECK(p.t_s == 1.5);
  CHECK(p.force_W == Vec2(10.0, -4.0));
  CHECK(p.duration_s == 0.1);
  CHECK(ParsePush("2:0,7:0.25", "--push").duration_s == 0.25);
  for (const char* bad : {"", "1", "1:2", "1:2,3:", "x:1,2", "1:2,3,4", "1:2,3:0.1:5", "1:nan,0"}) {
    INFO(bad);
    CHECK_THROWS_WITH(ParsePush(bad, "--push"),
                      Catch::Contains("--push must be T:FX,FY[:DURATION]"));
  }
  CHECK_THROWS_WITH(ParsePush("1:2,3:0", "--push"),
                    Catch::Contains("--push duration must be in (0, 5] s"));
}

TEST_CASE("pushes act over [t, t + duration) and add up", "[sim]") {
  const std::vector<TorsoPush> pushes{{1.0, {10.0, 0.0}, 0.1}, {1.05, {0.0, 5.0}, 0.1}};
  CHECK(PushForceAt(pushes, 0.999).isZero());
  CHECK(PushForceAt(pushes, 1.0) == Vec3(10.0, 0.0, 0.0));
  CHECK(PushForceAt(pushes, 1.06) == Vec3(10.0, 5.0, 0.0));
  CHECK(PushForceAt(pushes, 1.1) == Vec3(0.0, 5.0, 0.0));
  CHECK(PushForceAt(pushes, 1.16).isZero());
}

TEST_CASE("a push on the standing NAO moves it the push's way, by at most the impulse / mass",
          "[sim]") {
  // The same standing robot with and without 0.4 N s to the left over 50 ms.
  const auto run = [](std::vector<TorsoPush> pushes, Vec3& force_during) {
    SimOptions options;
    options.pushes = std::move(pushes);
    NaoSim robot(options);
    robot.PlaceStanding(model::StandingLegAngles(robot.Model(), 0.30));
    robot.Advance(0.2);
    CHECK(robot.Truth().push_force_W.isZero());
    robot.Advance(0.01);
    force_during = robot.Truth().push_force_W;
    robot.Advance(0.04);
    const double vy = robot.Truth().v_W_com.y();
    robot.Advance(0.01);
    CHECK(robot.Truth().push_force_W.isZero());
    return vy;
  };
  Vec3 pushed_force, quiet_force;
  const double pushed = run({{0.2, {0.0, 8.0}, 0.05}}, pushed_force);
  const double quiet = run({}, quiet_force);
  CHECK(pushed_force == Vec3(0.0, 8.0, 0.0));
  CHECK(quiet_force.isZero());
  // The feet's friction and the ankles take part of it; what is left moves the centre of mass.
  NaoSim reference{SimOptions{}};
  const double most = 0.4 / reference.Model().TotalMass();
  INFO("velocity gained " << pushed - quiet << " m/s, impulse / mass " << most);
  CHECK(pushed - quiet > 0.05 * most);
  CHECK(pushed - quiet < most);
}

}  // namespace
}  // namespace naowalk::sim
