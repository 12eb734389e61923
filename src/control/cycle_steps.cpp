#include "naowalk/control/cycle_steps.hpp"

namespace naowalk::control {

double MicrosecondsBetween(CycleClock::time_point from, CycleClock::time_point to) {
  return std::chrono::duration<double, std::micro>(to - from).count();
}

void SolveTargets(ik::FootToFootIk& ik, Foot support, const ControllerOptions& options,
                  LegAngles& last_good, CycleRecord& r) {
  r.ik = ik.Solve(support, r.desired.X_S_torso, r.desired.X_S_swing, r.q_warm, options.ik_method,
                  options.ik);
  r.ik_errors = ComputePoseErrors(r.desired, kinematics::FootToFootFk(support, r.ik.q));
  r.ik_ok = r.ik.status == ik::IkStatus::kConverged || Within(r.ik_errors, options.accept);
  if (r.ik_ok) {
    last_good = r.ik.q;
  } else {
    ++r.ik_failures;  // keep the last good targets
  }
  r.q_command = last_good;
}

void MeasureCycle(Foot support, const ControllerOptions& options, CycleRecord& r) {
  r.measured_fk = kinematics::FootToFootFk(support, r.q_measured);
  if (!options.measure) {
    r.sensor_positions_S.fill(Vec3::Zero());
    r.stability = UnmeasuredStability();
    return;
  }
  // Algorithms 4 and 5: the moving foot's sensors placed by forward kinematics (§4.3).
  const Iso3 X_S_swing = options.angles == AngleSource::kReference
                             ? kinematics::FootToFootFk(support, r.q_warm).X_S_swing
                             : r.measured_fk.X_S_swing;
  r.sensor_positions_S = stability::SensorPositions(support, X_S_swing);
  r.stability = stability::Measure(r.sensor_positions_S, r.fsr, options.stability);
}

}  // namespace naowalk::control
