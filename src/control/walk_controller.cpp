#include "naowalk/control/walk_controller.hpp"

#include "naowalk/control/cycle_steps.hpp"
#include "naowalk/control/pose_targets.hpp"

namespace naowalk::control {

bool WalkController::Finished(int cycle) const { return cycle >= cycles_; }

WalkController::WalkController(const lipm::WalkPlan& plan, const ControllerOptions& options,
                               const LegAngles& q_start)
    : plan_(plan),
      options_(options),
      cycles_((Validate(options), plan.SampleCount(options.cycle_s))),
      last_good_(q_start) {}

const CycleRecord& WalkController::Cycle(Robot& robot, double t) {
  CycleRecord& r = record_;
  const CycleClock::time_point start = CycleClock::now();

  // §3.1: the current reference angles are the initial guess.
  r.q_warm = robot.ReferenceLegAngles();
  r.q_measured = robot.MeasuredLegAngles();
  r.imu = robot.ReadImu();

  r.sample = plan_.Sample(t);
  r.step_start_t = plan_.StepStart(r.sample.step);
  r.step_count = plan_.StepCount();
  r.desired = DesiredPoses(r.sample);
  const CycleClock::time_point planned = CycleClock::now();

  SolveTargets(ik_, r.sample.support, options_, last_good_, r);
  robot.SetLegTargets(r.q_command, options_.speed_fraction);
  const CycleClock::time_point solved = CycleClock::now();

  if (options_.measure) {
    r.fsr = robot.ReadFsrs();
  } else {
    r.fsr.setZero();
  }
  MeasureCycle(r.sample.support, options_, r);
  const CycleClock::time_point end = CycleClock::now();

  if (options_.time_cycles) {
    r.timing = {MicrosecondsBetween(start, planned), MicrosecondsBetween(planned, solved),
                MicrosecondsBetween(solved, end), MicrosecondsBetween(start, end)};
  }
  return r;
}

}  // namespace naowalk::control
