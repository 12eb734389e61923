#include "naowalk/control/walk_controller.hpp"

#include <chrono>

#include "naowalk/control/pose_targets.hpp"

namespace naowalk::control {

namespace {

using Clock = std::chrono::steady_clock;

double MicrosecondsBetween(Clock::time_point from, Clock::time_point to) {
  return std::chrono::duration<double, std::micro>(to - from).count();
}

}  // namespace

bool WalkController::Finished(int cycle) const { return cycle >= cycles_; }

WalkController::WalkController(const lipm::WalkPlan& plan, const ControllerOptions& options,
                               const LegAngles& q_start)
    : plan_(plan),
      options_(options),
      cycles_((Validate(options), plan.SampleCount(options.cycle_s))),
      last_good_(q_start) {}

const CycleRecord& WalkController::Cycle(Robot& robot, double t) {
  CycleRecord& r = record_;
  const Clock::time_point start = Clock::now();

  // §3.1: the current reference angles are the initial guess.
  r.q_warm = robot.ReferenceLegAngles();
  r.q_measured = robot.MeasuredLegAngles();
  r.imu = robot.ReadImu();

  r.sample = plan_.Sample(t);
  r.step_start_t = plan_.StepStart(r.sample.step);
  r.step_count = plan_.StepCount();
  r.desired = DesiredPoses(r.sample);
  const Clock::time_point planned = Clock::now();

  r.ik = ik_.Solve(r.sample.support, r.desired.X_S_torso, r.desired.X_S_swing, r.q_warm,
                   options_.ik_method, options_.ik);
  r.ik_errors = ComputePoseErrors(r.desired, kinematics::FootToFootFk(r.sample.support, r.ik.q));
  r.ik_ok = r.ik.status == ik::IkStatus::kConverged || Within(r.ik_errors, options_.accept);
  if (r.ik_ok) {
    last_good_ = r.ik.q;
  } else {
    ++r.ik_failures;  // keep the last good targets
  }
  r.q_command = last_good_;
  robot.SetLegTargets(r.q_command, options_.speed_fraction);
  const Clock::time_point solved = Clock::now();

  r.measured_fk = kinematics::FootToFootFk(r.sample.support, r.q_measured);
  if (options_.measure) {
    // Algorithms 4 and 5: the moving foot's sensors placed by forward kinematics (§4.3).
    const Iso3 X_S_swing = options_.angles == AngleSource::kReference
                               ? kinematics::FootToFootFk(r.sample.support, r.q_warm).X_S_swing
                               : r.measured_fk.X_S_swing;
    r.fsr = robot.ReadFsrs();
    r.sensor_positions_S = stability::SensorPositions(r.sample.support, X_S_swing);
    r.stability = stability::Measure(r.sensor_positions_S, r.fsr, options_.stability);
  } else {
    r.fsr.setZero();
    r.sensor_positions_S.fill(Vec3::Zero());
    r.stability = UnmeasuredStability();
  }
  const Clock::time_point end = Clock::now();

  if (options_.time_cycles) {
    r.timing = {MicrosecondsBetween(start, planned), MicrosecondsBetween(planned, solved),
                MicrosecondsBetween(solved, end), MicrosecondsBetween(start, end)};
  }
  return r;
}

}  // namespace naowalk::control
