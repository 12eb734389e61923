#include "naowalk/lcm_io/walk_params_message.hpp"

#include "naowalk/ik/ik_method.hpp"

namespace naowalk::lcm_io {

void FillParams(const lipm::WalkParams& walk, const control::ControllerOptions& controller,
                const sim::SimOptions& sim, std::int64_t utime, naowalk::walk_params_t& msg) {
  msg.utime = utime;
  msg.sx = walk.sx;
  msg.sy = walk.sy;
  msg.ts = walk.ts;
  msg.td = walk.td;
  msg.zc = walk.zc;
  msg.zm = walk.zm;
  msg.y_off = walk.y_off;
  msg.g = walk.g;
  msg.steps = walk.steps;
  msg.control_period = controller.cycle_s;
  msg.dt = sim.dt;
  msg.ik_method = ik::ToString(controller.ik_method);
  msg.ik_joint_limits = controller.ik.respect_joint_limits;
  msg.speed_fraction = controller.speed_fraction;
  msg.measure = controller.measure;
  msg.z_eps = controller.stability.z_eps;
  msg.angles_source =
      controller.angles == control::AngleSource::kReference ? "reference" : "sensor";
  msg.fsr_filter = controller.stability.filter_off_ground;
  msg.fsr_noise = sim.fsr_noise.sigma;
  msg.fsr_range = sim.fsr_range_max;
  msg.fsr_nonlinearity = sim.fsr_transfer.nonlinearity;
  msg.fsr_hysteresis = sim.fsr_transfer.hysteresis;
  msg.encoders = sim.quantise_encoders ? "quantised" : "exact";
  msg.seed = static_cast<std::int64_t>(sim.seed);
  msg.solver = sim::SolverName(sim);
  msg.solver_iterations = sim.solver_iterations;
  msg.friction = sim.friction;
  msg.self_collision = sim.self_collision;
  msg.urdf = sim.urdf_path;
  msg.robot = sim.robot;
  msg.robot_file = sim.robot_file;
  msg.version = NAOWALK_VERSION;
}

lipm::WalkParams WalkParamsOf(const naowalk::walk_params_t& msg) {
  lipm::WalkParams walk;
  walk.sx = msg.sx;
  walk.sy = msg.sy;
  walk.ts = msg.ts;
  walk.td = msg.td;
  walk.zc = msg.zc;
  walk.zm = msg.zm;
  walk.y_off = msg.y_off;
  walk.g = msg.g;
  walk.steps = msg.steps;
  return walk;
}

}  // namespace naowalk::lcm_io
