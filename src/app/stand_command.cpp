// naowalk stand: the simulated NAO placed in the walk's standing pose (knees bent, torso at
// zc = 0.30 m) holds it; prints whether it fell, the torso drift, the FSR sum against m g and the
// FSR CoP against the contact CoP, and writes the same to <out>/stand.json.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include "commands.hpp"
#include "data_file.hpp"
#include "naowalk/common/error.hpp"
#include "naowalk/model/standing_pose.hpp"
#include "naowalk/sim/fsr_model.hpp"
#include "naowalk/sim/nao_sim.hpp"
#include "physics_options.hpp"

namespace naowalk::app {

namespace {

// The walk's default CoM height zc (paper §2), used as the torso height above the soles, m.
constexpr double kStandingHeight = 0.30;
// Samples start this long after the placement (the contacts settle), s.
constexpr double kSettleTime = 0.1;

struct StandSettings {
  double duration = 10.0;
  std::string out = "out";
  sim::SimOptions sim;
  PhysicsFlags physics;
};

// What the stand run measured.
struct StandSummary {
  double duration_s = 0.0;
  bool fell = false;
  double torso_drift_m = 0.0;
  double weight_n = 0.0;
  double fsr_ratio_min = 1e9;  // sum of FSRs / (m g)
  double fsr_ratio_max = -1e9;
  double cop_error_max_m = 0.0;  // |FSR CoP - contact CoP| in the ground plane
  double cop_error_mean_m = 0.0;
  long samples = 0;
};

StandSummary RunStand(const StandSettings& settings) {
  const sim::SimOptions& options = settings.sim;
  RequireInput(settings.duration > kSettleTime, "--duration", "> 0.1 s", settings.duration);
  sim::NaoSim robot(options);
  robot.PlaceStanding(model::StandingLegAngles(robot.Model(), kStandingHeight));
  const Vec3 p_W_torso_start = robot.Truth().X_W_torso.translation();
  StandSummary s;
  s.weight_n = robot.Model().TotalMass() * options.gravity;
  double cop_error_sum = 0.0;
  const long steps = std::lround(settings.duration / options.dt);
  for (long k = 0; k < steps; ++k) {
    robot.Advance(options.dt);
    if (robot.HasFallen()) s.fell = true;
    if (robot.TimeS() < kSettleTime) continue;
    const sim::GroundTruth& truth = robot.Truth();
    const FsrForces fsr = robot.ReadFsrs();
    const double ratio = fsr.sum() / s.weight_n;
    s.fsr_ratio_min = std::min(s.fsr_ratio_min, ratio);
    s.fsr_ratio_max = std::max(s.fsr_ratio_max, ratio);
    if (fsr.sum() > 0.0 && truth.total_normal_force > 0.0) {
      const double error =
          (sim::FsrCentreOfPressure(fsr, truth.X_W_sole) - truth.p_W_cop).head<2>().norm();
      s.cop_error_max_m = std::max(s.cop_error_max_m, error);
      cop_error_sum += error;
      ++s.samples;
    }
  }
  s.duration_s = robot.TimeS();
  s.torso_drift_m = (robot.Truth().X_W_torso.translation() - p_W_torso_start).norm();
  s.cop_error_mean_m = s.samples > 0 ? cop_error_sum / static_cast<double>(s.samples) : 0.0;
  return s;
}

void WriteJson(const std::string& path, const StandSummary& s, const sim::SimOptions& o) {
  std::ofstream out(path);
  if (!out) throw InputError("cannot write '" + path + "'");
  out.precision(9);
  out << "{\n"
      << "  \"duration_s\": " << s.duration_s << ",\n"
      << "  \"robot\": \"" << o.robot << "\",\n"
      << "  \"dt_s\": " << o.dt << ",\n"
      << "  \"solver\": \"" << sim::SolverName(o) << "\",\n"
      << "  \"solver_iterations\": " << o.solver_iterations << ",\n"
      << "  \"friction\": " << o.friction << ",\n"
      << "  \"self_collision\": " << (o.self_collision ? "true" : "false") << ",\n"
      << "  \"torso_height_m\": " << kStandingHeight << ",\n"
      << "  \"fell\": " << (s.fell ? "true" : "false") << ",\n"
      << "  \"torso_drift_m\": " << s.torso_drift_m << ",\n"
      << "  \"weight_n\": " << s.weight_n << ",\n"
      << "  \"fsr_sum_over_weight_min\": " << s.fsr_ratio_min << ",\n"
      << "  \"fsr_sum_over_weight_max\": " << s.fsr_ratio_max << ",\n"
      << "  \"fsr_cop_minus_contact_cop_max_m\": " << s.cop_error_max_m << ",\n"
      << "  \"fsr_cop_minus_contact_cop_mean_m\": " << s.cop_error_mean_m << ",\n"
      << "  \"samples\": " << s.samples << "\n"
      << "}\n";
}

}  // namespace

void RegisterStandCommand(CLI::App& root, int& exit_code) {
  CLI::App* stand = root.add_subcommand(
      "stand", "Place the simulated NAO in the standing pose and let it hold it.");
  auto settings = std::make_shared<StandSettings>();
  stand->add_option("--duration", settings->duration, "simulated time, s")->capture_default_str();
  settings->sim.urdf_path = DataFile(settings->sim.urdf_path);
  stand->add_option("--urdf", settings->sim.urdf_path, "the robot model")->capture_default_str();
  stand->add_option("--out", settings->out, "output folder for stand.json")->capture_default_str();
  AddPhysicsOptions(*stand, settings->sim, settings->physics);
  stand->callback([settings, &exit_code] {
    ResolvePhysicsOptions(settings->physics, settings->sim);
    const sim::SimOptions& options = settings->sim;
    const StandSummary s = RunStand(*settings);
    std::filesystem::create_directories(settings->out);
    const std::string json = (std::filesystem::path(settings->out) / "stand.json").string();
    WriteJson(json, s, options);
    std::printf("stand: %.3f s simulated, %.3g ms steps, %s solver, %d iterations, friction %.3g\n",
                s.duration_s, options.dt * 1e3, sim::SolverName(options).c_str(),
                options.solver_iterations, options.friction);
    std::printf("fell: %s\n", s.fell ? "yes" : "no");
    std::printf("torso drift: %.3f mm\n", s.torso_drift_m * 1e3);
    std::printf("sum of FSRs / (m g = %.3f N): %.4f .. %.4f\n", s.weight_n, s.fsr_ratio_min,
                s.fsr_ratio_max);
    std::printf("FSR CoP - contact CoP: max %.4f mm, mean %.4f mm (%ld samples)\n",
                s.cop_error_max_m * 1e3, s.cop_error_mean_m * 1e3, s.samples);
    std::printf("wrote %s\n", json.c_str());
    exit_code = s.fell ? kExitFailed : kExitOk;
  });
}

}  // namespace naowalk::app
