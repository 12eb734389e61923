#pragma once
// Before a walk starts: is every sample of the plan reachable by IK within the joint limits?
// (An unreachable plan, e.g. zc = 0.34 m, must stop with a clear message, not fall mid-walk.)

#include "naowalk/control/controller_options.hpp"
#include "naowalk/lipm/walk_plan.hpp"

namespace naowalk::control {

struct PlanCheck {
  bool reachable = false;
  double first_unreachable_t = 0.0;                // s, valid when !reachable
  ik::IkStatus status = ik::IkStatus::kConverged;  // the failing solve's status
  double residual = 0.0;                           // the failing solve's residual
  PoseErrors errors;                               // the failing solve's pose errors
  LegAngles q_start = LegAngles::Zero();  // IK solution at t = 0: pose B, the standing pose
};

// Knees bent, feet flat: a guess from which IK reaches the standing pose at any usable zc.
LegAngles BentKneeGuess();

// Solves IK (Levenberg-Marquardt with joint limits, warm-started from the previous sample, as the
// controller will) at every controller cycle of the plan, from a bent-knee guess at t = 0; a
// sample is reachable when the solution is within options.accept of p_d.
PlanCheck CheckPlan(const lipm::WalkPlan& plan, const ControllerOptions& options);

// Throws InputError naming the first unreachable time and the plan's heights when !check.reachable.
void RequireReachable(const PlanCheck& check, const lipm::WalkParams& params);

}  // namespace naowalk::control
