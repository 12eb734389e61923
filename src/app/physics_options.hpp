#pragma once
// The physics flags shared by `naowalk stand` and `naowalk walk`: the time step, the contact
// solver and its iterations, and the ground's friction.

#include <CLI/CLI.hpp>
#include <string>

#include "naowalk/sim/nao_sim.hpp"

namespace naowalk::app {

// The flags' values that are not SimOptions fields as they stand.
struct PhysicsFlags {
  std::string solver = "naowalk";
  std::string self_collision = "on";
  std::string robot = "nao";  // robot profile (sim/robot_profile.hpp)
  std::string robot_file;     // the profile's file; empty: the profile's own
};

// Adds --robot --robot-file --dt --solver --solver-iterations --friction --self-collision, bound to
// options and flags (defaults shown).
void AddPhysicsOptions(CLI::App& command, sim::SimOptions& options, PhysicsFlags& flags);

// Checks the values (InputError naming the flag and its range), applies the robot profile
// (reading its file) and the solver choice:
// naowalk: naowalk's solver (sim/robot_constraint_solver), the hard joint rows solved again after
//   the contacts, one joint-row pass per iteration (the defaults);
// bullet: Bullet's btMultiBodyConstraintSolver in its own row order with two joint-row passes,
//   which keeps the HipYawPitch coupling within 1e-4 rad (one pass leaves 1.5e-4 under load).
void ResolvePhysicsOptions(const PhysicsFlags& flags, sim::SimOptions& options);

}  // namespace naowalk::app
