#include "naowalk/control/cycle_steps.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>

#include "naowalk/control/cycle_record.hpp"
#include "naowalk/kinematics/nao_legs.hpp"
#include "naowalk/stability/sensor_positions.hpp"
#include "test_support.hpp"

// The controller cycle's shared steps on their own, without a simulator: poses built by FK of
// hand-set leg angles, FSR readings set by hand.

namespace naowalk::control {
namespace {

using stability::MarginStatus;
using testing::MaxAbsDiff;

// Both legs bent at the knee, soles flat (hip + knee + ankle pitch = 0), HipYawPitch 0.
LegAngles BentLegs(double support_knee, double swing_knee, Foot support) {
  LegAngles q = LegAngles::Zero();
  for (Foot foot : {Foot::kLeft, Foot::kRight}) {
    const int o = LegOffset(foot);
    const double knee = foot == support ? support_knee : swing_knee;
    q[o + kHipPitch] = -knee / 2.0;
    q[o + kKneePitch] = knee;
    q[o + kAnklePitch] = -knee / 2.0;
  }
  return q;
}

// Standing on `support` with the other foot lifted by its more bent knee.
LegAngles SwingLifted(Foot support) { return BentLegs(0.8, 1.3, support); }

// An angle vector that is no walking pose at all: tells "held" targets from fresh ones.
LegAngles Marker(double value) { return LegAngles::Constant(value); }

CycleRecord RecordFor(Foot support, const LegAngles& q_answer) {
  CycleRecord r;
  r.desired = kinematics::FootToFootFk(support, q_answer);
  return r;
}

// The CoP of eq. 82 by hand: the force-weighted mean of the sensors' (x, y).
Vec2 WeightedMean(const std::array<Vec3, kFsrCount>& p, const FsrForces& f) {
  Vec2 sum = Vec2::Zero();
  for (int i = 0; i < kFsrCount; ++i) sum += f[i] * p[static_cast<size_t>(i)].head<2>();
  return sum / f.sum();
}

TEST_CASE("MicrosecondsBetween: exact for known durations, signed", "[control]") {
  const CycleClock::time_point t0{};
  using std::chrono::microseconds;
  using std::chrono::nanoseconds;
  using std::chrono::seconds;
  CHECK(MicrosecondsBetween(t0, t0) == 0.0);
  CHECK(MicrosecondsBetween(t0, t0 + microseconds(1500)) == 1500.0);
  CHECK(MicrosecondsBetween(t0, t0 + seconds(2)) == 2e6);
  CHECK(MicrosecondsBetween(t0, t0 + nanoseconds(1234567)) == 1234.567);
  CHECK(MicrosecondsBetween(t0, t0 + nanoseconds(1)) == 0.001);
  // `from` after `to`: negative.
  CHECK(MicrosecondsBetween(t0 + microseconds(250), t0) == -250.0);
  // Only the difference counts, not where the pair lies on the clock.
  const CycleClock::time_point later = t0 + seconds(86400);
  CHECK(MicrosecondsBetween(later, later + microseconds(20000)) == 20000.0);
}

TEST_CASE("UnmeasuredStability: not measured, NaN CoP and margin, no force, empty hull",
          "[control]") {
  const stability::StabilityResult& s = UnmeasuredStability();
  CHECK(s.status == MarginStatus::kNotMeasured);
  CHECK(s.cop_S.array().isNaN().all());
  CHECK(std::isnan(s.margin_m));
  CHECK(s.total_force_N == 0.0);
  CHECK(s.hull_size == 0);
  for (bool on : s.on_ground) CHECK_FALSE(on);
  for (const Vec2& v : s.hull_S) CHECK(v.array().isNaN().all());
  // One shared object, built once.
  CHECK(&UnmeasuredStability() == &s);
}

TEST_CASE("CycleRecord: a fresh record holds zeros, no accepted solve and no failures",
          "[control]") {
  const CycleRecord r;
  CHECK(r.q_warm.isZero(0.0));
  CHECK(r.q_command.isZero(0.0));
  CHECK(r.q_measured.isZero(0.0));
  CHECK(r.fsr.isZero(0.0));
  CHECK_FALSE(r.ik_ok);
  CHECK(r.ik_failures == 0);
  CHECK(r.stability.status == MarginStatus::kNotMeasured);
  CHECK(r.timing.lipm_us == 0.0);
  CHECK(r.timing.ik_us == 0.0);
  CHECK(r.timing.measure_us == 0.0);
  CHECK(r.timing.cycle_us == 0.0);
  CHECK(r.step_start_t == 0.0);
  CHECK(r.step_count == 0);
}

TEST_CASE("SolveTargets: a reachable pose is accepted, sent and becomes the last good targets",
          "[control]") {
  ik::FootToFootIk ik;
  const ControllerOptions options;
  for (Foot support : {Foot::kLeft, Foot::kRight}) {
    INFO("support " << (support == Foot::kLeft ? "left" : "right"));
    const LegAngles q_answer = SwingLifted(support);
    CycleRecord r = RecordFor(support, q_answer);
    // Start 0.05 rad off the answer, so that the solve has work to do.
    r.q_warm = q_answer + Marker(0.05);
    r.q_command = Marker(0.3);
    r.ik_failures = 2;
    LegAngles last_good = Marker(0.2);

    SolveTargets(ik, support, options, last_good, r);
    REQUIRE(r.ik.status == ik::IkStatus::kConverged);
    CHECK(r.ik.iterations > 0);
    CHECK(r.ik_ok);
    CHECK(MaxAbsDiff(r.ik.q, q_answer) < 1e-6);
    CHECK(MaxAbsDiff(r.q_command, r.ik.q) == 0.0);
    CHECK(MaxAbsDiff(last_good, r.ik.q) == 0.0);
    CHECK(r.ik_failures == 2);
    // ik_errors: FK of the solution against p_d.
    CHECK(r.ik_errors.torso_position_m < 1e-9);
    CHECK(r.ik_errors.swing_position_m < 1e-9);
    CHECK(r.ik_errors.torso_angle_rad < 1e-6);
    CHECK(r.ik_errors.swing_angle_rad < 1e-6);
    // The warm start is only read.
    CHECK(MaxAbsDiff(r.q_warm, q_answer + Marker(0.05)) == 0.0);
  }
}

TEST_CASE("SolveTargets: the solve starts from q_warm, not from last_good or q_command",
          "[control]") {
  ik::FootToFootIk ik;
  const ControllerOptions options;
  const Foot support = Foot::kLeft;
  const LegAngles q_answer = SwingLifted(support);

  // q_warm is the answer: converged before the first iteration, the answer itself is sent,
  // although last_good and q_command are far from it.
  CycleRecord at_answer = RecordFor(support, q_answer);
  at_answer.q_warm = q_answer;
  at_answer.q_command = Marker(0.3);
  LegAngles last_good = Marker(0.3);
  SolveTargets(ik, support, options, last_good, at_answer);
  CHECK(at_answer.ik.status == ik::IkStatus::kConverged);
  CHECK(at_answer.ik.iterations == 0);
  CHECK(MaxAbsDiff(at_answer.q_command, q_answer) == 0.0);

  // No iterations allowed: what comes back is the warm start (inside the joint limits) as given.
  ControllerOptions none = options;
  none.ik.levenberg_marquardt.max_iterations = 0;
  CycleRecord stopped = RecordFor(support, q_answer);
  stopped.q_warm = q_answer + Marker(0.05);
  LegAngles unused = Marker(0.3);
  SolveTargets(ik, support, none, unused, stopped);
  CHECK(stopped.ik.status == ik::IkStatus::kMaxIterations);
  CHECK(MaxAbsDiff(stopped.ik.q, stopped.q_warm) == 0.0);
}

TEST_CASE("SolveTargets: an unreachable pose keeps the last good targets and counts a failure",
          "[control]") {
  ik::FootToFootIk ik;
  const ControllerOptions options;
  for (Foot support : {Foot::kLeft, Foot::kRight}) {
    INFO("support " << (support == Foot::kLeft ? "left" : "right"));
    const LegAngles q_stand = SwingLifted(support);
    CycleRecord r = RecordFor(support, q_stand);
    // The torso 0.6 m above the support sole: the legs are 0.29 m long.
    r.desired.X_S_torso.translation().z() = 0.6;
    r.q_warm = q_stand;
    r.q_command = Marker(0.3);
    r.ik_failures = 3;
    const LegAngles previous = BentLegs(0.5, 0.9, support);
    LegAngles last_good = previous;

    SolveTargets(ik, support, options, last_good, r);
    CHECK(r.ik.status != ik::IkStatus::kConverged);
    CHECK_FALSE(r.ik_ok);
    CHECK(r.ik_errors.torso_position_m > 0.2);
    // What the solve found is not what is sent.
    CHECK(MaxAbsDiff(r.ik.q, previous) > 0.01);
    CHECK(MaxAbsDiff(r.q_command, previous) == 0.0);
    CHECK(MaxAbsDiff(last_good, previous) == 0.0);
    CHECK(r.ik_failures == 4);

    // The next reachable cycle is sent again and replaces the held targets.
    CycleRecord next = RecordFor(support, q_stand);
    next.q_warm = q_stand;
    next.ik_failures = r.ik_failures;
    SolveTargets(ik, support, options, last_good, next);
    CHECK(next.ik_ok);
    CHECK(next.ik_failures == 4);
    CHECK(MaxAbsDiff(last_good, q_stand) < 1e-12);
  }
}

TEST_CASE("SolveTargets: accepted when converged or when within options.accept", "[control]") {
  ik::FootToFootIk ik;
  const Foot support = Foot::kRight;
  const LegAngles q_answer = SwingLifted(support);

  // Tolerance 0 cannot be met: the solve does not converge, but lands on p_d within accept.
  ControllerOptions never_converges;
  never_converges.ik.levenberg_marquardt.tolerance = 0.0;
  CycleRecord within = RecordFor(support, q_answer);
  within.q_warm = q_answer + Marker(0.05);
  LegAngles last_good = Marker(0.2);
  SolveTargets(ik, support, never_converges, last_good, within);
  REQUIRE(within.ik.status != ik::IkStatus::kConverged);
  CHECK(within.ik_ok);
  CHECK(within.ik_failures == 0);
  CHECK(MaxAbsDiff(last_good, within.ik.q) == 0.0);

  // Nothing is within a negative tolerance, but a converged solve is accepted anyway.
  ControllerOptions nothing_within;
  nothing_within.accept = PoseTolerance{-1.0, -1.0, -1.0};
  CycleRecord converged = RecordFor(support, q_answer);
  converged.q_warm = q_answer + Marker(0.05);
  SolveTargets(ik, support, nothing_within, last_good, converged);
  REQUIRE(converged.ik.status == ik::IkStatus::kConverged);
  CHECK(converged.ik_ok);

  // Neither: a failure, with the same settings that accepted each one above.
  ControllerOptions neither = never_converges;
  neither.accept = nothing_within.accept;
  CycleRecord rejected = RecordFor(support, q_answer);
  rejected.q_warm = q_answer + Marker(0.05);
  const LegAngles held = last_good;
  SolveTargets(ik, support, neither, last_good, rejected);
  CHECK_FALSE(rejected.ik_ok);
  CHECK(rejected.ik_failures == 1);
  CHECK(MaxAbsDiff(rejected.q_command, held) == 0.0);
}

TEST_CASE(
    "MeasureCycle: measurement off gives FK of the measured angles, no sensors and "
    "UnmeasuredStability()",
    "[control]") {
  ControllerOptions options;
  options.measure = false;
  for (Foot support : {Foot::kLeft, Foot::kRight}) {
    INFO("support " << (support == Foot::kLeft ? "left" : "right"));
    CycleRecord r;
    r.q_measured = SwingLifted(support);
    r.q_warm = BentLegs(0.6, 1.0, support);
    r.fsr = FsrForces::Constant(5.0);
    r.sensor_positions_S.fill(Vec3::Constant(1.0));  // left over from an earlier cycle
    MeasureCycle(support, options, r);

    const kinematics::FootToFootPoses fk = kinematics::FootToFootFk(support, r.q_measured);
    CHECK(r.measured_fk.X_S_torso.matrix() == fk.X_S_torso.matrix());
    CHECK(r.measured_fk.X_S_swing.matrix() == fk.X_S_swing.matrix());
    for (const Vec3& p : r.sensor_positions_S) CHECK(p.isZero(0.0));
    const stability::StabilityResult& none = UnmeasuredStability();
    CHECK(r.stability.status == none.status);
    CHECK(r.stability.total_force_N == 0.0);
    CHECK(r.stability.hull_size == 0);
    CHECK(r.stability.cop_S.array().isNaN().all());
    CHECK(std::isnan(r.stability.margin_m));
    for (bool on : r.stability.on_ground) CHECK_FALSE(on);
  }
}

TEST_CASE(
    "MeasureCycle: the CoP is the weighted mean of the loaded sensors, the margin's sign "
    "follows the area of support",
    "[control]") {
  ControllerOptions options;
  options.angles = AngleSource::kSensor;
  for (Foot support : {Foot::kLeft, Foot::kRight}) {
    INFO("support " << (support == Foot::kLeft ? "left" : "right"));
    const int s = FsrOffset(support);
    const int w = FsrOffset(Other(support));
    CycleRecord r;
    r.q_measured = SwingLifted(support);
    r.q_warm = r.q_measured;
    // The swing sole well above z_eps: only the support foot's sensors are on the ground.
    REQUIRE(kinematics::FootToFootFk(support, r.q_measured).X_S_swing.translation().z() >
            2.0 * options.stability.z_eps);

    // Uneven load on the support foot (FL, FR, RL, RR): CoP inside its sensors' hull.
    r.fsr.setZero();
    r.fsr.segment<4>(s) << 4.0, 1.0, 2.0, 3.0;
    MeasureCycle(support, options, r);
    REQUIRE(r.stability.status == MarginStatus::kOk);
    CHECK(r.stability.hull_size == 4);
    for (int i = 0; i < kFsrPerFoot; ++i) {
      CHECK(r.stability.on_ground[static_cast<size_t>(s + i)]);
      CHECK_FALSE(r.stability.on_ground[static_cast<size_t>(w + i)]);
      // The support foot's sensors at their sole positions.
      const Vec3& p = r.sensor_positions_S[static_cast<size_t>(s + i)];
      CHECK(p.x() == kFsrPositionsInSole[static_cast<size_t>(s + i)][0]);
      CHECK(p.y() == kFsrPositionsInSole[static_cast<size_t>(s + i)][1]);
      CHECK(p.z() == 0.0);
    }
    const Vec2 mean = WeightedMean(r.sensor_positions_S, r.fsr);
    CHECK(MaxAbsDiff(r.stability.cop_S, mean) < 1e-12);
    CHECK(r.stability.total_force_N == Approx(10.0));
    CHECK(r.stability.margin_m > 0.0);

    // Only the two front sensors, equally: the CoP is on the hull's front edge, margin 0.
    r.fsr.setZero();
    r.fsr[s + 0] = 6.0;
    r.fsr[s + 1] = 6.0;
    MeasureCycle(support, options, r);
    REQUIRE(r.stability.status == MarginStatus::kOk);
    CHECK(r.stability.cop_S.x() == Approx(0.07025).epsilon(1e-12));
    CHECK(MaxAbsDiff(r.stability.cop_S, WeightedMean(r.sensor_positions_S, r.fsr)) < 1e-12);
    CHECK(std::abs(r.stability.margin_m) < 1e-12);

    // Unfiltered, the lifted foot's readings count: the CoP is pulled outside the support
    // foot's hull (the only one on the ground), margin negative.
    ControllerOptions unfiltered = options;
    unfiltered.stability.filter_off_ground = false;
    r.fsr.setZero();
    r.fsr.segment<4>(s).setConstant(1.0);
    r.fsr.segment<4>(w).setConstant(3.0);
    MeasureCycle(support, unfiltered, r);
    REQUIRE(r.stability.status == MarginStatus::kOk);
    CHECK(r.stability.hull_size == 4);
    CHECK(MaxAbsDiff(r.stability.cop_S, WeightedMean(r.sensor_positions_S, r.fsr)) < 1e-12);
    CHECK(r.stability.total_force_N == Approx(16.0));
    CHECK(r.stability.margin_m < 0.0);

    // The same readings filtered: the lifted foot's drop out, the CoP is back inside.
    MeasureCycle(support, options, r);
    REQUIRE(r.stability.status == MarginStatus::kOk);
    CHECK(r.stability.total_force_N == Approx(4.0));
    CHECK(r.stability.margin_m > 0.0);
  }
}

TEST_CASE("MeasureCycle: options.stability decides which sensors are on the ground", "[control]") {
  const Foot support = Foot::kLeft;
  CycleRecord r;
  r.q_measured = SwingLifted(support);
  r.q_warm = r.q_measured;
  r.fsr = FsrForces::Constant(1.0);
  const double lift = kinematics::FootToFootFk(support, r.q_measured).X_S_swing.translation().z();
  REQUIRE(lift > 0.01);

  ControllerOptions narrow;  // z_eps below the lift: one foot's hull
  narrow.stability.z_eps = lift / 2.0;
  MeasureCycle(support, narrow, r);
  CHECK(r.stability.hull_size == 4);
  CHECK(r.stability.total_force_N == Approx(4.0));

  ControllerOptions wide;  // z_eps above it: both feet on the ground, a larger hull
  wide.stability.z_eps = 2.0 * lift;
  MeasureCycle(support, wide, r);
  CHECK(r.stability.hull_size > 4);
  CHECK(r.stability.total_force_N == Approx(8.0));
  for (bool on : r.stability.on_ground) CHECK(on);
}

TEST_CASE(
    "MeasureCycle: the moving foot's sensors placed by FK of the angles options.angles "
    "names",
    "[control]") {
  for (Foot support : {Foot::kLeft, Foot::kRight}) {
    INFO("support " << (support == Foot::kLeft ? "left" : "right"));
    const int s = FsrOffset(support);
    const int w = FsrOffset(Other(support));
    CycleRecord r;
    r.q_warm = SwingLifted(support);             // reference angles
    r.q_measured = BentLegs(0.8, 1.0, support);  // the swing leg lags behind
    r.q_command = BentLegs(0.8, 1.6, support);   // this cycle's targets: never used here
    r.fsr.setZero();
    r.fsr.segment<4>(s).setConstant(2.0);

    ControllerOptions by_reference;
    by_reference.angles = AngleSource::kReference;
    MeasureCycle(support, by_reference, r);
    const std::array<Vec3, kFsrCount> reference_placed = r.sensor_positions_S;
    const auto from_reference =
        stability::SensorPositions(support, kinematics::FootToFootFk(support, r.q_warm).X_S_swing);
    // measured_fk is FK of the measured angles whichever source places the sensors.
    CHECK(r.measured_fk.X_S_swing.matrix() ==
          kinematics::FootToFootFk(support, r.q_measured).X_S_swing.matrix());

    ControllerOptions by_sensor;
    by_sensor.angles = AngleSource::kSensor;
    MeasureCycle(support, by_sensor, r);
    const std::array<Vec3, kFsrCount> sensor_placed = r.sensor_positions_S;
    const auto from_measured = stability::SensorPositions(
        support, kinematics::FootToFootFk(support, r.q_measured).X_S_swing);

    double swing_difference_m = 0.0;
    for (int i = 0; i < kFsrCount; ++i) {
      const auto u = static_cast<size_t>(i);
      CHECK(reference_placed[u] == from_reference[u]);
      CHECK(sensor_placed[u] == from_measured[u]);
    }
    for (int i = 0; i < kFsrPerFoot; ++i) {
      const auto su = static_cast<size_t>(s + i);
      const auto wu = static_cast<size_t>(w + i);
      // The support foot's sensors do not depend on the legs' angles.
      CHECK(reference_placed[su] == sensor_placed[su]);
      swing_difference_m =
          std::max(swing_difference_m, (reference_placed[wu] - sensor_placed[wu]).norm());
    }
    // The measured swing knee is 0.3 rad less bent: its sole a centimetre or so lower.
    CHECK(swing_difference_m > 0.005);
  }
}

}  // namespace
}  // namespace naowalk::control
