#pragma once
// Messages of every naowalk LCM type with every field set from a seeded generator, and a
// byte-level comparison (two messages are equal when they encode to the same bytes).

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "naowalk/common/nao_layout.hpp"
#include "naowalk/controller_timing_t.hpp"
#include "naowalk/sim_truth_t.hpp"
#include "naowalk/stability_t.hpp"
#include "naowalk/walk_params_t.hpp"
#include "naowalk/walk_state_t.hpp"
#include "test_support.hpp"

namespace naowalk::testing {

// The encoded bytes of an lcm-gen message.
template <class Msg>
std::vector<std::uint8_t> Encoded(const Msg& msg) {
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(msg.getEncodedSize()));
  msg.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
  return bytes;
}

template <std::size_t N>
void FillUniform(std::mt19937_64& rng, double (&values)[N], double lo, double hi) {
  for (double& value : values) value = Uniform(rng, lo, hi);
}

inline walk_params_t SampleParams(std::mt19937_64& rng, std::int64_t utime) {
  walk_params_t msg;
  msg.utime = utime;
  msg.sx = Uniform(rng, 0.0, 0.06);
  msg.sy = Uniform(rng, 0.03, 0.07);
  msg.ts = Uniform(rng, 0.5, 8.0);
  msg.td = Uniform(rng, 0.0, 4.0);
  msg.zc = Uniform(rng, 0.25, 0.33);
  msg.zm = Uniform(rng, 0.01, 0.06);
  msg.y_off = Uniform(rng, 0.0, 0.03);
  msg.g = 9.81;
  msg.steps = static_cast<std::int32_t>(rng() % 20) + 2;
  msg.control_period = 0.02;
  msg.dt = 0.001;
  msg.ik_method = "lm";
  msg.ik_joint_limits = 1;
  msg.speed_fraction = Uniform(rng, 0.1, 1.0);
  msg.measure = 1;
  msg.z_eps = 0.01;
  msg.angles_source = "reference";
  msg.fsr_filter = 0;
  msg.fsr_noise = Uniform(rng, 0.0, 0.5);
  msg.fsr_range = Uniform(rng, 1.0, 50.0);
  msg.fsr_nonlinearity = Uniform(rng, 0.0, 0.25);
  msg.fsr_hysteresis = Uniform(rng, 0.0, 0.5);
  msg.encoders = rng() % 2 ? "exact" : "quantised";
  msg.seed = static_cast<std::int64_t>(rng() >> 1);
  msg.solver = rng() % 2 ? "naowalk" : "bullet";
  msg.solver_iterations = static_cast<std::int32_t>(rng() % 100) + 1;
  msg.friction = Uniform(rng, 0.0, 2.0);
  msg.self_collision = rng() % 2;
  msg.urdf = "urdf/nao.urdf";
  msg.robot = "nao";
  msg.robot_file = "urdf/nao-robot.toml";
  msg.version = "0.1.0";
  return msg;
}

inline walk_state_t SampleState(std::mt19937_64& rng, std::int64_t utime) {
  walk_state_t msg;
  msg.utime = utime;
  msg.step = static_cast<std::int32_t>(rng() % 8);
  msg.step_kind = walk_state_t::STEP_NORMAL;
  msg.phase = walk_state_t::PHASE_SINGLE_SUPPORT;
  msg.t_step = Uniform(rng, 0.0, 2.25);
  msg.support_foot = static_cast<std::int8_t>(rng() % 2);
  msg.num_joints = kLegJointCount;
  for (std::string_view name : kLegJointNames) {
    msg.joint_names.emplace_back(name);
    msg.q_reference.push_back(Uniform(rng, -1.5, 1.5));
    msg.q_commanded.push_back(Uniform(rng, -1.5, 1.5));
    msg.q_measured.push_back(Uniform(rng, -1.5, 1.5));
  }
  FillUniform(rng, msg.p_S_torso_ref, -0.1, 0.35);
  FillUniform(rng, msg.q_S_torso_ref, -1.0, 1.0);
  FillUniform(rng, msg.p_S_torso, -0.1, 0.35);
  FillUniform(rng, msg.q_S_torso, -1.0, 1.0);
  FillUniform(rng, msg.p_S_swing_ref, -0.1, 0.1);
  FillUniform(rng, msg.q_S_swing_ref, -1.0, 1.0);
  FillUniform(rng, msg.p_S_swing, -0.1, 0.1);
  FillUniform(rng, msg.q_S_swing, -1.0, 1.0);
  FillUniform(rng, msg.p_W_torso, -0.1, 0.5);
  FillUniform(rng, msg.q_W_torso, -1.0, 1.0);
  msg.imu_utime = msg.utime - 20000;
  FillUniform(rng, msg.gyro, -2.0, 2.0);
  FillUniform(rng, msg.accel, -20.0, 20.0);
  msg.ik_failures = static_cast<std::int32_t>(rng() % 3);
  return msg;
}

inline stability_t SampleStability(std::mt19937_64& rng, std::int64_t utime) {
  stability_t msg;
  msg.utime = utime;
  msg.status = stability_t::STATUS_STABLE;
  msg.support_foot = static_cast<std::int8_t>(rng() % 2);
  FillUniform(rng, msg.fsr, 0.0, 25.0);
  for (auto& on_ground : msg.fsr_on_ground) on_ground = static_cast<std::int8_t>(rng() % 2);
  for (auto& position : msg.fsr_S) FillUniform(rng, position, -0.1, 0.1);
  FillUniform(rng, msg.cop_S, -0.05, 0.1);
  FillUniform(rng, msg.cop_gt_S, -0.05, 0.1);
  FillUniform(rng, msg.zmp_S, -0.05, 0.1);
  msg.num_aos_points = static_cast<std::int32_t>(rng() % 6) + 3;
  for (int i = 0; i < msg.num_aos_points; ++i) {
    msg.aos_S.push_back({Uniform(rng, -0.05, 0.1), Uniform(rng, -0.15, 0.05)});
  }
  msg.margin = Uniform(rng, -0.01, 0.05);
  msg.margin_gt = Uniform(rng, -0.01, 0.05);
  return msg;
}

inline controller_timing_t SampleTiming(std::mt19937_64& rng, std::int64_t utime) {
  controller_timing_t msg;
  msg.utime = utime;
  msg.cycle_us = Uniform(rng, 10.0, 100.0);
  msg.lipm_us = Uniform(rng, 0.1, 2.0);
  msg.ik_us = Uniform(rng, 5.0, 80.0);
  msg.measure_us = Uniform(rng, 0.5, 5.0);
  msg.ik_method = "nr";
  msg.ik_converged = 1;
  msg.ik_status = "converged";
  msg.ik_iterations = static_cast<std::int32_t>(rng() % 20) + 1;
  msg.ik_residual = Uniform(rng, 0.0, 1e-6);
  return msg;
}

inline sim_truth_t SampleTruth(std::mt19937_64& rng, std::int64_t utime) {
  sim_truth_t msg;
  msg.utime = utime;
  FillUniform(rng, msg.p_W_torso, -0.5, 0.5);
  FillUniform(rng, msg.q_W_torso, -1.0, 1.0);
  for (int foot = 0; foot < 2; ++foot) {
    FillUniform(rng, msg.p_W_sole[foot], -0.5, 0.5);
    FillUniform(rng, msg.q_W_sole[foot], -1.0, 1.0);
    FillUniform(rng, msg.cop_W_foot[foot], -0.5, 0.5);
    msg.foot_force[foot] = Uniform(rng, 0.0, 60.0);
    msg.foot_points[foot] = static_cast<std::int32_t>(rng() % 9);
  }
  FillUniform(rng, msg.cop_W, -0.5, 0.5);
  msg.total_force = msg.foot_force[0] + msg.foot_force[1];
  msg.other_contact_force = Uniform(rng, 0.0, 5.0);
  msg.self_contact_force = Uniform(rng, 0.0, 5.0);
  msg.zmp_valid = rng() % 2;
  FillUniform(rng, msg.zmp_W, -0.5, 0.5);
  FillUniform(rng, msg.com_W, -0.5, 0.5);
  FillUniform(rng, msg.v_com_W, -1.0, 1.0);
  FillUniform(rng, msg.q_W_imu, -1.0, 1.0);
  FillUniform(rng, msg.omega_imu, -5.0, 5.0);
  FillUniform(rng, msg.specific_force_imu, -20.0, 20.0);
  FillUniform(rng, msg.push_force_W, -20.0, 20.0);
  return msg;
}

}  // namespace naowalk::testing
