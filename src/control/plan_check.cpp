#include "naowalk/control/plan_check.hpp"

#include <sstream>

#include "naowalk/common/error.hpp"
#include "naowalk/control/pose_targets.hpp"

namespace naowalk::control {

LegAngles BentKneeGuess() {
  LegAngles q = LegAngles::Zero();
  for (Foot foot : {Foot::kLeft, Foot::kRight}) {
    const int o = LegOffset(foot);
    q[o + kHipPitch] = -0.45;
    q[o + kKneePitch] = 0.9;
    q[o + kAnklePitch] = -0.45;
  }
  return q;
}

PlanCheck CheckPlan(const lipm::WalkPlan& plan, const ControllerOptions& options) {
  ik::IkOptions ik_options = options.ik;
  ik_options.respect_joint_limits = true;  // what the robot can do, whatever the walk's option
  ik::FootToFootIk ik;
  PlanCheck check;
  LegAngles q = BentKneeGuess();
  const int samples = plan.SampleCount(options.cycle_s);
  for (int k = 0; k < samples; ++k) {
    const double t = k * options.cycle_s;
    const lipm::WalkSample sample = plan.Sample(t);
    const kinematics::FootToFootPoses desired = DesiredPoses(sample);
    const ik::IkResult result = ik.Solve(sample.support, desired.X_S_torso, desired.X_S_swing, q,
                                         ik::IkMethod::kLevenbergMarquardt, ik_options);
    const PoseErrors errors =
        ComputePoseErrors(desired, kinematics::FootToFootFk(sample.support, result.q));
    if (result.status != ik::IkStatus::kConverged && !Within(errors, options.accept)) {
      check.first_unreachable_t = t;
      check.status = result.status;
      check.residual = result.residual;
      check.errors = errors;
      return check;
    }
    q = result.q;
    if (k == 0) check.q_start = q;
  }
  check.reachable = true;
  return check;
}

void RequireReachable(const PlanCheck& check, const lipm::WalkParams& params) {
  if (check.reachable) return;
  std::ostringstream message;
  message << "trajectory unreachable within the joint limits at t = " << check.first_unreachable_t
          << " s (IK " << ik::ToString(check.status) << ": torso "
          << 1e3 * check.errors.torso_position_m << " mm, swing foot "
          << 1e3 * check.errors.swing_position_m << " mm from the target); zc = " << params.zc
          << " m, zm = " << params.zm << " m, sx = " << params.sx << " m, sy = " << params.sy
          << " m: lower zc or shorten the step";
  throw InputError(message.str());
}

}  // namespace naowalk::control
