#include "naowalk/lipm/walk_plan.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "naowalk/common/error.hpp"
#include "naowalk/lipm/foot_motion.hpp"

namespace naowalk::lipm {

namespace {

const WalkParams& Validated(const WalkParams& params) {
  Validate(params);
  return params;
}

// The LIPM's natural frequency sqrt(g / zc) [1/s] (eqs. 14-16).
double Omega(const WalkParams& params) { return std::sqrt(params.g / params.zc); }

}  // namespace

WalkPlan::WalkPlan(const WalkParams& params)
    : params_(Validated(params)),
      forward_(Omega(params_), params_.ts, params_.td, params_.sx),
      sideways_(Omega(params_), params_.ts, params_.td, params_.sy + params_.y_off),
      forward_td0_(Omega(params_), params_.ts, 0.0, params_.sx),
      sideways_td0_(Omega(params_), params_.ts, 0.0, params_.sy + params_.y_off) {}

double WalkPlan::Duration() const {
  return 2.0 * params_.ts + (params_.steps - 2) * (params_.ts + params_.td);
}

int WalkPlan::SampleCount(double period) const {
  RequireInput(period > 0.0, "sampling period", "> 0 s", period);
  return static_cast<int>(std::floor(Duration() / period + 1e-9)) + 1;
}

void WalkPlan::RequireStep(int step) const {
  if (step < 0 || step >= params_.steps) {
    throw InputError("step must be in [0, " + std::to_string(params_.steps - 1) + "], got " +
                     std::to_string(step));
  }
}

double WalkPlan::StepStart(int step) const {
  RequireStep(step);
  return step == 0 ? 0.0 : params_.ts + (step - 1) * (params_.ts + params_.td);
}

double WalkPlan::StepDuration(int step) const {
  RequireStep(step);
  const bool special = step == 0 || step == params_.steps - 1;
  return special ? params_.ts : params_.ts + params_.td;
}

Foot WalkPlan::Support(int step) const {
  RequireStep(step);
  return step % 2 == 0 ? Foot::kLeft : Foot::kRight;
}

double WalkPlan::Side(int step) const { return step % 2 == 0 ? 1.0 : -1.0; }

bool WalkPlan::HasPhase(int step, Phase phase) const {
  RequireStep(step);
  const bool special = step == 0 || step == params_.steps - 1;
  return !special || phase == Phase::kSingleSupport;
}

TimeInterval WalkPlan::PhaseInterval(int step, Phase phase) const {
  if (!HasPhase(step, phase)) {
    throw InputError("phase " + std::string(Name(phase)) + " does not exist in step " +
                     std::to_string(step) + " (the first and last steps are single support)");
  }
  const double ts = params_.ts;
  const double td = params_.td;
  if (step == 0 || step == params_.steps - 1) return {0.0, ts};
  switch (phase) {
    case Phase::kDoubleSupportStart:
      return {0.0, td / 2.0};
    case Phase::kSingleSupport:
      return {td / 2.0, td / 2.0 + ts};
    case Phase::kDoubleSupportEnd:
      return {td / 2.0 + ts, ts + td};
  }
  NAOWALK_INVARIANT(false, "unknown phase");
  return {};
}

WalkSample WalkPlan::Sample(double t) const {
  RequireInput(!std::isnan(t), "t", "a number", t);
  const double ts = params_.ts;
  const double td = params_.td;
  const double tc = std::clamp(t, 0.0, Duration());
  int step = 0;
  if (tc >= ts) {
    const double normal_steps = std::floor((tc - ts) / (ts + td));
    step = std::min(params_.steps - 1, 1 + static_cast<int>(normal_steps));
  }
  const double start = step == 0 ? 0.0 : ts + (step - 1) * (ts + td);
  const bool special = step == 0 || step == params_.steps - 1;
  const double tau = std::clamp(tc - start, 0.0, special ? ts : ts + td);
  Phase phase = Phase::kSingleSupport;
  if (!special) {
    phase = tau < td / 2.0        ? Phase::kDoubleSupportStart
            : tau < td / 2.0 + ts ? Phase::kSingleSupport
                                  : Phase::kDoubleSupportEnd;
  }
  WalkSample sample = Evaluate(step, phase, tau);
  sample.t = tc;
  return sample;
}

WalkSample WalkPlan::SampleStep(int step, Phase phase, double tau) const {
  const TimeInterval interval = PhaseInterval(step, phase);
  RequireInput(!std::isnan(tau), "tau", "a number", tau);
  return Evaluate(step, phase, std::clamp(tau, interval.begin, interval.end));
}

WalkSample WalkPlan::Evaluate(int step, Phase phase, double tau) const {
  const double sx = params_.sx;
  const double sy = params_.sy;
  const double ts = params_.ts;
  const double td = params_.td;
  const double side = Side(step);

  // Torso (x, y) and swing foot (x, z) in the step's planning frame of eq. 1, y mirrored so
  // that the support foot is at +y (the paper's frame).
  AxisState torso_x, torso_y, foot_x, foot_z;
  if (step == 0) {  // first step, §2.4: x_i(t) = x_t((t + ts) / 2), eqs. 39-42, 47
    const AxisState x = forward_td0_.At(Phase::kSingleSupport, (tau + ts) / 2.0);
    torso_x = {x.p, x.v / 2.0};
    torso_y = sideways_td0_.At(Phase::kSingleSupport, tau);
    foot_x = SwingForward(sx, 3.0 * sx, ts, tau);
    foot_z = SwingHeight(params_.zm, ts, tau);
  } else if (step == params_.steps - 1) {  // last step, §2.4: x_l(t) = x_t(t / 2), eqs. 43-46, 48
    const AxisState x = forward_td0_.At(Phase::kSingleSupport, tau / 2.0);
    torso_x = {x.p, x.v / 2.0};
    torso_y = sideways_td0_.At(Phase::kSingleSupport, tau);
    foot_x = SwingForward(-sx, sx, ts, tau);
    foot_z = SwingHeight(params_.zm, ts, tau);
  } else {  // normal step, eqs. 1-38
    switch (phase) {
      case Phase::kDoubleSupportStart:
        torso_x = forward_.At(phase, tau);
        torso_y = sideways_.At(phase, tau);
        foot_x = {-sx, 0.0};  // eq. 27
        foot_z = {0.0, 0.0};  // eq. 29
        break;
      case Phase::kSingleSupport:
        torso_x = forward_.At(phase, tau - td / 2.0);
        torso_y = sideways_.At(phase, tau - td / 2.0);
        foot_x = SwingForward(-sx, 3.0 * sx, ts, tau - td / 2.0);  // eq. 36
        foot_z = SwingHeight(params_.zm, ts, tau - td / 2.0);      // eq. 38
        break;
      case Phase::kDoubleSupportEnd:
        torso_x = forward_.At(phase, tau - td / 2.0 - ts);
        torso_y = sideways_.At(phase, tau - td / 2.0 - ts);
        foot_x = {3.0 * sx, 0.0};  // eq. 28
        foot_z = {0.0, 0.0};       // eq. 30
        break;
    }
  }

  // Planning frame -> W: step j's planning frame starts at x = (2 j - 1) s_x (the first step's
  // frame has the torso at +s_x, eq. 39). Its support sole is at (s_x, side s_y).
  const double offset_x = (2 * step - 1) * sx;
  WalkSample sample;
  sample.t = (step == 0 ? 0.0 : ts + (step - 1) * (ts + td)) + tau;
  sample.step = step;
  sample.phase = phase;
  sample.support = step % 2 == 0 ? Foot::kLeft : Foot::kRight;
  sample.p_W_torso = Vec3(offset_x + torso_x.p, side * torso_y.p, params_.zc);  // eq. 11
  sample.v_W_torso = Vec3(torso_x.v, side * torso_y.v, 0.0);
  sample.p_W_swing = Vec3(offset_x + foot_x.p, -side * sy, foot_z.p);  // eq. 37
  sample.v_W_swing = Vec3(foot_x.v, 0.0, foot_z.v);
  sample.p_W_support = Vec3(offset_x + sx, side * sy, 0.0);
  // Eqs. 76-79: delta_x = -s_x for every step (see walk_plan.hpp), delta_y = -side s_y.
  sample.p_S_torso = sample.p_W_torso - sample.p_W_support;
  sample.p_S_swing = sample.p_W_swing - sample.p_W_support;
  return sample;
}

std::vector<Footstep> WalkPlan::Footsteps() const {
  const double sx = params_.sx;
  const double sy = params_.sy;
  std::vector<Footstep> steps;
  steps.reserve(static_cast<std::size_t>(params_.steps) + 2);
  steps.push_back({Foot::kLeft, Vec3(0.0, sy, 0.0), 0.0});
  steps.push_back({Foot::kRight, Vec3(0.0, -sy, 0.0), 0.0});
  for (int step = 0; step < params_.steps; ++step) {
    const bool last = step == params_.steps - 1;
    const TimeInterval swing = PhaseInterval(step, Phase::kSingleSupport);
    const double offset_x = (2 * step - 1) * sx;
    const double land_x = offset_x + (last ? sx : 3.0 * sx);  // eqs. 28, 42, 46
    steps.push_back(
        {Other(Support(step)), Vec3(land_x, -Side(step) * sy, 0.0), StepStart(step) + swing.end});
  }
  return steps;
}

}  // namespace naowalk::lipm
