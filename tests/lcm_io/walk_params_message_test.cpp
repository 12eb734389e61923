#include "naowalk/lcm_io/walk_params_message.hpp"

#include <catch2/catch.hpp>

namespace naowalk::lcm_io {
namespace {

TEST_CASE("walk_params_t carries the run's settings and gives the plan's parameters back",
          "[lcm_io]") {
  lipm::WalkParams walk;
  walk.sx = 0.041;
  walk.sy = 0.052;
  walk.ts = 1.7;
  walk.td = 0.6;
  walk.zc = 0.29;
  walk.zm = 0.045;
  walk.y_off = 0.012;
  walk.g = 9.8;
  walk.steps = 5;
  control::ControllerOptions controller;
  controller.ik_method = ik::IkMethod::kNewtonRaphson;
  controller.speed_fraction = 0.7;
  controller.angles = control::AngleSource::kSensor;
  controller.stability.z_eps = 0.02;
  sim::SimOptions sim;
  sim.dt = 0.002;
  sim.reference_solver = true;
  sim.friction = 0.5;
  sim.seed = 42;
  sim.quantise_encoders = true;
  sim.urdf_path = "elsewhere/robot.urdf";

  naowalk::walk_params_t msg;
  FillParams(walk, controller, sim, 1234, msg);
  CHECK(msg.utime == 1234);
  CHECK(msg.ik_method == "nr");
  CHECK(msg.speed_fraction == 0.7);
  CHECK(msg.angles_source == "sensor");
  CHECK(msg.z_eps == 0.02);
  CHECK(msg.dt == 0.002);
  CHECK(msg.solver == "bullet");
  CHECK(msg.friction == 0.5);
  CHECK(msg.seed == 42);
  CHECK(msg.encoders == "quantised");
  CHECK(msg.urdf == "elsewhere/robot.urdf");
  CHECK(msg.control_period == controller.cycle_s);
  CHECK_FALSE(msg.version.empty());

  const lipm::WalkParams back = WalkParamsOf(msg);
  CHECK(back.sx == walk.sx);
  CHECK(back.sy == walk.sy);
  CHECK(back.ts == walk.ts);
  CHECK(back.td == walk.td);
  CHECK(back.zc == walk.zc);
  CHECK(back.zm == walk.zm);
  CHECK(back.y_off == walk.y_off);
  CHECK(back.g == walk.g);
  CHECK(back.steps == walk.steps);
}

}  // namespace
}  // namespace naowalk::lcm_io
