#include "walk_run.hpp"

#include <algorithm>
#include <memory>

#include "log_observer.hpp"
#include "naowalk/control/plan_check.hpp"
#include "naowalk/control/sole_clearance.hpp"
#include "naowalk/control/walk_controller.hpp"
#include "naowalk/lcm_io/channels.hpp"
#include "naowalk/lcm_io/fan_out_publisher.hpp"
#include "naowalk/lcm_io/lcm_publisher.hpp"
#include "naowalk/lcm_io/log_file_publisher.hpp"
#include "naowalk/lcm_io/walk_params_message.hpp"
#include "progress_observer.hpp"
#include "statistics_observer.hpp"
#include "video_observer.hpp"
#include "walk_loop.hpp"

namespace naowalk::app {

namespace {

std::unique_ptr<lcm_io::Publisher> MakePublisher(const WalkOutputs& outputs) {
  auto fan_out = std::make_unique<lcm_io::FanOutPublisher>();
  fan_out->Add(std::make_unique<lcm_io::LogFilePublisher>(outputs.log_path));
  if (!outputs.lcm_url.empty())
    fan_out->Add(std::make_unique<lcm_io::LcmPublisher>(outputs.lcm_url));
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
  lcm_io::FillParams(run.walk, run.controller, sim_options, 0, params_msg);  // at simulated time 0
  lcm_io::Publish(*publisher, lcm_io::kParamsChannel, params_msg);

  const double cycle = run.controller.cycle_s;
  WalkLoop loop;
  LogObserver log(*publisher, plan, run.controller.ik_method);
  loop.Add(log);
  StatisticsObserver statistics(plan.SampleCount(cycle));
  loop.Add(statistics);
  std::optional<VideoObserver> video;  // a missing ffmpeg stops here, before the walk
  if (outputs.video) loop.Add(video.emplace(*outputs.video, robot.Model(), plan));
  std::optional<ProgressObserver> progress;
  if (outputs.progress) loop.Add(progress.emplace(plan.StepCount()));

  // Pose B, held until the contacts settle.
  robot.PlaceStanding(check.q_start);
  WalkLoopResult walked;
  try {
    robot.Advance(kHoldS);
  } catch (const sim::SimulationDiverged& e) {
    walked.diverged = e.what();  // no walk: the log holds the parameters alone
  }
  const double x0 = robot.Truth().X_W_torso.translation().x();
  control::WalkController controller(plan, run.controller, check.q_start);
  if (walked.diverged.empty()) {
    walked = loop.Run(robot, controller, plan, cycle, stop, outputs.realtime);
  }

  WalkSummary summary;
  summary.fell = walked.fell;
  summary.fall_time_s = walked.fell ? walked.t_reached : 0.0;
  summary.interrupted = walked.interrupted;
  summary.diverged = walked.diverged;
  if (!walked.fell && !walked.interrupted && walked.diverged.empty()) {
    try {
      robot.Advance(kHoldS);  // pose B again: a fall while stopping still counts
    } catch (const sim::SimulationDiverged& e) {
      summary.diverged = e.what();
    }
    if (summary.diverged.empty() && robot.HasFallen()) {
      summary.fell = true;
      summary.fall_time_s = plan.Duration() + kHoldS;
    }
  }
  const double t_reached = std::min(walked.t_reached, plan.Duration());
  const control::WalkStatistics& stats = statistics.Statistics();
  summary.steps_planned = plan.StepCount();
  summary.steps_completed = StepsCompleted(plan, walked.t_standing);
  summary.duration_s = t_reached;
  summary.distance_m = robot.Truth().X_W_torso.translation().x() - x0;
  summary.distance_planned_m = plan.Sample(plan.Duration()).p_W_torso.x();
  summary.margin_min_m = stats.margin_min_m;
  summary.margin_mean_m = stats.MarginMean();
  summary.margin_positive_fraction = stats.PositiveMarginFraction();
  summary.margin_gt_min_m = stats.margin_gt_min_m;
  summary.margin_gt_mean_m = stats.MarginGroundTruthMean();
  summary.cop_error_mean_m = stats.CopErrorMean();
  summary.cop_error_single_support_mean_m = stats.CopErrorSingleSupportMean();
  summary.cop_error_double_support_mean_m = stats.CopErrorDoubleSupportMean();
  summary.ik_failures = stats.ik_failures;
  summary.ik_iterations_mean = stats.IkIterationsMean();
  summary.cycle_us_median = stats.CycleUsQuantile(0.5);
  summary.cycle_us_p99 = stats.CycleUsQuantile(0.99);
  summary.tracking_rms_rad = stats.TrackingRms();
  summary.torso_tracking_rms_m = stats.TorsoTrackingRms();
  summary.swing_tracking_rms_m = stats.SwingTrackingRms();
  summary.swing_tracking_max_m = stats.swing_tracking_max_m;
  summary.real_time_factor = walked.wall_s > 0.0 ? t_reached / walked.wall_s : 0.0;
  summary.cycles = stats.cycles;
  return summary;
}

}  // namespace naowalk::app
