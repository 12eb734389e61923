#include "naowalk/control/walk_controller.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "naowalk/control/plan_check.hpp"
#include "naowalk/control/pose_targets.hpp"
#include "naowalk/kinematics/nao_legs.hpp"
#include "naowalk/sim/nao_sim.hpp"
#include "test_support.hpp"

// The controller driving the real simulated NAO (no fakes): the robot is placed in the plan's
// start pose (CheckPlan's q_start) and every cycle is followed by 20 ms of physics.

namespace naowalk::control {
namespace {

using testing::MaxAbsDiff;

constexpr double kHoldS = 0.5;  // the start pose held before the walk, as `naowalk walk` does

// The plan's step at walk time t: the last step started at or before t (a boundary belongs to
// the later step).
int StepAt(const lipm::WalkPlan& plan, double t) {
  int step = 0;
  for (int j = 1; j < plan.StepCount(); ++j) {
    if (plan.StepStart(j) <= t) step = j;
  }
  return step;
}

// What the robot showed before a cycle, and what the cycle computed.
struct CycleLog {
  LegAngles q_reference_before = LegAngles::Zero();
  LegAngles q_measured_before = LegAngles::Zero();
  FsrForces fsr_before = FsrForces::Zero();
  CycleRecord record;
};

// Places a fresh NaoSim in q_start, holds it, then runs `cycles` controller cycles of `plan`.
std::vector<CycleLog> RunOnSim(const lipm::WalkPlan& plan, const ControllerOptions& options,
                               const LegAngles& q_start, int cycles, bool* fell = nullptr) {
  sim::NaoSim robot(sim::SimOptions{});
  robot.PlaceStanding(q_start);
  robot.Advance(kHoldS);
  WalkController controller(plan, options, q_start);
  std::vector<CycleLog> log(static_cast<size_t>(cycles));
  for (int k = 0; k < cycles; ++k) {
    CycleLog& entry = log[static_cast<size_t>(k)];
    entry.q_reference_before = robot.ReferenceLegAngles();
    entry.q_measured_before = robot.MeasuredLegAngles();
    entry.fsr_before = robot.ReadFsrs();
    entry.record = controller.Cycle(robot, k * options.cycle_s);
    robot.Advance(options.cycle_s);
  }
  if (fell != nullptr) *fell = robot.HasFallen();
  return log;
}

// Equal, or both NaN (no CoP while the robot is in the air).
bool SameNumber(double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); }

int CyclesOf(const lipm::WalkPlan& plan, const ControllerOptions& options) {
  return static_cast<int>(std::floor(plan.Duration() / options.cycle_s + 1e-9)) + 1;
}

lipm::WalkParams ShortWalk() {
  lipm::WalkParams params;
  params.steps = 3;
  return params;
}

TEST_CASE("WalkController on NaoSim: warm start, commands, support chain and FK of a 3-step walk",
          "[control]") {
  const lipm::WalkPlan plan(ShortWalk());
  const ControllerOptions options;
  const PlanCheck check = CheckPlan(plan, options);
  REQUIRE(check.reachable);
  bool fell = true;
  const std::vector<CycleLog> log =
      RunOnSim(plan, options, check.q_start, CyclesOf(plan, options), &fell);
  CHECK_FALSE(fell);

  std::vector<int> switch_cycles;
  for (size_t k = 0; k < log.size(); ++k) {
    const CycleLog& entry = log[k];
    const CycleRecord& r = entry.record;
    const double t = static_cast<double>(k) * options.cycle_s;
    INFO("cycle " << k << ", t = " << t << " s");

    // §3.1: the IK guess is the robot's reference angles as read at the start of the cycle.
    REQUIRE(MaxAbsDiff(r.q_warm, entry.q_reference_before) == 0.0);
    REQUIRE(MaxAbsDiff(r.q_measured, entry.q_measured_before) == 0.0);

    // The trajectory sample and p_d of this cycle's time, in the plan's support frame.
    REQUIRE(r.sample.t == t);
    const int step = StepAt(plan, t);
    REQUIRE(r.sample.step == step);
    REQUIRE(r.sample.support == plan.Support(step));
    const kinematics::FootToFootPoses desired = DesiredPoses(plan.Sample(t));
    REQUIRE(r.desired.X_S_torso.matrix() == desired.X_S_torso.matrix());
    REQUIRE(r.desired.X_S_swing.matrix() == desired.X_S_swing.matrix());

    // The default plan is reachable, so every solve is sent as it is.
    REQUIRE(r.ik_ok);
    REQUIRE(r.ik_failures == 0);
    REQUIRE(MaxAbsDiff(r.q_command, r.ik.q) == 0.0);
    REQUIRE(r.q_command[kHipYawPitch] == r.q_command[kJointsPerLeg + kHipYawPitch]);
    const PoseErrors errors =
        ComputePoseErrors(r.desired, kinematics::FootToFootFk(r.sample.support, r.q_command));
    INFO("torso " << errors.torso_position_m << " m, " << errors.torso_angle_rad << " rad; swing "
                  << errors.swing_position_m << " m, " << errors.swing_angle_rad << " rad");
    REQUIRE(Within(errors, options.accept));

    if (k > 0 && r.sample.support != log[k - 1].record.sample.support) {
      switch_cycles.push_back(static_cast<int>(k));
      // The solve used the new support's chain: through the old one the same angles put the
      // feet the other way round.
      const PoseErrors through_old = ComputePoseErrors(
          r.desired, kinematics::FootToFootFk(Other(r.sample.support), r.q_command));
      CHECK_FALSE(Within(through_old, options.accept));
    }
  }

  // The chain switches once per step boundary, at the first cycle at or after it.
  REQUIRE(switch_cycles.size() == static_cast<size_t>(plan.StepCount() - 1));
  for (int j = 1; j < plan.StepCount(); ++j) {
    const int k = switch_cycles[static_cast<size_t>(j - 1)];
    INFO("step " << j << " starts at " << plan.StepStart(j) << " s, switch at cycle " << k);
    CHECK(k * options.cycle_s >= plan.StepStart(j) - 1e-12);
    CHECK((k - 1) * options.cycle_s < plan.StepStart(j) - 1e-12);
    CHECK(log[static_cast<size_t>(k)].record.sample.support == plan.Support(j));
  }
}

TEST_CASE("WalkController on NaoSim: sensors placed by the chosen angles, measurement off",
          "[control]") {
  const lipm::WalkPlan plan(ShortWalk());
  ControllerOptions reference;
  reference.angles = AngleSource::kReference;
  ControllerOptions sensor = reference;
  sensor.angles = AngleSource::kSensor;
  ControllerOptions off = reference;
  off.measure = false;
  const PlanCheck check = CheckPlan(plan, reference);
  REQUIRE(check.reachable);
  // Into the first step's single support, where the swing foot is lifted and tracks with lag.
  const int cycles = 100;
  const std::vector<CycleLog> by_reference = RunOnSim(plan, reference, check.q_start, cycles);
  const std::vector<CycleLog> by_sensor = RunOnSim(plan, sensor, check.q_start, cycles);
  const std::vector<CycleLog> unmeasured = RunOnSim(plan, off, check.q_start, cycles);

  double reference_vs_measured_m = 0.0;  // largest sensor-position difference of the two sources
  for (int k = 0; k < cycles; ++k) {
    INFO("cycle " << k);
    const CycleRecord& ref = by_reference[static_cast<size_t>(k)].record;
    const CycleRecord& sen = by_sensor[static_cast<size_t>(k)].record;
    const CycleRecord& none = unmeasured[static_cast<size_t>(k)].record;
    const Foot support = ref.sample.support;

    // kReference: the moving foot's sensors placed by FK of the reference (warm-start) angles.
    REQUIRE(ref.stability.status != naowalk::stability::MarginStatus::kNotMeasured);
    const auto from_reference = stability::SensorPositions(
        support, kinematics::FootToFootFk(support, ref.q_warm).X_S_swing);
    for (int i = 0; i < kFsrCount; ++i) {
      const auto u = static_cast<size_t>(i);
      REQUIRE(ref.sensor_positions_S[u] == from_reference[u]);
    }
    REQUIRE(MaxAbsDiff(ref.fsr, by_reference[static_cast<size_t>(k)].fsr_before) == 0.0);
    const stability::StabilityResult expected =
        stability::Measure(ref.sensor_positions_S, ref.fsr, reference.stability);
    REQUIRE(ref.stability.status == expected.status);
    REQUIRE(SameNumber(ref.stability.margin_m, expected.margin_m));
    REQUIRE(SameNumber(ref.stability.cop_S.x(), expected.cop_S.x()));
    REQUIRE(SameNumber(ref.stability.cop_S.y(), expected.cop_S.y()));

    // kSensor: by FK of the measured angles.
    REQUIRE(sen.stability.status != naowalk::stability::MarginStatus::kNotMeasured);
    const auto from_measured = stability::SensorPositions(
        support, kinematics::FootToFootFk(support, sen.q_measured).X_S_swing);
    const auto from_reference_here = stability::SensorPositions(
        support, kinematics::FootToFootFk(support, sen.q_warm).X_S_swing);
    for (int i = 0; i < kFsrCount; ++i) {
      const auto u = static_cast<size_t>(i);
      REQUIRE(sen.sensor_positions_S[u] == from_measured[u]);
      reference_vs_measured_m = std::max(
          reference_vs_measured_m, (sen.sensor_positions_S[u] - from_reference_here[u]).norm());
    }

    // measure = false: no FSR read, no area of support, no CoP and no margin (NaN), status
    // kNotMeasured.
    REQUIRE(none.stability.status == naowalk::stability::MarginStatus::kNotMeasured);
    REQUIRE(none.fsr.isZero(0.0));
    REQUIRE(none.stability.hull_size == 0);
    REQUIRE(none.stability.total_force_N == 0.0);
    REQUIRE(none.stability.cop_S.array().isNaN().all());
    REQUIRE(std::isnan(none.stability.margin_m));
    for (const auto& p : none.sensor_positions_S) REQUIRE(p.isZero(0.0));

    // The measurement does not feed back: the same robot gets the same commands.
    REQUIRE(MaxAbsDiff(sen.q_command, ref.q_command) == 0.0);
    REQUIRE(MaxAbsDiff(none.q_command, ref.q_command) == 0.0);
  }
  // The two sources differ while the joints lag their targets (by more than 0.1 mm somewhere).
  INFO("largest sensor displacement, reference vs measured angles: " << reference_vs_measured_m);
  CHECK(reference_vs_measured_m > 1e-4);
}

TEST_CASE("WalkController on NaoSim: an IK failure keeps the last good targets and counts",
          "[control]") {
  // Torso 3 cm higher than the default: reachable in the start pose, not once the torso sways
  // over the support foot. CheckPlan would stop this walk; the controller runs it anyway.
  lipm::WalkParams params = ShortWalk();
  params.zc = 0.33;
  const lipm::WalkPlan plan(params);
  const ControllerOptions options;
  const PlanCheck check = CheckPlan(plan, options);
  REQUIRE_FALSE(check.reachable);
  REQUIRE(check.first_unreachable_t > 0.0);
  const int cycles = static_cast<int>(std::ceil(check.first_unreachable_t / options.cycle_s)) + 20;
  const std::vector<CycleLog> log = RunOnSim(plan, options, check.q_start, cycles);

  LegAngles last_good = check.q_start;
  int failures = 0, successes_before_first_failure = 0;
  LegAngles held_at_first_failure = LegAngles::Zero();
  for (int k = 0; k < cycles; ++k) {
    INFO("cycle " << k);
    const CycleRecord& r = log[static_cast<size_t>(k)].record;
    const bool within = Within(r.ik_errors, options.accept);
    REQUIRE(r.ik_ok == (r.ik.status == ik::IkStatus::kConverged || within));
    if (r.ik_ok) {
      REQUIRE(MaxAbsDiff(r.q_command, r.ik.q) == 0.0);
      last_good = r.ik.q;
      if (failures == 0) ++successes_before_first_failure;
    } else {
      if (failures == 0) held_at_first_failure = r.q_command;
      ++failures;
      REQUIRE(MaxAbsDiff(r.q_command, last_good) == 0.0);
      REQUIRE_FALSE(within);
    }
    REQUIRE(r.ik_failures == failures);
  }
  REQUIRE(failures > 0);
  // What is held is a solve of this walk, not the start pose.
  REQUIRE(successes_before_first_failure > 0);
  CHECK(MaxAbsDiff(held_at_first_failure, check.q_start) > 0.0);
}

TEST_CASE("WalkController on NaoSim: cycle timings, and zeros when timing is off", "[control]") {
  const lipm::WalkPlan plan(ShortWalk());
  ControllerOptions timed;
  ControllerOptions untimed;
  untimed.time_cycles = false;
  const PlanCheck check = CheckPlan(plan, timed);
  REQUIRE(check.reachable);
  const int cycles = 10;
  const std::vector<CycleLog> with = RunOnSim(plan, timed, check.q_start, cycles);
  const std::vector<CycleLog> without = RunOnSim(plan, untimed, check.q_start, cycles);
  for (int k = 0; k < cycles; ++k) {
    INFO("cycle " << k);
    const CycleTiming& on = with[static_cast<size_t>(k)].record.timing;
    CHECK(on.lipm_us > 0.0);
    CHECK(on.ik_us > 0.0);
    CHECK(on.measure_us > 0.0);
    CHECK(on.lipm_us + on.ik_us + on.measure_us <= on.cycle_us * (1.0 + 1e-12));
    const CycleTiming& off = without[static_cast<size_t>(k)].record.timing;
    CHECK(off.lipm_us == 0.0);
    CHECK(off.ik_us == 0.0);
    CHECK(off.measure_us == 0.0);
    CHECK(off.cycle_us == 0.0);
    // Timing changes nothing else.
    CHECK(MaxAbsDiff(with[static_cast<size_t>(k)].record.q_command,
                     without[static_cast<size_t>(k)].record.q_command) == 0.0);
  }
}

}  // namespace
}  // namespace naowalk::control
