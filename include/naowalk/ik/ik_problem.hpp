#pragma once
// What the iterative solvers need from a problem p(q) = p_d, and what they report.

#include <Eigen/Core>
#include <concepts>

#include "naowalk/ik/ik_method.hpp"

namespace naowalk::ik {

// A least-squares problem with fixed sizes: Evaluate(x, e) moves the problem to x, writes the
// residual e = p(x) - p_d and returns |e|; ComputeJacobian(J) writes de/dx at the x of the last
// Evaluate. Neither may allocate.
template <typename P>
concept IkProblem = requires(P& problem, const typename P::Vars& x, typename P::Residual& e,
                             typename P::Jacobian& J) {
  { P::kVars } -> std::convertible_to<int>;
  { P::kRows } -> std::convertible_to<int>;
  { problem.Evaluate(x, e) } -> std::same_as<double>;
  problem.ComputeJacobian(J);
};

// Box constraints lower <= x <= upper (rad).
template <int kVars>
struct JointBox {
  Eigen::Matrix<double, kVars, 1> lower;
  Eigen::Matrix<double, kVars, 1> upper;
};

// How a solve ended, after how many iterations, with which final |p(q) - p_d|.
struct SolverOutcome {
  IkStatus status = IkStatus::kMaxIterations;
  int iterations = 0;
  double residual = 0.0;
};

}  // namespace naowalk::ik
