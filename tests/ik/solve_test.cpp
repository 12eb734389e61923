// Tests of the solver templates (newton_raphson.hpp, levenberg_marquardt.hpp,
// gradient_descent.hpp, solve.hpp) on a planar two-link arm with known geometry.
#include "naowalk/ik/solve.hpp"

#include <catch2/catch.hpp>
#include <cmath>

#include "allocation_counter.hpp"

namespace ni = naowalk::ik;

namespace {

// Tip of a planar arm with links 0.3 m and 0.2 m at angles x: residual tip - target.
struct PlanarArm {
  static constexpr int kVars = 2;
  static constexpr int kRows = 2;
  using Vars = Eigen::Vector2d;
  using Residual = Eigen::Vector2d;
  using Jacobian = Eigen::Matrix2d;
  Eigen::Vector2d target{0.3, 0.2};
  Vars x_last = Vars::Zero();
  double Evaluate(const Vars& x, Residual& e) {
    x_last = x;
    e << 0.3 * std::cos(x(0)) + 0.2 * std::cos(x(0) + x(1)) - target(0),
        0.3 * std::sin(x(0)) + 0.2 * std::sin(x(0) + x(1)) - target(1);
    return e.norm();
  }
  void ComputeJacobian(Jacobian& J) const {
    const double s1 = std::sin(x_last(0));
    const double c1 = std::cos(x_last(0));
    const double s12 = std::sin(x_last(0) + x_last(1));
    const double c12 = std::cos(x_last(0) + x_last(1));
    J << -0.3 * s1 - 0.2 * s12, -0.2 * s12,  //
        0.3 * c1 + 0.2 * c12, 0.2 * c12;
  }
};
static_assert(ni::IkProblem<PlanarArm>);

const ni::JointBox<2> kWideBox{Eigen::Vector2d(-10.0, -10.0), Eigen::Vector2d(10.0, 10.0)};

}  // namespace

TEST_CASE("Every method converges on a reachable target", "[ik]") {
  for (const ni::IkMethod method : {ni::IkMethod::kNewtonRaphson, ni::IkMethod::kLevenbergMarquardt,
                                    ni::IkMethod::kGradientDescent}) {
    INFO(ni::ToString(method));
    PlanarArm arm;
    Eigen::Vector2d x(0.2, 1.0);
    ni::IkOptions options;
    options.gradient_descent.max_iterations = 20000;
    options.gradient_descent.alpha = 1.0;
    options.gradient_descent.gamma = 0.5;
    const ni::SolverOutcome outcome = ni::Solve(arm, x, method, options, kWideBox);
    REQUIRE(outcome.status == ni::IkStatus::kConverged);
    Eigen::Vector2d e;
    REQUIRE(arm.Evaluate(x, e) < 1e-10);
    REQUIRE(outcome.residual == Approx(e.norm()).margin(1e-15));
    REQUIRE(outcome.iterations > 0);
  }
}

TEST_CASE("Newton-Raphson stops with kSingular on a stretched arm", "[ik]") {
  PlanarArm arm;
  arm.target << 0.1, 0.1;
  Eigen::Vector2d x(0.3, 0.0);  // elbow straight: rank 1
  const ni::SolverOutcome outcome = ni::SolveNewtonRaphson(arm, x, ni::NewtonRaphsonOptions{});
  REQUIRE(outcome.status == ni::IkStatus::kSingular);
  REQUIRE(outcome.iterations == 0);
  REQUIRE(x.allFinite());
}

TEST_CASE("Levenberg-Marquardt reports a local minimum for an unreachable target", "[ik]") {
  PlanarArm arm;
  arm.target << 0.6, 0.3;  // 0.67 m away, reach 0.5 m
  Eigen::Vector2d x(0.1, 0.4);
  const ni::SolverOutcome outcome =
      ni::SolveLevenbergMarquardt(arm, x, ni::LevenbergMarquardtOptions{}, nullptr);
  REQUIRE(outcome.status == ni::IkStatus::kLocalMinimum);
  // The best it can do: arm stretched towards the target.
  REQUIRE(outcome.residual == Approx(arm.target.norm() - 0.5).epsilon(1e-6));
  REQUIRE(std::remainder(x(1), 2.0 * M_PI) == Approx(0.0).margin(1e-5));
}

TEST_CASE("Levenberg-Marquardt with a box never leaves it", "[ik]") {
  PlanarArm arm;  // both solutions need an elbow of +-pi/2, outside the box
  const ni::JointBox<2> box{Eigen::Vector2d(-1.0, -1.0), Eigen::Vector2d(1.0, 1.2)};
  Eigen::Vector2d x(2.0, 3.0);  // outside: clamped first
  const ni::SolverOutcome outcome =
      ni::SolveLevenbergMarquardt(arm, x, ni::LevenbergMarquardtOptions{}, &box);
  REQUIRE((x.array() >= box.lower.array()).all());
  REQUIRE((x.array() <= box.upper.array()).all());
  REQUIRE(outcome.status == ni::IkStatus::kLocalMinimum);
  REQUIRE(x(1) == box.upper(1));  // pinned at the elbow limit
  // Without the box the same start reaches the target.
  Eigen::Vector2d free_x(2.0, 3.0);
  REQUIRE(
      ni::SolveLevenbergMarquardt(arm, free_x, ni::LevenbergMarquardtOptions{}, nullptr).status ==
      ni::IkStatus::kConverged);
}

TEST_CASE("Solve passes the box to Levenberg-Marquardt only when asked", "[ik]") {
  PlanarArm arm;
  const ni::JointBox<2> box{Eigen::Vector2d(-1.0, -1.0), Eigen::Vector2d(1.0, 1.2)};
  ni::IkOptions options;
  Eigen::Vector2d x(2.0, 3.0);
  REQUIRE(ni::Solve(arm, x, ni::IkMethod::kLevenbergMarquardt, options, box).status ==
          ni::IkStatus::kLocalMinimum);
  options.respect_joint_limits = false;
  x << 2.0, 3.0;
  REQUIRE(ni::Solve(arm, x, ni::IkMethod::kLevenbergMarquardt, options, box).status ==
          ni::IkStatus::kConverged);
}

TEST_CASE("Gradient descent stops at its iteration limit", "[ik]") {
  PlanarArm arm;
  Eigen::Vector2d x(0.2, 1.0);
  ni::GradientDescentOptions options;
  options.max_iterations = 3;
  options.alpha = 0.1;
  const ni::SolverOutcome outcome = ni::SolveGradientDescent(arm, x, options);
  REQUIRE(outcome.status == ni::IkStatus::kMaxIterations);
  REQUIRE(outcome.iterations == 3);
}

TEST_CASE("Gradient descent reports a local minimum when its step vanishes", "[ik]") {
  PlanarArm arm;
  arm.target << 0.6, 0.3;  // unreachable: the gradient vanishes at the stretched arm
  Eigen::Vector2d x(0.1, 0.4);
  ni::GradientDescentOptions options;
  options.max_iterations = 100000;
  options.alpha = 1.0;
  options.gamma = 0.5;
  options.step_tolerance = 1e-9;
  REQUIRE(ni::SolveGradientDescent(arm, x, options).status == ni::IkStatus::kLocalMinimum);
}

TEST_CASE("The solvers do not allocate", "[ik]") {
  for (const ni::IkMethod method : {ni::IkMethod::kNewtonRaphson, ni::IkMethod::kLevenbergMarquardt,
                                    ni::IkMethod::kGradientDescent}) {
    PlanarArm arm;
    Eigen::Vector2d x(0.2, 1.0);
    const ni::IkOptions options;
    const long before = naowalk::testing::AllocationCount();
    ni::Solve(arm, x, method, options, kWideBox);
    REQUIRE(naowalk::testing::AllocationCount() == before);
  }
}
