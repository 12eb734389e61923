// Cost of one 50 Hz controller cycle (paper §4.5, Figures 20-21) without physics: the
// WalkController drives an ideal robot (its reference and measured angles are the last targets,
// its FSRs a constant standing load) through the default walk. Prints the median and p99 µs per
// cycle and per part (LIPM sample, IK, measurement) for Levenberg-Marquardt and Newton-Raphson,
// with and without measuring the stability margin; then runs the real `naowalk walk --quiet`
// (controller and Bullet in one process) and prints its summary's cycle_us_median. Then the same
// for the closed-loop BalanceController (a forward walk at 0.2 m/s, 20 steps), with its median
// against the paper controller's in the same run. Not a test: it prints numbers, which depend on
// the machine.
//
// Usage: build/tests/bench/bench_control [--walks N] [--no-walk]

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "naowalk/common/robot.hpp"
#include "naowalk/control/balance_controller.hpp"
#include "naowalk/control/plan_check.hpp"
#include "naowalk/control/walk_controller.hpp"
#include "naowalk/lipm/walk_plan.hpp"

namespace {

using naowalk::FsrForces;
using naowalk::LegAngles;
namespace control = naowalk::control;
namespace ik = naowalk::ik;

// Each FSR's share of the standing NAO's weight (about 5.3 kg x 9.81 m/s^2 over 8 sensors), N.
constexpr double kStandingSensorForceN = 6.5;

// Perfect joint tracking and a constant standing load: the controller's work without physics.
class IdealRobot : public naowalk::Robot {
 public:
  explicit IdealRobot(const LegAngles& q_start) : q_(q_start) {}
  double TimeS() const override { return t_; }
  LegAngles ReferenceLegAngles() const override { return q_; }
  LegAngles MeasuredLegAngles() const override { return q_; }
  FsrForces ReadFsrs() const override { return FsrForces::Constant(kStandingSensorForceN); }
  // Standing still and upright: no rotation, the specific force straight up.
  naowalk::ImuReading ReadImu() const override {
    return {t_, naowalk::Vec3::Zero(), naowalk::Vec3(0.0, 0.0, 9.81)};
  }
  void SetLegTargets(const LegAngles& targets, double) override { q_ = targets; }
  void Advance(double seconds) { t_ += seconds; }

 private:
  LegAngles q_;
  double t_ = 0.0;
};

double Quantile(std::vector<double> values, double q) {
  std::sort(values.begin(), values.end());
  return values[static_cast<std::size_t>(q * static_cast<double>(values.size() - 1))];
}

struct Samples {
  std::vector<double> cycle, lipm, ik, measure;
  long ik_iterations = 0;
  int ik_failures = 0;
};

// `walks` runs of the whole plan after one warm-up run; every cycle's timing is kept.
Samples RunIdealWalks(const naowalk::lipm::WalkPlan& plan,
                      const control::ControllerOptions& options, const LegAngles& q_start,
                      int walks) {
  const int cycles = static_cast<int>(std::floor(plan.Duration() / options.cycle_s + 1e-9)) + 1;
  Samples s;
  for (std::vector<double>* v : {&s.cycle, &s.lipm, &s.ik, &s.measure}) {
    v->reserve(static_cast<std::size_t>(walks * cycles));
  }
  for (int w = -1; w < walks; ++w) {
    IdealRobot robot(q_start);
    control::WalkController controller(plan, options, q_start);
    for (int k = 0; k < cycles; ++k) {
      const control::CycleRecord& r = controller.Cycle(robot, k * options.cycle_s);
      robot.Advance(options.cycle_s);
      if (w < 0) continue;
      s.cycle.push_back(r.timing.cycle_us);
      s.lipm.push_back(r.timing.lipm_us);
      s.ik.push_back(r.timing.ik_us);
      s.measure.push_back(r.timing.measure_us);
      s.ik_iterations += r.ik.iterations;
      if (k == cycles - 1) s.ik_failures += r.ik_failures;
    }
  }
  return s;
}

// `walks` balance walks (forward, 0.2 m/s, 20 steps) after one warm-up walk: cycle times, µs.
std::vector<double> RunBalanceWalks(int walks) {
  control::BalanceOptions options;
  options.script = {{20, {0.2, 0.0, 0.0}}};
  const control::ControllerOptions controller;
  const LegAngles q_start = control::BalanceController::StandingPose(options, controller);
  std::vector<double> cycle;
  for (int w = -1; w < walks; ++w) {
    IdealRobot robot(q_start);
    control::BalanceController balance(options, controller, q_start);
    for (int k = 0; !balance.Finished(k); ++k) {
      const control::CycleRecord& r = balance.Cycle(robot, k * controller.cycle_s);
      robot.Advance(controller.cycle_s);
      if (w >= 0) cycle.push_back(r.timing.cycle_us);
    }
  }
  return cycle;
}

// The real walk's summary value of `key` (a number in summary.json), or a negative value.
double SummaryNumber(const std::string& path, const std::string& key) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  const std::string json = text.str();
  const std::string quoted = "\"" + key + "\":";
  const std::size_t at = json.find(quoted);
  if (at == std::string::npos) return -1.0;
  return std::atof(json.c_str() + at + quoted.size());
}

}  // namespace

int main(int argc, char** argv) {
  int walks = 20;
  bool real_walk = true;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--walks" && i + 1 < argc) {
      walks = std::max(1, std::atoi(argv[++i]));
    } else if (arg == "--no-walk") {
      real_walk = false;
    } else {
      std::fprintf(stderr, "usage: bench_control [--walks N] [--no-walk]\n");
      return 2;
    }
  }

  const naowalk::lipm::WalkParams params;  // the default walk
  const naowalk::lipm::WalkPlan plan(params);
  const control::PlanCheck check = control::CheckPlan(plan, control::ControllerOptions{});
  if (!check.reachable) {
    std::fprintf(stderr, "the default plan is unreachable\n");
    return 1;
  }

  std::printf(
      "naowalk control bench: WalkController without physics (ideal tracking, constant\n"
      "standing FSRs), default walk (%d steps, %.2f s), %d walks; us per cycle\n"
      "(shared 2-core machine, numbers are noisy)\n",
      params.steps, plan.Duration(), walks);
  std::printf("%-4s %-7s | %14s | %14s | %14s | %14s | %8s %5s\n", "ik", "measure", "cycle med/p99",
              "lipm med/p99", "ik med/p99", "measure med/p99", "iters", "fails");
  for (ik::IkMethod method : {ik::IkMethod::kLevenbergMarquardt, ik::IkMethod::kNewtonRaphson}) {
    for (bool measure : {false, true}) {
      control::ControllerOptions options;
      options.ik_method = method;
      options.measure = measure;
      const Samples s = RunIdealWalks(plan, options, check.q_start, walks);
      std::printf("%-4s %-7s | %6.2f %7.2f | %6.2f %7.2f | %6.2f %7.2f | %6.2f %7.2f | %8.2f %5d\n",
                  method == ik::IkMethod::kLevenbergMarquardt ? "lm" : "nr", measure ? "on" : "off",
                  Quantile(s.cycle, 0.5), Quantile(s.cycle, 0.99), Quantile(s.lipm, 0.5),
                  Quantile(s.lipm, 0.99), Quantile(s.ik, 0.5), Quantile(s.ik, 0.99),
                  Quantile(s.measure, 0.5), Quantile(s.measure, 0.99),
                  static_cast<double>(s.ik_iterations) / static_cast<double>(s.cycle.size()),
                  s.ik_failures);
    }
  }
  std::printf("('measure off' still spends its measure part on FK of the measured angles.)\n");
  double paper_median = 0.0;
  {
    const Samples s = RunIdealWalks(plan, control::ControllerOptions{}, check.q_start, walks);
    paper_median = Quantile(s.cycle, 0.5);
  }
  const std::vector<double> balance = RunBalanceWalks(walks);
  std::printf(
      "balance controller (preview control, estimator, footsteps, IK), %d walks: cycle median "
      "%.2f us, p99 %.2f us; paper controller (lm, measure on) median %.2f us in the same run: "
      "ratio balance / paper %.2f\n",
      walks, Quantile(balance, 0.5), Quantile(balance, 0.99), paper_median,
      Quantile(balance, 0.5) / paper_median);

  if (real_walk) {
    const std::string out = NAOWALK_BUILD_DIR "/control_bench_walk";
    const std::string command = std::string("\"") + NAOWALK_BUILD_DIR + "/naowalk\" walk --quiet" +
                                " --urdf \"" + NAOWALK_SOURCE_DIR + "/urdf/nao.urdf\" --out \"" +
                                out + "\" --log \"" + out + "/walk.lcmlog\"";
    const int status = std::system(command.c_str());
    if (status != 0) {
      std::printf("naowalk walk --quiet failed (status %d): %s\n", status, command.c_str());
      return 1;
    }
    const std::string summary = out + "/summary.json";
    std::printf(
        "naowalk walk --quiet (lm, measure on, with Bullet): cycle_us_median %.2f, "
        "cycle_us_p99 %.2f\n",
        SummaryNumber(summary, "cycle_us_median"), SummaryNumber(summary, "cycle_us_p99"));
    const std::string balance_walk = command + " --controller balance --vx 0.2 --steps 20";
    if (std::system(balance_walk.c_str()) != 0) {
      std::printf("naowalk walk --controller balance failed: %s\n", balance_walk.c_str());
      return 1;
    }
    std::printf(
        "naowalk walk --quiet --controller balance --vx 0.2 --steps 20 (with Bullet): "
        "cycle_us_median %.2f, cycle_us_p99 %.2f\n",
        SummaryNumber(summary, "cycle_us_median"), SummaryNumber(summary, "cycle_us_p99"));
  }
  return 0;
}
