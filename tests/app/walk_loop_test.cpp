// The walk loop (src/app/walk_loop) when the physics blows up in the middle of a walk, here an arm
// swung faster than a tightened limit allows: the loop stops in that control period with the
// reason, the observers have seen every cycle before it, and the walk still ends for them (a log
// is closed complete).
#include "walk_loop.hpp"

#include <catch2/catch.hpp>
#include <csignal>
#include <string>

#include "naowalk/control/plan_check.hpp"
#include "naowalk/control/walk_controller.hpp"
#include "naowalk/lipm/walk_plan.hpp"
#include "naowalk/sim/nao_sim.hpp"

namespace naowalk::app {
namespace {

// Counts the cycles and ends it sees; at cycle kKick it swings an arm at full speed.
struct Recorder : WalkObserver {
  static constexpr int kKick = 100;
  explicit Recorder(sim::NaoSim& r) : robot(r) {}
  sim::NaoSim& robot;
  int cycles = 0;
  int last_index = -1;
  int ends = 0;
  void OnCycle(const WalkCycle& cycle) override {
    ++cycles;
    last_index = cycle.index;
    if (cycle.index == kKick) robot.SetJointTarget("LShoulderPitch", -1.5, 1.0);
  }
  void OnWalkEnd() override { ++ends; }
};

TEST_CASE("a divergence in the middle of a walk ends the loop at that period, with its reason",
          "[app]") {
  lipm::WalkParams params;
  params.steps = 3;
  const lipm::WalkPlan plan(params);
  const control::ControllerOptions controller_options;
  sim::SimOptions options;
  // The walk's joints turn at up to about 2.3 rad/s (at the first step's start); the kicked arm
  // at up to its 8.3 rad/s.
  options.divergence.max_joint_speed = 3.0;
  sim::NaoSim robot(options);
  const control::PlanCheck check = control::CheckPlan(plan, controller_options);
  REQUIRE(check.reachable);
  robot.PlaceStanding(check.q_start);
  robot.Advance(0.5);  // no divergence standing still
  control::WalkController controller(plan, controller_options, check.q_start);
  WalkLoop loop;
  Recorder recorder(robot);
  loop.Add(recorder);
  const volatile std::sig_atomic_t stop = 0;
  const WalkLoopResult result =
      loop.Run(robot, controller, controller_options.cycle_s, stop, false);
  INFO(result.diverged);
  CHECK_THAT(result.diverged, Catch::StartsWith("simulation diverged at t = ") &&
                                  Catch::Contains("joint LShoulderPitch turns at") &&
                                  Catch::Contains("rad/s (limit 3 rad/s)"));
  CHECK_FALSE(result.fell);
  // It blew up within a few periods of the kick (the servo takes a period or two to reach speed).
  CHECK(recorder.cycles > Recorder::kKick);
  CHECK(recorder.cycles <= Recorder::kKick + 3);
  CHECK(recorder.last_index == recorder.cycles - 1);
  CHECK(recorder.ends == 1);
  // Walk time: within the period after the last cycle the observers saw.
  const double cycle_s = controller_options.cycle_s;
  CHECK(result.t_reached > recorder.last_index * cycle_s);
  CHECK(result.t_reached <= (recorder.last_index + 1) * cycle_s + 1e-9);
}

}  // namespace
}  // namespace naowalk::app
