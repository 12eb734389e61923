#pragma once
// Levenberg-Marquardt (paper Algorithm 2): delta q = -(J^T J + mu I)^-1 J^T (p - p_d), accepted
// only if it lowers |p - p_d|; mu /= theta after an accepted step, mu *= theta after a rejected
// one. The paper leaves mu's start open; here it is proportional to the initial error. Besides
// the gradient test, a step rejected at mu = mu_max also ends the solve as a local minimum (the
// error cannot be lowered at machine precision). The Jacobian is recomputed only after an
// accepted step (a rejected step leaves q, hence J, unchanged).
// Optional joint limits (beyond the paper): the start is clamped into the box, joints at a bound
// whose descent direction points outward are held fixed for the step (their rows and columns
// leave the system), and every trial point is clamped, so iterates never leave the box.
// Allocation-free.

#include <algorithm>

#include "naowalk/ik/ik_options.hpp"
#include "naowalk/ik/ik_problem.hpp"
#include "naowalk/ik/small_ldlt.hpp"

namespace naowalk::ik {

// Runs Algorithm 2 from x; x ends at the last accepted iterate. bounds == nullptr: no limits.
template <IkProblem P>
SolverOutcome SolveLevenbergMarquardt(P& problem, typename P::Vars& x,
                                      const LevenbergMarquardtOptions& options,
                                      const JointBox<P::kVars>* bounds) {
  using Vars = typename P::Vars;
  using Normal = Eigen::Matrix<double, P::kVars, P::kVars>;
  if (bounds != nullptr) {
    x = x.cwiseMax(bounds->lower).cwiseMin(bounds->upper);
  }
  typename P::Residual e;
  typename P::Residual e_trial;
  typename P::Jacobian J;
  Normal JtJ = Normal::Zero();  // lower triangle filled below
  Vars Jte;
  double norm = problem.Evaluate(x, e);
  // mu_0 = mu_scale E(q_0), E = |p - p_d|^2: small for a warm start (Gauss-Newton-like steps),
  // large for a poor guess (short, gradient-like steps).
  double mu = std::clamp(options.mu_scale * norm * norm, options.mu_min, options.mu_max);
  bool jacobian_current = false;
  for (int k = 0;; ++k) {
    if (norm < options.tolerance) {
      return {IkStatus::kConverged, k, norm};
    }
    if (k >= options.max_iterations) {
      return {IkStatus::kMaxIterations, k, norm};
    }
    if (!jacobian_current) {
      problem.ComputeJacobian(J);
      // Lower triangle of J^T J only (the LDL^T solve reads no more), column dot products:
      // at these small fixed sizes this beats Eigen's blocked GEMM several times over.
      for (int j = 0; j < P::kVars; ++j) {
        for (int i = j; i < P::kVars; ++i) {
          JtJ(i, j) = J.col(i).dot(J.col(j));
        }
      }
      Jte.noalias() = J.transpose().lazyProduct(e);
      jacobian_current = true;
    }
    Normal A = JtJ;
    Vars b = Jte;  // g = 2 b
    if (bounds != nullptr) {
      for (int i = 0; i < P::kVars; ++i) {
        const bool pinned =
            (x(i) <= bounds->lower(i) && b(i) > 0.0) || (x(i) >= bounds->upper(i) && b(i) < 0.0);
        if (pinned) {  // decouple joint i: its step is 0
          A.row(i).setZero();
          A.col(i).setZero();
          A(i, i) = 1.0;
          b(i) = 0.0;
        }
      }
    }
    if (2.0 * b.norm() < options.gradient_tolerance * norm) {
      return {IkStatus::kLocalMinimum, k, norm};
    }
    A.diagonal().array() += mu;
    // (J^T J + mu I) delta = -J^T e; positive definite for mu > 0 (a failed factorisation can
    // only come from round-off and is treated as a rejected step).
    Vars step = b;
    if (!detail::LdltSolveInPlace<P::kVars>(A, step)) {
      mu = std::min(mu * options.theta, options.mu_max);
      continue;
    }
    Vars x_trial = x - step;
    if (bounds != nullptr) {
      x_trial = x_trial.cwiseMax(bounds->lower).cwiseMin(bounds->upper);
    }
    const double trial_norm = problem.Evaluate(x_trial, e_trial);
    if (trial_norm < norm) {
      x = x_trial;
      e = e_trial;
      norm = trial_norm;
      mu = std::max(mu / options.theta, options.mu_min);
      jacobian_current = false;
    } else if (mu >= options.mu_max) {
      // Even the most damped (shortest, gradient-like) step does not lower the error: at
      // machine precision this is a minimum.
      return {IkStatus::kLocalMinimum, k + 1, norm};
    } else {
      mu = std::min(mu * options.theta, options.mu_max);
    }
  }
}

}  // namespace naowalk::ik
