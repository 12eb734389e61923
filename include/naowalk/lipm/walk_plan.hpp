#pragma once
// The whole walk: the LIPM steps of paper §2 chained into one trajectory from pose B to pose B,
// given in the world frame and in the current support-sole frame (§3.2.3, eqs. 76-79).
//
// Steps. Step j = 0 .. steps-1. Step 0 is the first step of §2.4 (pose B -> C, eqs. 39-42, 47),
// step steps-1 the last (pose A -> B, eqs. 43-46, 48), the others normal steps (pose A -> C,
// eqs. 1-38). The left foot supports step 0 (the paper's frame puts the support foot at +s_y,
// on the left), so the right foot swings first; the support foot alternates. The support
// changes at step boundaries, the middle of the double-support phase (§2.2).
//
// Choices where the paper is ambiguous:
//  - First and last steps: "executed with no double-support phase, that is, td = 0" (§2.4) is
//    taken for the whole step: they last ts, the foot swings over all of it (eqs. 47-48), the
//    sideways torso motion is the normal y_t with td = 0 (the only reading in which x, y and the
//    foot share one duration), and forward x_i(t) = x_t((t + ts) / 2), x_l(t) = x_t(t / 2) with
//    x_t the td = 0 forward motion.
//  - "Total time per step" (§4.4) is ts + td, the length of a normal step (11.25 s = 7.5 + 3.75
//    at td / ts = 0.5); the first and last steps take ts. Duration() = 2 ts + (steps-2)(ts + td).
//  - y_off is used only through s'_y = s_y + y_off when planning the torso (§2.4): the torso
//    still starts and ends every step midway between the feet (eq. 7). The translation
//    y'_t = y_t + y_off is not applied: it makes the torso jump 2 y_off at every support change
//    (32 mm at the defaults), whereas this reading keeps position and velocity continuous.
//  - Support frame (eq. 76): delta_x = -s_x for every step, initial steps included. Eqs. 39-41
//    place the torso's start and the support foot both at x = s_x in the first step's planning
//    frame, so eq. 76's delta_x = 0 would put the support sole s_x ahead of where it is.
//
// Continuity (world frame). Positions of the torso and of each foot are continuous everywhere;
// feet rest at every lift-off and touch-down. Torso velocity is continuous within steps and
// between normal steps, but the §2.4 steps break it (all follow from eqs. 24-25 with and without
// td; 'side' = +1 when the left foot supports, h = omega ts / 2):
//  - t = 0, from rest: v = (s_x omega / (2 sinh h), s'_y omega tanh h).
//  - first -> second step: v_x from alpha_x(td = 0) / 2 to alpha_x(td); v_y from
//    -side alpha_y(td = 0) to -side alpha_y(td) (equal only when td = 0). The last step mirrors it.
//  - t = Duration(), to rest: from (s_x omega / (2 sinh h), -side s'_y omega tanh h).

#include <vector>

#include "naowalk/common/types.hpp"
#include "naowalk/lipm/footstep.hpp"
#include "naowalk/lipm/phase.hpp"
#include "naowalk/lipm/torso_motion.hpp"
#include "naowalk/lipm/walk_params.hpp"

namespace naowalk::lipm {

// The trajectory at one instant. Frames: W has its origin at the ground projection of the
// torso at t = 0 (z = 0 on the ground, x forward, y left); S is the current support sole's
// frame (origin at the sole on the ground, axes parallel to W; p_S = p_W - p_W_support, eqs.
// 76-79). The support sole does not move during a step, so velocities are the same in W and S.
// Feet are sole positions (z = 0 when on the ground); the torso is at height zc.
struct WalkSample {
  double t = 0.0;                       // s, walk time
  int step = 0;                         // 0-based step index
  Phase phase = Phase::kSingleSupport;  // phase within the step
  Foot support = Foot::kLeft;           // the foot on the ground for the whole step
  Vec3 p_W_torso = Vec3::Zero();        // m
  Vec3 v_W_torso = Vec3::Zero();        // m/s
  Vec3 p_W_swing = Vec3::Zero();        // m, the other foot (resting in double support)
  Vec3 v_W_swing = Vec3::Zero();        // m/s
  Vec3 p_W_support = Vec3::Zero();      // m, the support sole
  Vec3 p_S_torso = Vec3::Zero();        // m, eq. 81's torso position
  Vec3 p_S_swing = Vec3::Zero();        // m, eq. 81's foot position
};

// A time interval [begin, end] [s].
struct TimeInterval {
  double begin = 0.0;
  double end = 0.0;
};

// The planned walk. Immutable after construction; Sample() does not allocate.
class WalkPlan {
 public:
  // Validates params (throws naowalk::InputError, see Validate) and precomputes the steps.
  explicit WalkPlan(const WalkParams& params);

  // The parameters the plan was built from.
  const WalkParams& Params() const { return params_; }
  // Length of the whole walk [s]: 2 ts + (steps - 2)(ts + td).
  double Duration() const;
  // Number of samples at t = 0, period, 2 period, ... up to Duration() (a sample that lands on
  // Duration() within 1e-9 periods counts): the controller cycles of a walk. period > 0 [s].
  int SampleCount(double period) const;
  // Number of steps (= Params().steps).
  int StepCount() const { return params_.steps; }
  // Walk time at which `step` starts [s]. Throws InputError unless 0 <= step < StepCount().
  double StepStart(int step) const;
  // Length of `step` [s]: ts for the first and last step, ts + td otherwise.
  double StepDuration(int step) const;
  // The support foot of `step` (left for even steps).
  Foot Support(int step) const;
  // Whether `step` has `phase` (first and last steps have single support only; a normal step
  // with td = 0 still has its two empty double-support parts).
  bool HasPhase(int step, Phase phase) const;
  // Step-local time interval of `phase` in `step` [s]. Throws InputError unless HasPhase.
  TimeInterval PhaseInterval(int step, Phase phase) const;

  // The trajectory at walk time t [s], clamped to [0, Duration()]. A step boundary belongs to
  // the later step, a phase boundary to the later phase, t = Duration() to the last step.
  WalkSample Sample(double t) const;
  // The formula of `phase` of `step` at step-local time tau [s] (clamped to PhaseInterval), so
  // both sides of a boundary can be evaluated exactly. Throws InputError unless HasPhase.
  WalkSample SampleStep(int step, Phase phase, double tau) const;

  // Every sole placement in order of landing: the two soles of the start pose (t_land = 0,
  // left first), then the swing foot of each step at its touch-down.
  std::vector<Footstep> Footsteps() const;

 private:
  WalkSample Evaluate(int step, Phase phase, double tau) const;
  double Side(int step) const;  // +1 when the left foot supports `step`, else -1
  void RequireStep(int step) const;

  WalkParams params_;
  TorsoForward forward_;        // normal steps
  TorsoSideways sideways_;      // normal steps
  TorsoForward forward_td0_;    // x_t with td = 0, time-scaled for the first and last steps
  TorsoSideways sideways_td0_;  // y_t with td = 0 for the first and last steps
};

}  // namespace naowalk::lipm
