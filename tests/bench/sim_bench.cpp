// Physics step time of the standing NAO (naowalk::sim::NaoSim, 1 ms steps), of the same world
// with Bullet's own multibody solver, and of the same model in pybullet
// (tests/bench/sim_bench_pybullet.py) and in MuJoCo with its Newton and PGS solvers
// (tests/bench/sim_bench_mujoco.py), run one after the other: median microseconds per step,
// real-time factors and ratios. naowalk and Bullet run the robot profile of --robot; the peers
// have no profile (ideal servos, no sensor models). Not a test: it prints numbers.
//
// Usage: build/tests/bench/bench_sim [--robot ideal|nao] [--steps N] [--iterations N]
//        [--python PATH] [--no-peer] [--only-naowalk]
// --only-naowalk: naowalk's step on the --robot profile alone (for a profiler such as perf).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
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
  bool only_naowalk = false;
  std::string robot = "ideal";  // the robot profile of naowalk's and Bullet's runs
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

// The options of profile name ("ideal" or "nao") on top of base.
naowalk::sim::SimOptions WithProfile(const naowalk::sim::SimOptions& base,
                                     const std::string& name) {
  naowalk::sim::SimOptions options = base;
  naowalk::sim::ApplyRobotProfile(
      name, name == "nao" ? NAOWALK_SOURCE_DIR "/urdf/nao-robot.toml" : "", options);
  return options;
}

// What a peer script reported: "median_us [LABEL] VALUE" and "fallen [LABEL] yes" lines.
struct Peer {
  bool ran = false;
  std::map<std::string, double> median_us;  // by label ("" for a peer with one)
  std::map<std::string, bool> fallen;       // labels that fell
};

// Runs a peer command, echoing its own lines (those starting with prefix and their indented
// continuations) and collecting its results.
Peer RunPeer(const std::string& command, const std::string& prefix) {
  Peer result;
  std::fflush(stdout);
  FILE* peer = popen(command.c_str(), "r");
  if (peer == nullptr) return result;
  char line[512];
  while (std::fgets(line, sizeof line, peer) != nullptr) {
    // pybullet also prints its build time and URDF merging steps; keep the peer's own lines.
    const std::string text = line;
    std::istringstream fields(text);
    std::string key;
    fields >> key;
    std::vector<std::string> rest;
    for (std::string word; fields >> word;) rest.push_back(word);
    if (key == "median_us" && !rest.empty()) {
      const std::string label = rest.size() > 1 ? rest[0] : "";
      result.median_us[label] = std::atof(rest.back().c_str());
    } else if (key == "fallen" && !rest.empty()) {
      if (rest.back() == "yes") result.fallen[rest.size() > 1 ? rest[0] : ""] = true;
    } else if ((text.rfind(prefix, 0) == 0 && text.rfind("pybullet build time", 0) != 0) ||
               (text.rfind("  ", 0) == 0 && !result.median_us.empty())) {
      std::printf("  %s", line);
    }
  }
  result.ran = pclose(peer) == 0 && !result.median_us.empty();
  for (const auto& [label, us] : result.median_us) result.ran = result.ran && us > 0.0;
  return result;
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
    } else if (arg == "--only-naowalk") {
      s.only_naowalk = true;
    } else if (arg == "--robot" && i + 1 < argc &&
               (std::string(argv[i + 1]) == "ideal" || std::string(argv[i + 1]) == "nao")) {
      s.robot = argv[++i];
    } else {
      std::fprintf(stderr,
                   "usage: bench_sim [--robot ideal|nao] [--steps N] [--iterations N] "
                   "[--python PATH] [--no-peer] [--only-naowalk]\n");
      return 2;
    }
  }
  naowalk::sim::SimOptions ideal;
  ideal.urdf_path = NAOWALK_SOURCE_DIR "/urdf/nao.urdf";
  ideal.solver_iterations = s.iterations;
  const naowalk::sim::SimOptions options = WithProfile(ideal, s.robot);
  const std::string pose_path = NAOWALK_BUILD_DIR "/sim_bench_pose.txt";
  const Measured ours = MeasureStanding(options, s, &pose_path);
  std::printf(
      "naowalk NaoSim, --robot %s: standing NAO, %d steps of %.0f ms, %d solver iterations "
      "(%d joint-row pass(es), hard rows last)\n",
      s.robot.c_str(), s.steps, options.dt * 1e3, options.solver_iterations,
      options.joint_row_passes);
  std::printf("  median %.1f us/step, real-time factor %.1f, fallen %s\n", ours.median_us,
              options.dt * 1e6 / ours.median_us, ours.fallen ? "yes" : "no");
  if (s.only_naowalk) return 0;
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
  // naowalk on the other profile in the same run, for the ratio between the two.
  const std::string other_name = s.robot == "nao" ? "ideal" : "nao";
  const Measured other = MeasureStanding(WithProfile(ideal, other_name), s, nullptr);
  std::printf("naowalk NaoSim, --robot %s: median %.1f us/step, real-time factor %.1f, fallen %s\n",
              other_name.c_str(), other.median_us, options.dt * 1e6 / other.median_us,
              other.fallen ? "yes" : "no");
  std::printf(
      "ratio --robot nao / --robot ideal time per step: %.2f\n",
      s.robot == "nao" ? ours.median_us / other.median_us : other.median_us / ours.median_us);
  if (!s.peer) return 0;

  std::ostringstream common;
  common << " --urdf " << options.urdf_path << " --pose " << pose_path << " --dt " << options.dt
         << " --iterations " << options.solver_iterations << " --friction " << options.friction
         << " --steps " << s.steps << " --warmup " << s.warmup;
  const std::string script_dir = NAOWALK_SOURCE_DIR "/tests/bench/";
  std::ostringstream pybullet_flags, mujoco_flags;
  pybullet_flags << " --residual " << options.solver_residual;
  // MuJoCo's position actuators take the ideal servos' gains on either profile.
  mujoco_flags << " --full-torque-error " << ideal.servo_full_torque_error << " --damping-time "
               << ideal.servo_damping_time;
  const Peer pybullet = RunPeer(
      s.python + " " + script_dir + "sim_bench_pybullet.py" + common.str() + pybullet_flags.str(),
      "pybullet ");
  const Peer mujoco = RunPeer(
      s.python + " " + script_dir + "sim_bench_mujoco.py" + common.str() + mujoco_flags.str(),
      "mujoco ");
  bool ran = true;
  for (const auto& [name, peer] : {std::pair{"pybullet", pybullet}, std::pair{"mujoco", mujoco}}) {
    if (!peer.ran) {
      std::printf("%s peer did not run (tools/bench sim installs it)\n", name);
      ran = false;
      continue;
    }
    for (const auto& [label, median_us] : peer.median_us) {
      const std::string title = label.empty() ? name : std::string(name) + " " + label;
      std::printf("%s: median %.1f us/step, real-time factor %.1f%s\n", title.c_str(), median_us,
                  options.dt * 1e6 / median_us, peer.fallen.count(label) ? ", FALLEN" : "");
      std::printf("ratio %s / naowalk time per step: %.2f\n", title.c_str(),
                  median_us / ours.median_us);
    }
  }
  return ran ? 0 : 1;
}
