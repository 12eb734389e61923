// Physics step time of the standing NAO (naowalk::sim::NaoSim, 1 ms steps), of the same world
// with Bullet's own multibody solver, and of the same model in pybullet
// (tests/bench/sim_bench_pybullet.py), run one after the other: median microseconds per step,
// real-time factors and ratios. Not a test: it prints numbers.
//
// Usage: build/tests/bench/bench_sim [--steps N] [--iterations N]
//        [--python PATH] [--no-peer]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "naowalk/model/standing_pose.hpp"
#include "naowalk/sim/nao_sim.hpp"
#include "naowalk/sim/robot_profile.hpp"

namespace {

using naowalk::Iso3;
using naowalk::Quat;

struct Settings {
  int steps = 5000;
  int warmup = 200;
  int iterations = naowalk::sim::SimOptions{}.solver_iterations;
  std::string python = NAOWALK_BUILD_DIR "/venv/bin/python";
  bool peer = true;
};

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// The standing pose for the peer: torso pose and every movable joint angle, one per line.
void WritePose(const std::string& path, const naowalk::sim::NaoSim& sim) {
  std::ofstream out(path);
  out.precision(17);
  const Iso3 X = sim.Truth().X_W_torso;
  const Quat q(X.linear());
  out << "torso " << X.translation().x() << " " << X.translation().y() << " " << X.translation().z()
      << " " << q.x() << " " << q.y() << " " << q.z() << " " << q.w() << "\n";
  const auto& model = sim.Model();
  const std::vector<double> angles = sim.JointAngles();
  for (size_t j = 0; j < model.joints.size(); ++j) {
    if (!model.joints[j].IsMovable()) continue;
    out << "joint " << model.joints[j].name << " " << angles[j] << "\n";
  }
}

struct Measured {
  double median_us = 0.0;
  bool fallen = false;
};

// Physics steps per 50 Hz controller cycle: the sensors are read once in each.
constexpr int kStepsPerCycle = 20;

// Median time of one physics step of the standing NAO, advanced and its sensors read as the walk
// does (one Advance of 20 steps, then FSRs and IMU, per 20 ms): the median over control periods
// of their time over their steps.
// Writes the pose for the peer if asked.
Measured MeasureStanding(const naowalk::sim::SimOptions& options, const Settings& s,
                         const std::string* pose_path) {
  naowalk::sim::NaoSim sim(options);
  sim.PlaceStanding(naowalk::model::StandingLegAngles(sim.Model(), 0.30));
  if (pose_path != nullptr) WritePose(*pose_path, sim);
  for (int k = 0; k < s.warmup; ++k) sim.Advance(options.dt);
  const int periods = std::max(1, s.steps / kStepsPerCycle);
  std::vector<double> us(static_cast<size_t>(periods));
  double sink = 0.0;
  for (int k = 0; k < periods; ++k) {
    const auto t0 = std::chrono::steady_clock::now();
    sim.Advance(kStepsPerCycle * options.dt);  // one control period, as the walk advances
    sink += sim.ReadFsrs().sum() + sim.ReadImu().accel.z();
    const auto t1 = std::chrono::steady_clock::now();
    us[static_cast<size_t>(k)] =
        std::chrono::duration<double, std::micro>(t1 - t0).count() / kStepsPerCycle;
  }
  if (!(sink > 0.0)) std::printf("(the sensors read nothing)\n");
  return {Median(us), sim.HasFallen()};
}

}  // namespace

int main(int argc, char** argv) {
  Settings s;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--steps" && i + 1 < argc) {
      s.steps = std::atoi(argv[++i]);
    } else if (arg == "--iterations" && i + 1 < argc) {
      s.iterations = std::atoi(argv[++i]);
    } else if (arg == "--python" && i + 1 < argc) {
      s.python = argv[++i];
    } else if (arg == "--no-peer") {
      s.peer = false;
    } else {
      std::fprintf(stderr,
                   "usage: bench_sim [--steps N] [--iterations N] [--python PATH] [--no-peer]\n");
      return 2;
    }
  }
  naowalk::sim::SimOptions options;
  options.urdf_path = NAOWALK_SOURCE_DIR "/urdf/nao.urdf";
  options.solver_iterations = s.iterations;
  const std::string pose_path = NAOWALK_BUILD_DIR "/sim_bench_pose.txt";
  const Measured ours = MeasureStanding(options, s, &pose_path);
  std::printf(
      "naowalk NaoSim: standing NAO, %d steps of %.0f ms, %d solver iterations "
      "(%d joint-row pass(es), hard rows last)\n",
      s.steps, options.dt * 1e3, options.solver_iterations, options.joint_row_passes);
  std::printf("  median %.1f us/step, real-time factor %.1f, fallen %s\n", ours.median_us,
              options.dt * 1e6 / ours.median_us, ours.fallen ? "yes" : "no");
  // The same world with Bullet's own multibody solver (the extra hard-row pass is naowalk's).
  naowalk::sim::SimOptions reference = options;
  reference.reference_solver = true;
  reference.hard_joint_rows_last = false;
  const Measured bullet = MeasureStanding(reference, s, nullptr);
  std::printf(
      "Bullet's btMultiBodyConstraintSolver on the same world: median %.1f us/step, "
      "real-time factor %.1f, fallen %s\n",
      bullet.median_us, options.dt * 1e6 / bullet.median_us, bullet.fallen ? "yes" : "no");
  std::printf("ratio Bullet's solver / naowalk's solver time per step: %.2f\n",
              bullet.median_us / ours.median_us);
  // The same world as the NAO profile: its IMU every step, its compliant soles at every read.
  naowalk::sim::SimOptions nao = options;
  naowalk::sim::ApplyRobotProfile("nao", NAOWALK_SOURCE_DIR "/urdf/nao-robot.toml", nao);
  const Measured real = MeasureStanding(nao, s, nullptr);
  std::printf(
      "--robot nao (the above: --robot ideal): median %.1f us/step, real-time factor %.1f, "
      "fallen %s\n",
      real.median_us, options.dt * 1e6 / real.median_us, real.fallen ? "yes" : "no");
  std::printf("ratio --robot nao / --robot ideal time per step: %.2f\n",
              real.median_us / ours.median_us);
  if (!s.peer) return 0;

  std::ostringstream command;
  command << s.python << " " << NAOWALK_SOURCE_DIR "/tests/bench/sim_bench_pybullet.py"
          << " --urdf " << options.urdf_path << " --pose " << pose_path << " --dt " << options.dt
          << " --iterations " << options.solver_iterations << " --residual "
          << options.solver_residual << " --friction " << options.friction << " --steps " << s.steps
          << " --warmup " << s.warmup;
  std::fflush(stdout);
  FILE* peer = popen(command.str().c_str(), "r");
  if (peer == nullptr) {
    std::printf("pybullet peer: cannot start %s\n", s.python.c_str());
    return 1;
  }
  double theirs = 0.0;
  char line[512];
  while (std::fgets(line, sizeof line, peer) != nullptr) {
    // pybullet also prints its URDF merging steps; keep the peer's own lines.
    const std::string text = line;
    if (text.rfind("pybullet ", 0) == 0 && text.rfind("pybullet build time", 0) != 0) {
      std::printf("  %s", line);
    }
    std::sscanf(line, "median_us %lf", &theirs);
  }
  if (pclose(peer) != 0 || theirs <= 0.0) {
    std::printf("pybullet peer did not run (tools/bench sim installs it)\n");
    return 1;
  }
  std::printf("pybullet: median %.1f us/step, real-time factor %.1f\n", theirs,
              options.dt * 1e6 / theirs);
  std::printf("ratio pybullet / naowalk time per step: %.2f\n", theirs / ours.median_us);
  return 0;
}
