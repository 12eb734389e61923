#pragma once
// Parameters of the three IK methods (paper §3.3). The paper names the parameters but gives no
// values; the defaults below are this project's, chosen so that the walk's 50 Hz solves and the
// FK -> IK -> FK round trips (1e-8 m, 1e-8 rad) succeed. Residuals are |p(q) - p_d| of the stacked
// pose vectors (eq. 62): metres and unit-quaternion components mixed, as in the paper.

namespace naowalk::ik {

// Algorithm 1.
struct NewtonRaphsonOptions {
  double tolerance = 1e-10;  // epsilon: converged when |p(q) - p_d| < tolerance
  int max_iterations = 100;  // n_max
  // Terminate with kSingular when the Jacobian's numerical rank is below the variable count:
  // a pivot of its rank-revealing QR below singular_tolerance times the largest (the smallest
  // singular value is then about that small, and J^+ huge).
  double singular_tolerance = 1e-6;
};

// Algorithm 2 with the adaptive damping mu (divided by theta after an accepted step, multiplied
// by theta after a rejected one).
struct LevenbergMarquardtOptions {
  double tolerance = 1e-10;  // epsilon
  int max_iterations = 200;  // n_max (accepted and rejected steps both count)
  // epsilon_g: local minimum when |g| < gradient_tolerance * |p(q) - p_d|, g = 2 J^T (p - p_d)
  // (projected onto the free joints with limits on). Relative to the residual so that a nearly
  // solved problem, whose gradient is small too, is not mistaken for a local minimum.
  double gradient_tolerance = 1e-9;
  // mu at the start of every solve = mu_scale * E(q_0), E = |p(q_0) - p_d|^2 (clamped to
  // [mu_min, mu_max]): about 1e-5 for a 50 Hz warm start, about 1e-2 for a guess 0.1 rad off.
  double mu_scale = 1.0;
  double theta = 10.0;    // theta > 1
  double mu_min = 1e-12;  // mu is kept in [mu_min, mu_max] so it neither underflows
  double mu_max = 1e12;   // nor overflows over long runs of accepted or rejected steps
};

// Algorithm 3: dq_k = -2 alpha (1 - gamma) J^T (p - p_d) + gamma dq_(k-1), dq_0 without the
// momentum term. alpha and gamma are tuned as a heavy-ball method for the NAO chains, whose
// J^T J has eigenvalues from about 1e-4 up to 2.5: alpha (1 - gamma) = 0.4 stays inside the
// stability bound and gamma = 0.95 carries the small-eigenvalue directions. Even so the method
// needs hundreds of iterations (the paper's own finding, §3.3.3).
struct GradientDescentOptions {
  double tolerance = 1e-10;       // epsilon
  int max_iterations = 1000;      // n_max
  double alpha = 8.0;             // step size, rad per unit of gradient
  double gamma = 0.95;            // momentum, in [0, 1)
  double step_tolerance = 1e-14;  // local minimum when |dq| < step_tolerance (rad)
};

// Weights of the foot-to-foot residual's four blocks (eq. 62: torso position, torso quaternion,
// swing-sole position, swing-sole quaternion). The paper weighs all rows 1. When the joint
// limits make p_d unreachable, the solve trades the blocks off by these weights: the walk gives
// the swing foot's orientation a low weight, so its positions stay exact and the lifted foot
// tilts a little instead (the swing AnkleRoll limit binds at the default walk).
struct TaskWeights {
  double torso_position = 1.0;
  double torso_orientation = 1.0;
  double swing_position = 1.0;
  double swing_orientation = 1.0;
};

// Options of every method; Solve reads the ones of the chosen method.
struct IkOptions {
  NewtonRaphsonOptions newton_raphson;
  LevenbergMarquardtOptions levenberg_marquardt;
  GradientDescentOptions gradient_descent;
  // Levenberg-Marquardt only (beyond the paper, its §5 limitation): keep every angle inside
  // LegJointLimits(); the start is clamped into the limits and the result never leaves them.
  bool respect_joint_limits = true;
  TaskWeights weights;  // foot-to-foot problems only
};

}  // namespace naowalk::ik
