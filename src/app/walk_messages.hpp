#pragma once
// Conversions from one walk cycle (controller record + simulation truth) to the naowalk LCM
// messages. Each Fill* writes into a message object the walk reuses, so the 50 Hz loop does not
// allocate once the messages have their sizes.

#include <cstdint>
#include <string>

#include "naowalk/control/walk_controller.hpp"
#include "naowalk/controller_timing_t.hpp"
#include "naowalk/sim/nao_sim.hpp"
#include "naowalk/sim_truth_t.hpp"
#include "naowalk/stability_t.hpp"
#include "naowalk/walk_params_t.hpp"
#include "naowalk/walk_state_t.hpp"

namespace naowalk::app {

// What the simulation knows at a cycle, expressed in that cycle's support-sole frame.
struct CycleTruth {
  Iso3 X_W_torso = Iso3::Identity();  // torso pose in the world
  Vec3 p_S_torso = Vec3::Zero();      // torso position, m
  Vec3 p_S_swing = Vec3::Zero();      // the other (moving) sole's position, m
  bool cop_valid = false;             // any contact force at all
  Vec2 cop_S = Vec2::Zero();          // contact CoP of both feet, m
  Vec2 zmp_S = Vec2::Zero();          // ZMP from the contact wrench, m
  bool margin_valid = false;          // a support polygon of >= 3 corners and a CoP exist
  double margin_m = 0.0;              // contact CoP to the edge of the soles in contact, m
};

// The plan and the controller of a run (the simulation's settings are sim::SimOptions).
struct RunSettings {
  lipm::WalkParams walk;
  control::ControllerOptions controller;
};

// Simulated seconds -> LCM utime (µs), rounded to the nearest µs.
std::int64_t ToUtime(double t_s);

// The run's settings as published once on NAOWALK_PARAMS.
void FillParams(const RunSettings& run, const sim::SimOptions& sim, std::int64_t utime,
                naowalk::walk_params_t& msg);
void FillState(const control::CycleRecord& record, const lipm::WalkPlan& plan,
               const CycleTruth& truth, std::int64_t utime, naowalk::walk_state_t& msg);
void FillStability(const control::CycleRecord& record, const CycleTruth& truth,
                   std::int64_t utime, naowalk::stability_t& msg);
void FillTiming(const control::CycleRecord& record, ik::IkMethod method, std::int64_t utime,
                naowalk::controller_timing_t& msg);
void FillTruth(const sim::GroundTruth& truth, std::int64_t utime, naowalk::sim_truth_t& msg);

}  // namespace naowalk::app
