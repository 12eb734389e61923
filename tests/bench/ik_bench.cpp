// Benchmark of the kinematics and ik modules (not a ctest test): forward kinematics, Jacobian and
// warm-started Levenberg-Marquardt along the default LIPM walk at 50 Hz, and the single-leg
// torso -> sole problem against Orocos KDL's ChainIkSolverPos_LMA and ChainIkSolverPos_NR_JL on
// the same DH chain, targets, seeds and tolerance (1e-10 on each solver's own error measure).
// Prints medians; numbers depend on the machine. KDL's rotation difference (KDL::diff) reads
// rotations below about 1e-7 rad as zero, so its solvers stop short of 1e-8 rad: success is also
// printed at a looser 1e-6 rad.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolverpos_lma.hpp>
#include <kdl/chainiksolverpos_nr_jl.hpp>
#include <kdl/chainiksolvervel_pinv.hpp>
#include <memory>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "naowalk/common/nao_layout.hpp"
#include "naowalk/ik/foot_to_foot_ik.hpp"
#include "naowalk/ik/leg_ik.hpp"
#include "naowalk/kinematics/forward_kinematics.hpp"
#include "naowalk/kinematics/jacobian.hpp"
#include "naowalk/kinematics/nao_legs.hpp"
#include "naowalk/lipm/walk_params.hpp"
#include "naowalk/lipm/walk_plan.hpp"

namespace nk = naowalk::kinematics;
namespace ni = naowalk::ik;
using naowalk::Foot;
using naowalk::Iso3;
using naowalk::LegAngles;
using naowalk::Vec3;

namespace {

using Clock = std::chrono::steady_clock;

double Median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  return values[values.size() / 2];
}

double Percentile(std::vector<double> values, double fraction) {
  std::sort(values.begin(), values.end());
  return values[static_cast<std::size_t>(fraction * static_cast<double>(values.size() - 1))];
}

// Median over `batches` of the mean ns per call of f(i) in a batch of `per_batch` calls.
double MedianNsPerCall(const std::function<void(int)>& f, int batches, int per_batch) {
  std::vector<double> per_call;
  for (int b = 0; b < batches; ++b) {
    const auto start = Clock::now();
    for (int i = 0; i < per_batch; ++i) {
      f(b * per_batch + i);
    }
    per_call.push_back(std::chrono::duration<double, std::nano>(Clock::now() - start).count() /
                       per_batch);
  }
  return Median(per_call);
}

double RotationAngle(const naowalk::Mat3& a, const naowalk::Mat3& b) {
  const naowalk::Quat r(a.transpose() * b);
  return 2.0 * std::atan2(r.vec().norm(), std::abs(r.w()));
}

// Within 1e-8 m and rotation_tolerance rad of the target.
bool Reached(const Iso3& X, const Iso3& target, double rotation_tolerance) {
  return (X.translation() - target.translation()).norm() < 1e-8 &&
         RotationAngle(X.linear(), target.linear()) < rotation_tolerance;
}

// One 50 Hz sample of a walk-like motion: upright torso, level feet.
struct WalkSample {
  Iso3 X_W_torso;  // world poses, for the single-leg targets
  Iso3 X_W_left;
  Iso3 X_W_right;
};

Iso3 At(double x, double y, double z) { return Iso3(Eigen::Translation3d(x, y, z)); }

// 8 steps of 1 s (50 samples each), step length 0.04 m, torso 0.30 m above the soles swaying
// 0.03 m towards the support foot, swing foot lifted 0.02 m; starts with the right foot
// supporting. Unlike the default LIPM walk, every pose is reachable inside the joint limits.
std::vector<WalkSample> WalkLikeTrajectory() {
  constexpr double kPi = std::numbers::pi;
  constexpr double kStep = 0.04;
  std::vector<WalkSample> samples;
  double x_left = 0.0;
  double x_right = 0.0;
  for (int step = 0; step < 8; ++step) {
    const Foot support = step % 2 == 0 ? Foot::kRight : Foot::kLeft;
    double& x_swing = support == Foot::kRight ? x_left : x_right;
    const double x_support = support == Foot::kRight ? x_right : x_left;
    const double y_support = support == Foot::kRight ? -0.05 : 0.05;
    const double x_swing_start = x_swing;
    const double x_swing_end = x_support + kStep;
    const double x_torso_start = 0.5 * (x_swing_start + x_support);
    const double x_torso_end = 0.5 * (x_swing_end + x_support);
    for (int n = 0; n < 50; ++n) {
      const double s = n / 50.0;
      const double blend = 0.5 - 0.5 * std::cos(kPi * s);
      x_swing = x_swing_start + blend * (x_swing_end - x_swing_start);
      const double z_swing = 0.02 * std::sin(kPi * s);
      WalkSample sample;
      sample.X_W_torso = At(x_torso_start + s * (x_torso_end - x_torso_start),
                            0.6 * y_support * std::sin(kPi * s), 0.30);
      sample.X_W_left = At(x_left, 0.05, support == Foot::kLeft ? 0.0 : z_swing);
      sample.X_W_right = At(x_right, -0.05, support == Foot::kRight ? 0.0 : z_swing);
      samples.push_back(sample);
    }
    x_swing = x_swing_end;
  }
  return samples;
}

KDL::Frame ToKdl(const Iso3& X) {
  const auto& R = X.linear();
  return KDL::Frame(KDL::Rotation(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0),
                                  R(2, 1), R(2, 2)),
                    KDL::Vector(X.translation().x(), X.translation().y(), X.translation().z()));
}

Iso3 FromKdl(const KDL::Frame& F) {
  Iso3 X = Iso3::Identity();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      X.linear()(i, j) = F.M(i, j);
    }
    X.translation()(i) = F.p(i);
  }
  return X;
}

// The same DH leg as KDL segments (joint first, then the segment's fixed tip frame). KDL 1.5
// ignores a Joint's offset in pose(), so RotZ(theta_offset_i) goes into the previous tip:
// fixed base RotX(alpha_1) TransX(a_1) RotZ(offset_1); joint i = RotZ(q_i) with tip
// TransZ(d_i) RotX(alpha_(i+1)) TransX(a_(i+1)) RotZ(offset_(i+1)), the last tip TransZ(d_6) End.
KDL::Chain KdlLegChain(Foot foot) {
  const nk::DhChain dh = nk::LegDhChain(foot);
  const auto link = [](const nk::DhParameters& joint) {
    return Iso3(Eigen::AngleAxisd(joint.alpha, Vec3::UnitX()) *
                Eigen::Translation3d(joint.a, 0.0, 0.0) *
                Eigen::AngleAxisd(joint.theta_offset, Vec3::UnitZ()));
  };
  KDL::Chain chain;
  chain.addSegment(
      KDL::Segment(KDL::Joint(KDL::Joint::Fixed), ToKdl(dh.base * link(dh.joints[0]))));
  for (std::size_t i = 0; i < dh.joints.size(); ++i) {
    Iso3 tip = At(0.0, 0.0, dh.joints[i].d);
    tip = i + 1 < dh.joints.size() ? tip * link(dh.joints[i + 1]) : tip * dh.end;
    chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::RotZ), ToKdl(tip)));
  }
  return chain;
}

KDL::JntArray ToKdl(const nk::LegVector& q) {
  KDL::JntArray out(6);
  out.data = q;
  return out;
}

// Per-solve times (us) and successes of one single-leg solver over a list of problems.
struct SolverRun {
  std::string name;
  std::vector<double> micros;
  int successes = 0;        // within 1e-8 m and 1e-8 rad
  int loose_successes = 0;  // within 1e-8 m and 1e-6 rad
};

using LegSolver = std::function<nk::LegVector(Foot, const Iso3&, const nk::LegVector&)>;

void RunLegProblems(SolverRun& run, const LegSolver& solve, const std::vector<Foot>& feet,
                    const std::vector<Iso3>& targets, const std::vector<nk::LegVector>& seeds,
                    bool warm) {
  nk::LegVector previous[2] = {seeds[0], seeds[0]};
  for (std::size_t n = 0; n < targets.size(); ++n) {
    const auto f = static_cast<std::size_t>(feet[n]);
    const nk::LegVector seed = warm ? previous[f] : seeds[n];
    const auto start = Clock::now();
    const nk::LegVector q = solve(feet[n], targets[n], seed);
    run.micros.push_back(std::chrono::duration<double, std::micro>(Clock::now() - start).count());
    const Iso3 X = nk::LegSolePose(feet[n], q);
    run.successes += Reached(X, targets[n], 1e-8) ? 1 : 0;
    run.loose_successes += Reached(X, targets[n], 1e-6) ? 1 : 0;
    previous[f] = q;
  }
}

void PrintRuns(const char* title, const std::vector<SolverRun>& runs, std::size_t count) {
  std::printf(
      "%s (%zu solves each; success = FK within 1e-8 m and 1e-8 rad, loose = 1e-8 m and 1e-6 "
      "rad):\n",
      title, count);
  const double ours = Median(runs[0].micros);
  for (const SolverRun& run : runs) {
    const double median = Median(run.micros);
    std::printf(
        "  %-26s median %8.2f us  p90 %8.2f us  success %6.2f %%  loose %6.2f %%  "
        "time / ours-LM %6.2f\n",
        run.name.c_str(), median, Percentile(run.micros, 0.9),
        100.0 * run.successes / static_cast<double>(count),
        100.0 * run.loose_successes / static_cast<double>(count), median / ours);
  }
}

}  // namespace

int main() {
  std::printf("naowalk ik_bench (medians; shared 2-core machine, numbers are noisy)\n");
  std::mt19937_64 rng(20261213);
  const nk::JointLimits& limits = nk::LegJointLimits();

  // --- Forward kinematics and Jacobians.
  {
    const nk::Chain& chain = nk::FootToFootChain(Foot::kLeft);
    nk::ChainData data;
    nk::FootToFootVector x = nk::FootToFootVector::Constant(0.2);
    volatile double sink = 0.0;
    const double fk = MedianNsPerCall(
        [&](int i) {
          x(0) = 1e-7 * (i % 1000);
          nk::ForwardKinematics(chain, x, data);
          sink = data.X_base_joint[15](0, 3);
        },
        200, 1000);
    Eigen::Matrix<double, 14, 11> J;
    const naowalk::Vec4 r(0.0, 0.0, 0.0, 1.0);
    const double jacobian = MedianNsPerCall(
        [&](int) {
          nk::PoseJacobian(chain, data, 0, r, J.topRows<7>());
          nk::PoseJacobian(chain, data, 1, r, J.bottomRows<7>());
          sink = J(3, 3);
        },
        200, 1000);
    nk::LegVector q_leg = nk::LegVector::Constant(0.2);
    const double leg_fk = MedianNsPerCall(
        [&](int i) {
          q_leg(0) = 1e-7 * (i % 1000);
          sink = nk::LegSolePose(Foot::kRight, q_leg)(0, 3);
        },
        200, 1000);
    static_cast<void>(sink);
    std::printf("FK foot-to-foot chain (16 joints, both end effectors): %.0f ns\n", fk);
    std::printf("Pose Jacobian foot-to-foot (14 x 11, eqs. 57/61):      %.0f ns\n", jacobian);
    std::printf("FK single leg (LegSolePose):                           %.0f ns\n", leg_fk);
  }

  // --- Warm-started foot-to-foot solves along the default LIPM walk (50 Hz, eq. 81 targets,
  // upright torso and level feet), with the paper's LM (no joint limits), LM with limits and NR.
  LegAngles q_start = LegAngles::Zero();  // bent knees
  for (const int offset : {0, 6}) {
    q_start(offset + naowalk::kHipPitch) = -0.4;
    q_start(offset + naowalk::kKneePitch) = 0.8;
    q_start(offset + naowalk::kAnklePitch) = -0.4;
  }
  {
    const naowalk::lipm::WalkPlan plan{naowalk::lipm::WalkParams{}};
    const int samples = static_cast<int>(std::floor(plan.Duration() / 0.02)) + 1;
    struct Variant {
      const char* name;
      ni::IkMethod method;
      bool limits;
    };
    const Variant variants[] = {{"LM, joint limits off", ni::IkMethod::kLevenbergMarquardt, false},
                                {"LM, joint limits on ", ni::IkMethod::kLevenbergMarquardt, true},
                                {"NR                  ", ni::IkMethod::kNewtonRaphson, false}};
    for (const Variant& variant : variants) {
      ni::FootToFootIk ik;
      ni::IkOptions options;
      options.respect_joint_limits = variant.limits;
      std::vector<double> micros;
      std::vector<double> iterations;
      int converged = 0;
      for (int pass = 0; pass < 10; ++pass) {
        LegAngles q = q_start;
        for (int n = 0; n < samples; ++n) {
          const naowalk::lipm::WalkSample w = plan.Sample(0.02 * n);
          const Iso3 X_S_torso(Eigen::Translation3d(w.p_S_torso));
          const Iso3 X_S_swing(Eigen::Translation3d(w.p_S_swing));
          const auto start = Clock::now();
          const ni::IkResult result =
              ik.Solve(w.support, X_S_torso, X_S_swing, q, variant.method, options);
          const double us = std::chrono::duration<double, std::micro>(Clock::now() - start).count();
          if (n > 0) {  // sample 0 is the cold start from bent knees
            micros.push_back(us);
            iterations.push_back(result.iterations);
            converged += result.status == ni::IkStatus::kConverged ? 1 : 0;
          }
          q = result.q;
        }
      }
      std::printf(
          "Warm foot-to-foot %s along the default LIPM walk (%zu solves): median %.2f us, p90 "
          "%.2f us, max %.2f us, median iterations %.0f, converged %.1f %%\n",
          variant.name, micros.size(), Median(micros), Percentile(micros, 0.9),
          Percentile(micros, 1.0), Median(iterations),
          100.0 * converged / static_cast<double>(micros.size()));
    }
  }

  // --- Single leg, torso -> sole: ours vs KDL on the same chain, targets, seeds and tolerance.
  constexpr double kTolerance = 1e-10;
  KDL::Chain kdl_chains[2] = {KdlLegChain(Foot::kLeft), KdlLegChain(Foot::kRight)};
  double kdl_fk_difference = 0.0;
  for (int n = 0; n < 1000; ++n) {
    const Foot foot = n % 2 == 0 ? Foot::kLeft : Foot::kRight;
    nk::LegVector q;
    for (int i = 0; i < 6; ++i) {
      q(i) = std::uniform_real_distribution<double>(-1.2, 1.2)(rng);
    }
    KDL::ChainFkSolverPos_recursive fk(kdl_chains[static_cast<int>(foot)]);
    KDL::Frame F;
    fk.JntToCart(ToKdl(q), F);
    kdl_fk_difference =
        std::max(kdl_fk_difference,
                 (FromKdl(F).matrix() - nk::LegSolePose(foot, q).matrix()).cwiseAbs().maxCoeff());
  }
  std::printf("KDL chain vs ours, FK max difference over 1000 random q: %.2e\n", kdl_fk_difference);

  ni::LegIk leg_ik;
  const ni::IkOptions options;
  std::unique_ptr<KDL::ChainIkSolverPos_LMA> kdl_lma[2];
  std::unique_ptr<KDL::ChainFkSolverPos_recursive> kdl_fk[2];
  std::unique_ptr<KDL::ChainIkSolverVel_pinv> kdl_vel[2];
  std::unique_ptr<KDL::ChainIkSolverPos_NR_JL> kdl_nr_jl[2];
  Eigen::Matrix<double, 6, 1> unit_weights = Eigen::Matrix<double, 6, 1>::Ones();
  for (int f = 0; f < 2; ++f) {
    const Foot foot = static_cast<Foot>(f);
    kdl_lma[f] = std::make_unique<KDL::ChainIkSolverPos_LMA>(
        kdl_chains[f], unit_weights, kTolerance, options.levenberg_marquardt.max_iterations);
    kdl_fk[f] = std::make_unique<KDL::ChainFkSolverPos_recursive>(kdl_chains[f]);
    kdl_vel[f] = std::make_unique<KDL::ChainIkSolverVel_pinv>(kdl_chains[f]);
    kdl_nr_jl[f] = std::make_unique<KDL::ChainIkSolverPos_NR_JL>(
        kdl_chains[f], ToKdl(limits.lower.segment<6>(naowalk::LegOffset(foot))),
        ToKdl(limits.upper.segment<6>(naowalk::LegOffset(foot))), *kdl_fk[f], *kdl_vel[f],
        static_cast<unsigned>(options.newton_raphson.max_iterations), kTolerance);
  }
  const LegSolver ours_lm = [&](Foot foot, const Iso3& target, const nk::LegVector& seed) {
    return leg_ik.Solve(foot, target, seed, ni::IkMethod::kLevenbergMarquardt, options).q;
  };
  const LegSolver ours_nr = [&](Foot foot, const Iso3& target, const nk::LegVector& seed) {
    return leg_ik.Solve(foot, target, seed, ni::IkMethod::kNewtonRaphson, options).q;
  };
  const LegSolver lma = [&](Foot foot, const Iso3& target, const nk::LegVector& seed) {
    KDL::JntArray out(6);
    kdl_lma[static_cast<int>(foot)]->CartToJnt(ToKdl(seed), ToKdl(target), out);
    return nk::LegVector(out.data);
  };
  const LegSolver nr_jl = [&](Foot foot, const Iso3& target, const nk::LegVector& seed) {
    KDL::JntArray out(6);
    kdl_nr_jl[static_cast<int>(foot)]->CartToJnt(ToKdl(seed), ToKdl(target), out);
    return nk::LegVector(out.data);
  };
  const std::vector<std::pair<std::string, LegSolver>> solvers = {
      {"ours LM (limits on)", ours_lm},
      {"ours NR", ours_nr},
      {"KDL ChainIkSolverPos_LMA", lma},
      {"KDL ChainIkSolverPos_NR_JL", nr_jl}};

  // (a) Warm starts along a walk-like trajectory that stays inside the joint limits: both legs'
  // torso -> sole targets.
  {
    const std::vector<WalkSample> walk = WalkLikeTrajectory();
    std::vector<Foot> feet;
    std::vector<Iso3> targets;
    for (int pass = 0; pass < 10; ++pass) {
      for (const WalkSample& w : walk) {
        for (const Foot foot : {Foot::kLeft, Foot::kRight}) {
          feet.push_back(foot);
          targets.push_back(w.X_W_torso.inverse() *
                            (foot == Foot::kLeft ? w.X_W_left : w.X_W_right));
        }
      }
    }
    const std::vector<nk::LegVector> seeds = {q_start.segment<6>(0)};
    std::vector<SolverRun> runs;
    for (const auto& [name, solve] : solvers) {
      SolverRun run{name, {}, 0, 0};
      RunLegProblems(run, solve, feet, targets, seeds, true);
      runs.push_back(run);
    }
    PrintRuns("Single leg, warm starts along the walk-like trajectory", runs, targets.size());
  }
  // (b) Round trips: q* uniform within limits, seeds q* + N(0, 0.1 rad).
  {
    std::normal_distribution<double> noise(0.0, 0.1);
    std::vector<Foot> feet;
    std::vector<Iso3> targets;
    std::vector<nk::LegVector> seeds;
    for (int n = 0; n < 4000; ++n) {
      const Foot foot = n % 2 == 0 ? Foot::kLeft : Foot::kRight;
      nk::LegVector q_star;
      nk::LegVector seed;
      for (int i = 0; i < 6; ++i) {
        const int index = naowalk::LegOffset(foot) + i;
        q_star(i) =
            std::uniform_real_distribution<double>(limits.lower(index), limits.upper(index))(rng);
        seed(i) = q_star(i) + noise(rng);
      }
      feet.push_back(foot);
      targets.push_back(nk::LegSolePose(foot, q_star));
      seeds.push_back(seed);
    }
    std::vector<SolverRun> runs;
    for (const auto& [name, solve] : solvers) {
      SolverRun run{name, {}, 0, 0};
      RunLegProblems(run, solve, feet, targets, seeds, false);
      runs.push_back(run);
    }
    PrintRuns("Single leg, round trips from q* + N(0, 0.1 rad)", runs, targets.size());
  }
  return 0;
}
