#include "walk_run.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <thread>
#include <vector>

#include "naowalk/control/plan_check.hpp"
#include "naowalk/control/sole_clearance.hpp"
#include "naowalk/control/walk_controller.hpp"
#include "naowalk/control/walk_statistics.hpp"
#include "naowalk/lcm_io/channels.hpp"
#include "naowalk/lcm_io/fan_out_publisher.hpp"
#include "naowalk/lcm_io/lcm_publisher.hpp"
#include "naowalk/lcm_io/log_file_publisher.hpp"
#include "naowalk/lcm_io/publisher.hpp"
#include "naowalk/model/urdf_kinematics.hpp"
#include "video_options.hpp"
#include "naowalk/stability/sole_support.hpp"

namespace naowalk::app {

namespace {

using WallClock = std::chrono::steady_clock;

// A foot touches the ground when it carries more than this, N (about 1 % of the NAO's weight).
constexpr double kContactForceN = 0.5;

// The simulation's truth in the cycle's support-sole frame.
CycleTruth TruthInSupportFrame(const sim::GroundTruth& truth, Foot support) {
  CycleTruth out;
  out.X_W_torso = truth.X_W_torso;
  const Iso3 X_S_W = truth.X_W_sole[static_cast<std::size_t>(support)].inverse();
  const std::array<Iso3, 2> X_S_sole{X_S_W * truth.X_W_sole[0], X_S_W * truth.X_W_sole[1]};
  const std::array<bool, 2> contact{truth.feet[0].normal_force > kContactForceN,
                                    truth.feet[1].normal_force > kContactForceN};
  out.p_S_torso = X_S_W * truth.X_W_torso.translation();
  out.p_S_swing = X_S_sole[1 - static_cast<std::size_t>(support)].translation();
  out.cop_valid = truth.total_normal_force > kContactForceN;
  out.cop_S = (X_S_W * truth.p_W_cop).head<2>();
  out.zmp_S = (X_S_W * truth.p_W_zmp).head<2>();
  const stability::SoleSupport support_polygon = stability::SupportOfSoles(X_S_sole, contact);
  out.margin_valid = out.cop_valid && support_polygon.size >= 3;
  out.margin_m = out.margin_valid ? stability::SupportMargin(support_polygon, out.cop_S) : 0.0;
  return out;
}

std::unique_ptr<lcm_io::Publisher> MakePublisher(const WalkOutputs& outputs) {
  auto fan_out = std::make_unique<lcm_io::FanOutPublisher>();
  fan_out->Add(std::make_unique<lcm_io::LogFilePublisher>(outputs.log_path));
  if (!outputs.lcm_url.empty()) fan_out->Add(std::make_unique<lcm_io::LcmPublisher>(outputs.lcm_url));
  return fan_out;
}

// Steps whose end lies at or before walk time t.
int StepsCompleted(const lipm::WalkPlan& plan, double t) {
  int done = 0;
  for (int j = 0; j < plan.StepCount(); ++j) {
    if (plan.StepStart(j) + plan.StepDuration(j) <= t + 1e-9) ++done;
  }
  return done;
}

// Draws one cycle into the video when one of its frames is due.
class VideoTap {
 public:
  VideoTap(const WalkOutputs& outputs, const lipm::WalkPlan& plan) {
    if (!outputs.video) return;
    video_ = OpenWalkVideo(*outputs.video);
    for (const lipm::Footstep& step : plan.Footsteps()) {
      Iso3 X_W_sole = Iso3::Identity();
      X_W_sole.translation() = step.p_W;
      footprints_.push_back({step.foot, X_W_sole});
    }
  }

  void Offer(const sim::NaoSim& robot, const control::CycleRecord& record,
             const CycleTruth& truth, const lipm::WalkPlan& plan) {
    if (!video_ || video_->FramesDue(robot.TimeS()) == 0) return;
    const sim::GroundTruth& now = robot.Truth();
    model::LinkPoses(robot.Model(), now.X_W_torso, robot.JointAngles(), links_);
    render::WalkFrame frame;
    frame.t = robot.TimeS();
    frame.step = record.sample.step;
    frame.step_count = plan.StepCount();
    frame.support = record.sample.support;
    frame.p_W_torso = now.X_W_torso.translation();
    frame.footprints = footprints_;
    if (record.measured) {
      render::FrameStability s;
      s.X_W_S = now.X_W_sole[static_cast<std::size_t>(record.sample.support)];
      for (int i = 0; i < record.stability.hull_size; ++i) s.aos_S.push_back(record.stability.hull_S[i]);
      if (record.stability.status != stability::MarginStatus::kNoForce) s.cop_S = record.stability.cop_S;
      s.margin = record.stability.margin_m;
      s.cop_gt_S = truth.cop_S;
      s.margin_gt = truth.margin_m;
      frame.stability = s;
    }
    video_->AddFrame(robot.Model(), links_, frame);
  }

  void Close() {
    if (video_) video_->Close();
  }

 private:
  std::unique_ptr<render::WalkVideo> video_;
  std::vector<render::PlannedFootprint> footprints_;
  std::vector<Iso3> links_;
};

}  // namespace

WalkSummary RunWalk(const RunSettings& run, const sim::SimOptions& sim_options,
                    const WalkOutputs& outputs, const volatile std::sig_atomic_t& stop) {
  const lipm::WalkPlan plan(run.walk);
  control::Validate(run.controller);
  sim::NaoSim robot(sim_options);  // a missing or bad URDF stops here
  control::RequireSolesApart(control::CheckSoleClearance(plan, run.controller.cycle_s), run.walk);
  const control::PlanCheck check = control::CheckPlan(plan, run.controller);
  control::RequireReachable(check, run.walk);
  const std::unique_ptr<lcm_io::Publisher> publisher = MakePublisher(outputs);
  naowalk::walk_params_t params_msg;
  FillParams(run, sim_options, 0, params_msg);  // configured at simulated time 0
  lcm_io::Publish(*publisher, lcm_io::kParamsChannel, params_msg);
  VideoTap video(outputs, plan);  // a missing ffmpeg stops here, before the walk

  // Pose B, held until the contacts settle.
  robot.PlaceStanding(check.q_start);
  robot.Advance(kHoldS);
  const double x0 = robot.Truth().X_W_torso.translation().x();

  const double cycle = run.controller.cycle_s;
  const int cycles = plan.SampleCount(cycle);
  control::WalkController controller(plan, run.controller, check.q_start);
  control::WalkStatistics stats(cycles);
  naowalk::walk_state_t state_msg;
  naowalk::stability_t stability_msg;
  naowalk::controller_timing_t timing_msg;
  naowalk::sim_truth_t truth_msg;
  double cop_error_sum = 0.0, cop_error_ds_sum = 0.0;
  int cop_error_count = 0, cop_error_ds_count = 0;

  WalkSummary summary;
  const WallClock::time_point wall_start = WallClock::now();
  double t_reached = 0.0;   // walk time simulated
  double t_standing = 0.0;  // walk time the robot was last seen standing
  for (int k = 0; k < cycles; ++k) {
    const double t = k * cycle;
    const control::CycleRecord& record = controller.Cycle(robot, t);
    const sim::GroundTruth& now = robot.Truth();  // read before the next Advance
    const CycleTruth truth = TruthInSupportFrame(now, record.sample.support);
    const std::int64_t utime = ToUtime(robot.TimeS());
    FillState(record, plan, truth, utime, state_msg);
    FillStability(record, truth, utime, stability_msg);
    FillTiming(record, run.controller.ik_method, utime, timing_msg);
    FillTruth(now, utime, truth_msg);
    lcm_io::Publish(*publisher, lcm_io::kStateChannel, state_msg);
    lcm_io::Publish(*publisher, lcm_io::kStabilityChannel, stability_msg);
    lcm_io::Publish(*publisher, lcm_io::kTimingChannel, timing_msg);
    lcm_io::Publish(*publisher, lcm_io::kTruthChannel, truth_msg);
    video.Offer(robot, record, truth, plan);

    const bool margin_valid = record.measured && record.stability.status == stability::MarginStatus::kOk;
    stats.Add(margin_valid, record.stability.margin_m, truth.margin_valid, truth.margin_m,
              record.ik_ok, record.ik.iterations, record.timing.cycle_us, record.q_warm,
              record.q_measured);
    // The plan (eqs. 76-81) against where the simulation has the torso and the moving sole.
    stats.AddPoseTracking(record.desired.X_S_torso.translation() - truth.p_S_torso,
                          record.desired.X_S_swing.translation() - truth.p_S_swing);
    if (margin_valid && truth.cop_valid) {
      const double error = (record.stability.cop_S - truth.cop_S).norm();
      cop_error_sum += error;
      ++cop_error_count;
      if (record.sample.phase != lipm::Phase::kSingleSupport) {
        cop_error_ds_sum += error;
        ++cop_error_ds_count;
      }
    }
    if (outputs.progress && k % 25 == 0) {
      std::fprintf(stderr, "\r  t %6.2f s  step %d/%d  margin %6.1f mm ", t, record.sample.step + 1,
                   plan.StepCount(), 1e3 * record.stability.margin_m);
    }

    robot.Advance(cycle);
    t_reached = t + cycle;
    if (robot.HasFallen()) {
      summary.fell = true;
      summary.fall_time_s = t_reached;
      break;
    }
    t_standing = t_reached;
    if (stop) {
      summary.interrupted = true;
      break;
    }
    if (outputs.realtime) {
      std::this_thread::sleep_until(wall_start + std::chrono::duration_cast<WallClock::duration>(
                                                     std::chrono::duration<double>(t_reached)));
    }
  }
  const double wall_s = std::chrono::duration<double>(WallClock::now() - wall_start).count();
  if (outputs.progress) std::fprintf(stderr, "\n");
  t_reached = std::min(t_reached, plan.Duration());
  if (!summary.fell && !summary.interrupted) {
    robot.Advance(kHoldS);  // pose B again: a fall while stopping still counts
    if (robot.HasFallen()) {
      summary.fell = true;
      summary.fall_time_s = plan.Duration() + kHoldS;
    }
  }
  video.Close();

  summary.steps_planned = plan.StepCount();
  summary.steps_completed = StepsCompleted(plan, t_standing);
  summary.duration_s = t_reached;
  summary.distance_m = robot.Truth().X_W_torso.translation().x() - x0;
  summary.distance_planned_m = plan.Sample(plan.Duration()).p_W_torso.x();
  summary.margin_min_m = stats.margin_min_m;
  summary.margin_mean_m = stats.MarginMean();
  summary.margin_positive_fraction = stats.PositiveMarginFraction();
  summary.margin_gt_min_m = stats.margin_gt_min_m;
  summary.margin_gt_mean_m = stats.MarginGroundTruthMean();
  summary.cop_error_mean_m = cop_error_count ? cop_error_sum / cop_error_count : 0.0;
  summary.cop_error_double_support_mean_m = cop_error_ds_count ? cop_error_ds_sum / cop_error_ds_count : 0.0;
  summary.ik_failures = stats.ik_failures;
  summary.ik_iterations_mean = stats.IkIterationsMean();
  summary.cycle_us_median = stats.CycleUsQuantile(0.5);
  summary.cycle_us_p99 = stats.CycleUsQuantile(0.99);
  summary.tracking_rms_rad = stats.TrackingRms();
  summary.torso_tracking_rms_m = stats.TorsoTrackingRms();
  summary.swing_tracking_rms_m = stats.SwingTrackingRms();
  summary.swing_tracking_max_m = stats.swing_tracking_max_m;
  summary.real_time_factor = wall_s > 0.0 ? t_reached / wall_s : 0.0;
  summary.cycles = stats.cycles;
  return summary;
}

}  // namespace naowalk::app
