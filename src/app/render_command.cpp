// `naowalk render`: re-renders a finished walk from its LCM log, without simulating it again.
// The robot is placed by the logged measured leg angles and ground-truth torso pose, the planned
// footprints come from the logged walk parameters, and the stability overlay from the logged
// stability messages.

#include <array>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

#include "commands.hpp"
#include "naowalk/common/error.hpp"
#include "naowalk/lcm_io/channels.hpp"
#include "naowalk/lcm_io/log_reader.hpp"
#include "naowalk/lipm/walk_plan.hpp"
#include "naowalk/render/camera.hpp"
#include "naowalk/render/walk_video.hpp"
#include "naowalk/model/standing_pose.hpp"
#include "naowalk/model/urdf_kinematics.hpp"
#include "naowalk/model/urdf_model.hpp"
#include "naowalk/stability_t.hpp"
#include "naowalk/walk_params_t.hpp"
#include "naowalk/walk_state_t.hpp"
#include "video_options.hpp"

namespace naowalk::app {

namespace {

constexpr std::string_view kDefaultUrdf = "urdf/nao.urdf";

struct RenderCommandOptions {
  std::string log;
  VideoFlags video;
  std::string urdf;
};

// The log's messages that a re-render needs.
struct WalkLog {
  naowalk::walk_params_t params;
  std::vector<naowalk::walk_state_t> states;
  std::unordered_map<std::int64_t, naowalk::stability_t> stability_by_utime;
};

// Reads and decodes the log; every problem with it is an InputError naming the file.
WalkLog ReadWalkLog(const std::string& path) {
  try {
    const lcm_io::LogContents log = lcm_io::ReadLog(path, lcm_io::TruncatedTail::kIgnore);
    if (log.truncated_bytes > 0) {
      std::cerr << "naowalk: note: " << path << " ends inside an event; its last "
                << log.truncated_bytes << " bytes are ignored\n";
    }
    WalkLog walk;
    walk.states = lcm_io::DecodeChannel<naowalk::walk_state_t>(log, lcm_io::kStateChannel);
    if (walk.states.empty()) {
      throw InputError(path + " has no walk_state_t messages on " +
                       std::string(lcm_io::kStateChannel) + ": nothing to render");
    }
    const auto params = lcm_io::DecodeChannel<naowalk::walk_params_t>(log, lcm_io::kParamsChannel);
    if (params.empty()) {
      throw InputError(path + " has no walk_params_t message on " +
                       std::string(lcm_io::kParamsChannel) +
                       ": the planned footprints are unknown");
    }
    walk.params = params.front();
    for (naowalk::stability_t& s :
         lcm_io::DecodeChannel<naowalk::stability_t>(log, lcm_io::kStabilityChannel)) {
      walk.stability_by_utime.insert_or_assign(s.utime, std::move(s));
    }
    return walk;
  } catch (const lcm_io::LogError& e) {
    throw InputError(e.what());
  }
}

// The walk's plan from the logged parameters (paper §2).
lipm::WalkPlan PlanOf(const naowalk::walk_params_t& p, const std::string& log) {
  lipm::WalkParams params;
  params.sx = p.sx;
  params.sy = p.sy;
  params.ts = p.ts;
  params.td = p.td;
  params.zc = p.zc;
  params.zm = p.zm;
  params.y_off = p.y_off;
  params.g = p.g;
  params.steps = p.steps;
  try {
    return lipm::WalkPlan(params);
  } catch (const InputError& e) {
    throw InputError(log + ": walk_params_t: " + e.what());
  }
}

// The model named by --urdf, else by the log's walk parameters, else the project's NAO.
model::UrdfModel LoadModel(const std::string& flag, const std::string& logged) {
  if (!flag.empty()) return model::LoadUrdfModel(flag);
  const std::string path = logged.empty() ? std::string(kDefaultUrdf) : logged;
  try {
    return model::LoadUrdfModel(path);
  } catch (const InputError& e) {
    throw InputError(std::string(e.what()) + " (the log's robot model; choose one with --urdf)");
  }
}

// Places the robot of a log: joint angles from walk_state_t messages, the rest of the joints at
// the neutral pose, world link poses by forward kinematics from the torso pose.
class LoggedRobot {
 public:
  explicit LoggedRobot(const model::UrdfModel& model)
      : model_(model),
        q_(model.joints.size(), 0.0),
        torso_(model.LinkIndex("torso")),
        soles_{model.LinkIndex("l_sole"), model.LinkIndex("r_sole")} {
    for (const auto& [name, angle] : model::kNeutralUpperBody) {
      const int j = model.FindJoint(name);
      if (j >= 0) q_[static_cast<std::size_t>(j)] = angle;
    }
  }

  // World poses of every link (UrdfModel::links order) in state's cycle.
  void LinkPoses(const naowalk::walk_state_t& state, std::vector<Iso3>& X_W_links) {
    RequireInput(state.num_joints == static_cast<int>(state.joint_names.size()) &&
                     state.q_measured.size() == state.joint_names.size(),
                 "walk_state_t q_measured count", "num_joints", state.num_joints);
    if (state.joint_names != joint_names_) {
      joint_names_ = state.joint_names;
      joint_index_.clear();
      for (const std::string& name : joint_names_) joint_index_.push_back(model_.JointIndex(name));
    }
    for (std::size_t i = 0; i < joint_index_.size(); ++i) {
      RequireFinite("walk_state_t q_measured", state.q_measured[i]);
      q_[static_cast<std::size_t>(joint_index_[i])] = state.q_measured[i];
    }
    model::LinkPoses(model_, Iso3::Identity(), q_, X_W_links);
    // Poses relative to the root so far; the root is then placed so the torso is at X_W_torso.
    const Iso3 X_W_root = TorsoPose(state) * X_W_links[static_cast<std::size_t>(torso_)].inverse();
    for (Iso3& X : X_W_links) X = X_W_root * X;
  }

  // The world pose of a foot's sole frame among link poses X_W_links.
  const Iso3& Sole(const std::vector<Iso3>& X_W_links, Foot foot) const {
    return X_W_links[static_cast<std::size_t>(soles_[foot == Foot::kLeft ? 0 : 1])];
  }

 private:
  // The logged torso pose in the world (p_W_torso, q_W_torso as w, x, y, z).
  static Iso3 TorsoPose(const naowalk::walk_state_t& state) {
    for (const double v : state.p_W_torso) RequireFinite("walk_state_t p_W_torso", v);
    for (const double v : state.q_W_torso) RequireFinite("walk_state_t q_W_torso", v);
    const Quat q(state.q_W_torso[0], state.q_W_torso[1], state.q_W_torso[2], state.q_W_torso[3]);
    RequireInput(q.norm() > 0.5 && q.norm() < 1.5, "walk_state_t q_W_torso norm", "about 1",
                 q.norm());
    Iso3 X_W_torso = Iso3::Identity();
    X_W_torso.linear() = q.normalized().toRotationMatrix();
    X_W_torso.translation() = Vec3(state.p_W_torso[0], state.p_W_torso[1], state.p_W_torso[2]);
    return X_W_torso;
  }

  const model::UrdfModel& model_;
  std::vector<double> q_;  // rad, one per model joint
  int torso_;
  std::array<int, 2> soles_;
  std::vector<std::string> joint_names_;  // the names of the last message
  std::vector<int> joint_index_;          // model joint of each of them
};

// The foot of a logged FOOT_* value (walk_state_t and stability_t share them).
Foot FootOf(std::int8_t foot) {
  return foot == naowalk::walk_state_t::FOOT_RIGHT ? Foot::kRight : Foot::kLeft;
}

// The plan's world frame placed on the floor under the robot's first logged stance: the origin
// at the midpoint of the two soles, x along their mean heading. The plan starts there (its two
// start soles at (0, +-sy)), so the footprints show where the open-loop walk puts the feet.
Iso3 PlanFrame(const Iso3& X_W_lsole, const Iso3& X_W_rsole) {
  const Vec3 heading = X_W_lsole.linear().col(0) + X_W_rsole.linear().col(0);
  Iso3 X_W_plan = Iso3::Identity();
  X_W_plan.linear() =
      Eigen::AngleAxisd(std::atan2(heading.y(), heading.x()), Vec3::UnitZ()).toRotationMatrix();
  const Vec3 mid = 0.5 * (X_W_lsole.translation() + X_W_rsole.translation());
  X_W_plan.translation() = Vec3(mid.x(), mid.y(), 0.0);
  return X_W_plan;
}

// The stability overlay of one cycle; none when the cycle was not measured.
std::optional<render::FrameStability> StabilityOf(const naowalk::stability_t& s,
                                                  const LoggedRobot& robot,
                                                  const std::vector<Iso3>& X_W_links) {
  if (s.status == naowalk::stability_t::STATUS_NOT_MEASURED) return std::nullopt;
  render::FrameStability frame;
  frame.X_W_S = robot.Sole(X_W_links, FootOf(s.support_foot));
  for (const std::vector<double>& v : s.aos_S) frame.aos_S.emplace_back(v[0], v[1]);
  if (s.status != naowalk::stability_t::STATUS_NO_CONTACT) {
    frame.cop_S = Vec2(s.cop_S[0], s.cop_S[1]);
  }
  frame.margin = s.margin;
  frame.cop_gt_S = Vec2(s.cop_gt_S[0], s.cop_gt_S[1]);
  frame.margin_gt = s.margin_gt;
  return frame;
}

void RunRender(const RenderCommandOptions& options) {
  if (!options.video.Wanted()) {
    throw InputError("render needs an output: --video FILE.mp4 and/or --frames DIR");
  }
  const WalkLog walk = ReadWalkLog(options.log);
  const lipm::WalkPlan plan = PlanOf(walk.params, options.log);
  const model::UrdfModel model = LoadModel(options.urdf, walk.params.urdf);
  LoggedRobot robot(model);

  const double period = std::isfinite(walk.params.control_period) && walk.params.control_period > 0.0
                            ? walk.params.control_period
                            : render::WalkVideoOptions{}.stream_period;
  const render::WalkVideoOptions video_options = ToWalkVideoOptions(options.video, period);
  const std::unique_ptr<render::WalkVideo> video = OpenWalkVideo(video_options);

  std::vector<Iso3> X_W_links;
  robot.LinkPoses(walk.states.front(), X_W_links);
  const Iso3 X_W_plan =
      PlanFrame(robot.Sole(X_W_links, Foot::kLeft), robot.Sole(X_W_links, Foot::kRight));
  std::vector<render::PlannedFootprint> footprints;
  for (const lipm::Footstep& step : plan.Footsteps()) {
    footprints.push_back({step.foot, X_W_plan * Eigen::Translation3d(step.p_W)});
  }

  for (const naowalk::walk_state_t& state : walk.states) {
    const double t = 1e-6 * static_cast<double>(state.utime);
    if (video->FramesDue(t) == 0) continue;
    robot.LinkPoses(state, X_W_links);
    render::WalkFrame frame;
    frame.t = t;
    frame.step = state.step;
    frame.step_count = plan.StepCount();
    frame.support = FootOf(state.support_foot);
    frame.p_W_torso = X_W_links[static_cast<std::size_t>(model.LinkIndex("torso"))].translation();
    frame.footprints = footprints;
    const auto found = walk.stability_by_utime.find(state.utime);
    if (found != walk.stability_by_utime.end()) {
      frame.stability = StabilityOf(found->second, robot, X_W_links);
    }
    video->AddFrame(model, X_W_links, frame);
  }
  video->Close();
  const double duration = 1e-6 * static_cast<double>(walk.states.back().utime -
                                                      walk.states.front().utime);
  std::printf("render: %d frames at %g fps (%dx%d, %s camera) of %.2f s of walk%s%s%s%s\n",
              video->frames_written(), video_options.fps, video_options.width,
              video_options.height, render::Name(video_options.camera.mode), duration,
              video_options.video_path.empty() ? "" : " -> ", video_options.video_path.c_str(),
              video_options.frames_dir.empty() ? "" : " -> ", video_options.frames_dir.c_str());
}

}  // namespace

void RegisterRenderCommand(CLI::App& root, int& exit_code) {
  CLI::App* cmd = root.add_subcommand(
      "render",
      "Re-render a finished walk from its LCM log without simulating it again: the robot from "
      "the logged leg angles and torso pose, the planned footprints, the area of support, the "
      "measured (red disc) and ground-truth (blue ring) CoP, and time, step and margins.");
  auto options = std::make_shared<RenderCommandOptions>();
  cmd->add_option("--log", options->log, "The walk's LCM log (naowalk walk --log)")
      ->required()
      ->type_name("FILE.lcmlog");
  AddVideoOptions(*cmd, options->video);
  cmd->add_option("--urdf", options->urdf,
                  "Robot model (default: the log's, else " + std::string(kDefaultUrdf) + ")")
      ->type_name("FILE");
  cmd->callback([options, &exit_code] {
    RunRender(*options);
    exit_code = kExitOk;
  });
}

}  // namespace naowalk::app
