#pragma once
// The open-loop 50 Hz walk controller of paper §3.1: every cycle it reads the robot's reference
// joint angles, samples the LIPM trajectory, solves IK with those angles as the initial guess and
// sends the solution as the new joint targets; then it measures the stability margin (§4.2).

#include "naowalk/common/robot.hpp"
#include "naowalk/control/controller_options.hpp"
#include "naowalk/control/cycle_controller.hpp"
#include "naowalk/control/cycle_record.hpp"
#include "naowalk/ik/foot_to_foot_ik.hpp"
#include "naowalk/lipm/walk_plan.hpp"

namespace naowalk::control {

class WalkController final : public CycleController {
 public:
  // q_start: the angles the robot stands in at t = 0 (from CheckPlan); the first cycle's fallback.
  WalkController(const lipm::WalkPlan& plan, const ControllerOptions& options,
                 const LegAngles& q_start);

  // Runs one cycle at walk time t (s since the walk's start) and returns its record.
  const CycleRecord& Cycle(Robot& robot, double t) override;
  // The plan's cycles are done: cycle >= plan.SampleCount(cycle_s).
  bool Finished(int cycle) const override;

 private:
  const lipm::WalkPlan& plan_;
  ControllerOptions options_;
  int cycles_;  // plan.SampleCount(cycle_s)
  ik::FootToFootIk ik_;
  LegAngles last_good_;
  CycleRecord record_;
};

}  // namespace naowalk::control
