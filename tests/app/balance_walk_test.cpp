// End-to-end checks of `naowalk walk --controller balance` (the built executable): it walks
// forward, turns and survives a push on both robot profiles, logs its model, estimates and
// feedback next to the truth, and refuses bad commands. Tag [walk].
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include "naowalk/balance_state_t.hpp"
#include "naowalk/common/types.hpp"
#include "naowalk/lcm_io/channels.hpp"
#include "naowalk/lcm_io/log_reader.hpp"
#include "naowalk/render/colour.hpp"
#include "naowalk/render/image.hpp"
#include "naowalk/sim_truth_t.hpp"
#include "naowalk/walk_params_t.hpp"
#include "naowalk/walk_state_t.hpp"
#include "walk_test_support.hpp"

namespace {

using naowalk::testing::JsonNumber;
using naowalk::testing::Naowalk;
using naowalk::testing::ReadText;
using naowalk::testing::Run;
using naowalk::testing::TempDir;
using naowalk::testing::WalkArgs;

std::string Balance(const TempDir& dir, const std::string& extra) {
  return WalkArgs(dir, "--controller balance --timing off " + extra);
}

// The yaw of a logged quaternion (w, x, y, z), rad.
double Yaw(const double* q) {
  return std::atan2(2.0 * (q[0] * q[3] + q[1] * q[2]), 1.0 - 2.0 * (q[2] * q[2] + q[3] * q[3]));
}

// The torso's heading in the world from a truth message, rad.
double Heading(const naowalk::sim_truth_t& t) { return Yaw(t.q_W_torso); }

TEST_CASE(
    "Balance walk forward on both robots: no fall, the distance commanded, estimates logged "
    "next to the truth",
    "[walk]") {
  for (const std::string robot : {"nao", "ideal"}) {
    TempDir dir("balance-forward-" + robot);
    const Run run = Naowalk(dir, Balance(dir, "--robot " + robot + " --vx 0.15 --steps 10"));
    INFO(robot << ": " << run.err);
    REQUIRE(run.exit_code == 0);
    const std::string summary = ReadText(dir.File("summary.json"));
    CHECK(summary.find("\"controller\": \"balance\"") != std::string::npos);
    CHECK(JsonNumber(summary, "fell") == 0.0);
    CHECK(JsonNumber(summary, "steps_completed") == 11);  // ten steps and the closing one
    const double planned = JsonNumber(summary, "path_end_x_m");
    CHECK(planned > 0.2);
    CHECK(JsonNumber(summary, "distance_m") > 0.7 * planned);
    CHECK(JsonNumber(summary, "path_error_m") < 0.1);
    CHECK(JsonNumber(summary, "speed_mps") > 0.07);

    using namespace naowalk::lcm_io;
    const LogContents log = ReadLog(dir.File("walk.lcmlog"));
    const auto balance = DecodeChannel<naowalk::balance_state_t>(log, kBalanceChannel);
    const auto states = DecodeChannel<naowalk::walk_state_t>(log, kStateChannel);
    const auto truth = DecodeChannel<naowalk::sim_truth_t>(log, kTruthChannel);
    REQUIRE(balance.size() == states.size());
    REQUIRE(balance.size() == truth.size());
    // The estimated torso follows the true one within a few cm (never equal: it comes from the
    // encoders and the IMU), each seen from its support sole (the estimate's sole is where the
    // plan put it, the truth's where it lies), and the logged truth is the truth channel's.
    const auto from_sole = [](double x, double y, double sole_x, double sole_y, double yaw) {
      const double c = std::cos(yaw), s = std::sin(yaw);
      return naowalk::Vec2(c * (x - sole_x) + s * (y - sole_y),
                           -s * (x - sole_x) + c * (y - sole_y));
    };
    double error_sum = 0.0, largest = 0.0;
    for (std::size_t i = 0; i < balance.size(); ++i) {
      CHECK(balance[i].utime == truth[i].utime);
      CHECK(balance[i].com_true_W[0] == truth[i].com_W[0]);
      const naowalk::balance_state_t& b = balance[i];
      const naowalk::sim_truth_t& t = truth[i];
      const int foot = states[i].support_foot;
      const double sole_yaw = Yaw(t.q_W_sole[foot]);
      const naowalk::Vec2 estimated = from_sole(b.torso_estimate_W[0], b.torso_estimate_W[1],
                                                b.support_W[0], b.support_W[1], b.support_W[2]);
      const naowalk::Vec2 true_torso = from_sole(
          t.p_W_torso[0], t.p_W_torso[1], t.p_W_sole[foot][0], t.p_W_sole[foot][1], sole_yaw);
      const double error = (estimated - true_torso).norm();
      error_sum += error;
      largest = std::max(largest, error);
    }
    const double mean = error_sum / static_cast<double>(balance.size());
    INFO("torso estimate against the truth: mean " << mean << " m, largest " << largest << " m");
    CHECK(mean < 0.03);
    CHECK(mean > 1e-5);
    // Footsteps are planned ahead while walking.
    CHECK(std::any_of(balance.begin(), balance.end(),
                      [](const naowalk::balance_state_t& b) { return b.num_planned >= 3; }));
    // Each new support sole is placed from the last one where the encoders put the landed sole:
    // seen from the old sole (the plan's heading for it against its true one), the step is the
    // true soles' step within the drives' play (nao) or exactly. The heading itself drifts: the
    // support sole turns on the floor under the swing, which the encoders cannot see.
    int exchanges = 0;
    double worst = 0.0, heading_drift = 0.0;
    for (std::size_t i = 1; i < balance.size(); ++i) {
      const double* now = balance[i].support_W;
      const double* before = balance[i - 1].support_W;
      if (now[0] == before[0] && now[1] == before[1] && now[2] == before[2]) continue;
      ++exchanges;
      const int foot = states[i].support_foot, other = states[i - 1].support_foot;
      const double true_yaw = Yaw(truth[i].q_W_sole[other]);
      const naowalk::Vec2 step = from_sole(now[0], now[1], before[0], before[1], before[2]);
      const naowalk::Vec2 true_step =
          from_sole(truth[i].p_W_sole[foot][0], truth[i].p_W_sole[foot][1],
                    truth[i].p_W_sole[other][0], truth[i].p_W_sole[other][1], true_yaw);
      worst = std::max(worst, (step - true_step).norm());
      heading_drift =
          std::max(heading_drift, std::abs(std::remainder(before[2] - true_yaw, 2 * M_PI)));
    }
    INFO("steps placed against the true soles: largest error " << worst << " m, heading drift "
                                                               << heading_drift << " rad");
    CHECK(exchanges == 11);
    CHECK(worst < (robot == "nao" ? 0.005 : 0.002));
    CHECK(heading_drift < (robot == "nao" ? 0.1 : 0.02));
  }
}

TEST_CASE("Balance walk forward at 0.3 m/s on both robots: 12 steps, no fall, above 0.22 m/s",
          "[walk]") {
  // The ramps from rest (3 steps) and back (2) included: 0.243 m/s (nao) and 0.255 m/s (ideal).
  for (const std::string robot : {"nao", "ideal"}) {
    TempDir dir("balance-fast-" + robot);
    const Run run = Naowalk(dir, Balance(dir, "--robot " + robot + " --vx 0.3 --steps 12"));
    INFO(robot << ": " << run.err);
    REQUIRE(run.exit_code == 0);
    const std::string summary = ReadText(dir.File("summary.json"));
    CHECK(JsonNumber(summary, "fell") == 0.0);
    CHECK(JsonNumber(summary, "steps_completed") == 13);
    CHECK(JsonNumber(summary, "speed_mps") > 0.22);
  }
}

TEST_CASE("Balance walk starts from rest without the paper's sideways velocity jump", "[walk]") {
  TempDir dir("balance-start");
  REQUIRE(Naowalk(dir, Balance(dir, "--robot ideal --vx 0.1 --steps 4")).exit_code == 0);
  using namespace naowalk::lcm_io;
  const auto balance =
      DecodeChannel<naowalk::balance_state_t>(ReadLog(dir.File("walk.lcmlog")), kBalanceChannel);
  REQUIRE(balance.size() > 20);
  // The model's velocity changes smoothly from zero: at most 0.05 m/s between 20 ms cycles (the
  // paper's first step jumps to about 0.38 m/s sideways at once).
  double v_previous = 0.0, largest_change = 0.0;
  for (const naowalk::balance_state_t& b : balance) {
    const double v = std::hypot(b.com_velocity_model_W[0], b.com_velocity_model_W[1]);
    largest_change = std::max(largest_change, std::abs(v - v_previous));
    v_previous = v;
  }
  CHECK(std::hypot(balance.front().com_velocity_model_W[0],
                   balance.front().com_velocity_model_W[1]) < 0.01);
  CHECK(largest_change < 0.05);
}

TEST_CASE("Balance walk at --rate 100: a cycle every 10 ms, logged as such, and it walks",
          "[walk]") {
  TempDir dir("balance-rate");
  const Run run = Naowalk(dir, Balance(dir, "--robot ideal --rate 100 --vx 0.15 --steps 6"));
  INFO(run.err);
  REQUIRE(run.exit_code == 0);
  using namespace naowalk::lcm_io;
  const LogContents log = ReadLog(dir.File("walk.lcmlog"));
  const auto params = DecodeChannel<naowalk::walk_params_t>(log, kParamsChannel);
  REQUIRE(params.size() == 1);
  CHECK(params.front().control_period == 0.01);
  const auto states = DecodeChannel<naowalk::walk_state_t>(log, kStateChannel);
  REQUIRE(states.size() > 100);
  for (std::size_t i = 1; i < states.size(); ++i) {
    CHECK(states[i].utime - states[i - 1].utime == 10000);
  }
  const std::string summary = ReadText(dir.File("summary.json"));
  CHECK(JsonNumber(summary, "fell") == 0.0);
  CHECK(JsonNumber(summary, "cycles") == static_cast<double>(states.size()));
}

TEST_CASE("Balance walk turns on the spot as commanded", "[walk]") {
  TempDir dir("balance-turn");
  const Run run = Naowalk(dir, Balance(dir, "--robot ideal --vx 0 --omega 0.4 --steps 10"));
  INFO(run.err);
  REQUIRE(run.exit_code == 0);
  const std::string summary = ReadText(dir.File("summary.json"));
  const double commanded = JsonNumber(summary, "path_end_yaw_rad");
  CHECK(commanded > 0.6);
  using namespace naowalk::lcm_io;
  const auto truth =
      DecodeChannel<naowalk::sim_truth_t>(ReadLog(dir.File("walk.lcmlog")), kTruthChannel);
  const double turned = std::remainder(Heading(truth.back()) - Heading(truth.front()), 2 * M_PI);
  INFO("turned " << turned << " rad of " << commanded);
  CHECK(turned > 0.7 * commanded);
  CHECK(turned < 1.3 * commanded);
}

TEST_CASE("A sole that lands short is not made up for by one long stride", "[walk]") {
  // The nao at 0.3 m/s lands short of its plan (and falls): each landing is still sent at most
  // max_forward (8 cm) ahead of the support sole as placed, before the capture-point shift;
  // without the limit it was sent 14-20 cm ahead of a sole that had landed 6-7 cm short.
  TempDir dir("balance-stride");
  const Run run = Naowalk(dir, Balance(dir, "--robot nao --vx 0.3 --steps 20"));
  INFO(run.err);
  REQUIRE((run.exit_code == 0 || run.exit_code == 1));
  using namespace naowalk::lcm_io;
  const auto balance =
      DecodeChannel<naowalk::balance_state_t>(ReadLog(dir.File("walk.lcmlog")), kBalanceChannel);
  REQUIRE(balance.size() > 100);
  double longest = 0.0;
  for (const naowalk::balance_state_t& b : balance) {
    // The landing before its shift, along the support sole's heading.
    const double dx = b.landing_W[0] - b.step_shift_W[0] - b.support_W[0];
    const double dy = b.landing_W[1] - b.step_shift_W[1] - b.support_W[1];
    longest = std::max(longest, std::cos(b.support_W[2]) * dx + std::sin(b.support_W[2]) * dy);
  }
  CHECK(longest > 0.06);  // it did take long strides
  CHECK(longest <= 0.08 + 1e-9);
}

TEST_CASE(
    "A push at the torso: logged on the truth channel, survived with feedback, and it "
    "topples the walk without it",
    "[walk]") {
  // 2.25 N s forward over 0.1 s during a single support of the walk at 0.15 m/s.
  const std::string push = "--robot ideal --vx 0.15 --steps 14 --push 2.65:22.5,0";
  TempDir on("balance-push-on");
  const Run with = Naowalk(on, Balance(on, push));
  INFO(with.err);
  CHECK(with.exit_code == 0);
  TempDir off("balance-push-off");
  CHECK(Naowalk(off, Balance(off, push + " --feedback off")).exit_code == 1);

  using namespace naowalk::lcm_io;
  const auto truth =
      DecodeChannel<naowalk::sim_truth_t>(ReadLog(on.File("walk.lcmlog")), kTruthChannel);
  REQUIRE(!truth.empty());
  const std::int64_t start = truth.front().utime;
  int pushed = 0;
  for (const naowalk::sim_truth_t& t : truth) {
    const double walk_t = 1e-6 * static_cast<double>(t.utime - start);
    const bool during = walk_t >= 2.65 && walk_t < 2.75 - 1e-9;
    CHECK(t.push_force_W[0] == (during ? 22.5 : 0.0));
    CHECK(t.push_force_W[1] == 0.0);
    pushed += during ? 1 : 0;
  }
  CHECK(pushed == 5);  // 0.1 s of 20 ms cycles
}

// Pixels of the push arrow's colour in a PNG frame.
int PushPixels(const std::string& png) {
  const naowalk::render::Image image = naowalk::testing::ReadPng(png);
  const naowalk::render::Rgba c = naowalk::render::palette::kPush;
  int count = 0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const auto p = image.Pixel(x, y);
      count += std::abs(p[0] - 255.0 * c.r) <= 3.0 && std::abs(p[1] - 255.0 * c.g) <= 3.0 &&
                       std::abs(p[2] - 255.0 * c.b) <= 3.0
                   ? 1
                   : 0;
    }
  }
  return count;
}

TEST_CASE(
    "A balance walk's video draws the push and the soles it placed, and naowalk render of its "
    "log draws the same frames",
    "[walk]") {
  TempDir dir("balance-push-video");
  const std::string frames = " --fps 10 --width 160 --height 120 --camera top";
  const Run walk = Naowalk(dir, Balance(dir,
                                        "--robot ideal --vx 0.15 --steps 4 --push 1.6:20,0 "
                                        "--frames '" +
                                            dir.File("live") + "'" + frames));
  INFO(walk.err);
  REQUIRE(walk.exit_code == 0);
  const Run render = Naowalk(dir, "render --log '" + dir.File("walk.lcmlog") + "' --frames '" +
                                      dir.File("again") + "'" + frames);
  INFO(render.err);
  REQUIRE(render.exit_code == 0);
  int count = 0, with_push = 0;
  for (int k = 0;; ++k) {
    char name[32];
    std::snprintf(name, sizeof(name), "/frame_%06d.png", k);
    const std::string live = dir.File("live") + name;
    if (!std::filesystem::exists(live)) break;
    ++count;
    CAPTURE(k);
    CHECK(naowalk::testing::ReadBytes(live) ==
          naowalk::testing::ReadBytes(dir.File("again") + name));
    with_push += PushPixels(live) > 20 ? 1 : 0;
  }
  CHECK(count > 20);
  // The push lasts 0.1 s: one or two of the frames 0.1 s apart show it.
  CHECK(with_push >= 1);
  CHECK(with_push <= 2);
}

TEST_CASE("A [[command]] script in --config walks a path: forward, a turn, forward", "[walk]") {
  TempDir dir("balance-script");
  {
    std::ofstream config(dir.File("path.toml"));
    config << "controller = \"balance\"\nrobot = \"ideal\"\n"
              "[[command]]\nsteps = 4\nvx = 0.1\n"
              "[[command]]\nsteps = 6\nomega = 0.5236\n"
              "[[command]]\nsteps = 4\nvx = 0.1\n";
  }
  const Run run = Naowalk(dir, WalkArgs(dir, "--config '" + dir.File("path.toml") + "'"));
  INFO(run.err);
  REQUIRE(run.exit_code == 0);
  const std::string summary = ReadText(dir.File("summary.json"));
  CHECK(JsonNumber(summary, "steps_planned") == 15);
  CHECK(JsonNumber(summary, "path_end_yaw_rad") > 0.5);
  CHECK(JsonNumber(summary, "path_end_y_m") > 0.02);  // the second leg goes left
  CHECK(JsonNumber(summary, "path_error_m") < 0.1);
}

TEST_CASE("A [balance] table in --config sets the settings by name; bad keys and values refused",
          "[walk]") {
  TempDir dir("balance-settings");
  const auto write = [&](const std::string& name, const std::string& text) {
    std::ofstream(dir.File(name)) << "controller = \"balance\"\nrobot = \"ideal\"\nsteps = 2\n"
                                  << text;
    return "--timing off --config '" + dir.File(name) + "'";
  };
  // The gyro's gains at 0: no ankle feedback in the log, where the defaults give some.
  const auto largest_feedback = [&](const std::string& args) {
    const Run run = Naowalk(dir, WalkArgs(dir, args));
    INFO(run.err);
    REQUIRE(run.exit_code == 0);
    using namespace naowalk::lcm_io;
    double largest = 0.0;
    for (const auto& b : DecodeChannel<naowalk::balance_state_t>(ReadLog(dir.File("walk.lcmlog")),
                                                                 kBalanceChannel)) {
      largest =
          std::max({largest, std::abs(b.ankle_pitch_feedback), std::abs(b.ankle_roll_feedback)});
    }
    return largest;
  };
  CHECK(largest_feedback(write("default.toml", "")) > 1e-4);
  CHECK(largest_feedback(write("off.toml",
                               "[balance]\ngyro_pitch_gain = 0\n"
                               "gyro_roll_gain = 0.0\n")) == 0.0);

  // The forward command's ramp: from rest by step_change_vx per step, so the commands of a walk
  // at 0.3 m/s are the multiples of it up to 0.3.
  const auto forward_commands = [&](const std::string& args) {
    const Run run = Naowalk(dir, WalkArgs(dir, args + " --vx 0.3 --steps 6"));
    INFO(run.err);
    REQUIRE(run.exit_code == 0);
    using namespace naowalk::lcm_io;
    std::set<double> commands;
    for (const auto& b : DecodeChannel<naowalk::balance_state_t>(ReadLog(dir.File("walk.lcmlog")),
                                                                 kBalanceChannel)) {
      commands.insert(std::round(b.command[0] * 1000.0) / 1000.0);
    }
    return commands;
  };
  CHECK(forward_commands(write("ramp.toml", "")) == std::set<double>{0.1, 0.2, 0.3});
  CHECK(forward_commands(write("slow-ramp.toml", "[balance]\nstep_change_vx = 0.15\n")) ==
        std::set<double>{0.15, 0.3});

  const Run unknown =
      Naowalk(dir, WalkArgs(dir, write("unknown.toml", "[balance]\nstep_gian = 1\n")));
  CHECK(unknown.exit_code == 2);
  CHECK(unknown.err.find(dir.File("unknown.toml") + ":5: [balance] unknown key 'step_gian'") !=
        std::string::npos);
  CHECK(std::count(unknown.err.begin(), unknown.err.end(), '\n') == 1);

  const naowalk::testing::RefusedWalk cases[] = {
      {write("range.toml", "[balance]\nstep_gain = 5.0\n"),
       "[balance] step_gain: step gain must be in [0, 3], got 5"},
      {write("double.toml", "[balance]\ndouble_support_s = 0.2\n"),
       "[balance] double_support_s: double support must be in [0, 0.125]"},
      {write("width.toml", "[balance]\nmin_width = 0.2\n"),
       "[balance] min_width: min width must be in (0, 2 half width], got 0.2"},
      {write("ramp-range.toml", "[balance]\nstep_change_omega = 0\n"),
       "[balance] step_change_omega: step change omega must be in [0.001, 5]"},
      {write("type.toml", "[balance]\ntouchdown_load = \"half\"\n"),
       "[balance] touchdown_load must be a number, got string"},
      {"--controller balance --balance step_gain", "--balance must be KEY=VALUE"},
  };
  naowalk::testing::CheckRefused(dir, cases);
}

TEST_CASE("Bad balance commands: one line naming the problem, exit 2", "[walk]") {
  TempDir dir("balance-bad");
  const naowalk::testing::RefusedWalk cases[] = {
      {"--controller balance --vx 0.5", "--vx must be in [-0.1, 0.3] m/s, got 0.5"},
      {"--controller balance --vy -0.3", "--vy must be in [-0.2, 0.2] m/s"},
      {"--controller balance --omega nan", "--omega must be finite"},
      {"--controller balance --command 4:0.1,0", "--command must be STEPS:VX,VY,OMEGA"},
      {"--controller balance --command 0:0.1,0,0", "command 1 steps must be in [1, 1000]"},
      {"--controller balance --command 3:0,0,2", "command 1 omega must be in [-1, 1] rad/s"},
      {"--controller balance --rate 70", "--rate must be 50 or 100 Hz, got 70"},
      {"--controller balance --step-period 0.1", "step period must be in [0.15, 2]"},
      {"--controller sideways", "--controller must be paper or balance, got 'sideways'"},
      {"--vx 0.2", "--vx needs --controller balance"},
      {"--push 1.0", "--push must be T:FX,FY[:DURATION]"},
      {"--push 1.0:5,x", "--push must be T:FX,FY[:DURATION]"},
      {"--push -1:5,0", "--push time must be >= 0 s"},
      {"--push 1:5,0:9", "--push duration must be in (0, 5] s"},
      {"--push 1:500,0", "--push force must be at most 200 N"},
  };
  naowalk::testing::CheckRefused(dir, cases);
}

TEST_CASE("The nao's balance walk takes the nao's own settings, the ideal robot the defaults",
          "[walk]") {
  // The log of a 2-step balance walk with `extra` flags.
  const auto log_of = [](const std::string& name, const std::string& extra) {
    TempDir dir("balance-robot-" + name);
    const Run run = Naowalk(dir, Balance(dir, "--steps 2 " + extra));
    INFO(run.err);
    REQUIRE(run.exit_code == 0);
    return ReadText(dir.File("walk.lcmlog"));
  };
  const std::string nao_settings =
      "--balance step_height=0.025 --balance half_width=0.06 --balance double_support_s=0.02 "
      "--balance touchdown_load=0.2 --balance earliest_touchdown=0.6";
  const std::string nao = log_of("nao", "--robot nao");
  REQUIRE(nao.size() > 10000);
  CHECK(nao == log_of("nao-given", "--robot nao " + nao_settings));
  CHECK(nao != log_of("nao-default-width", "--robot nao --balance half_width=0.05"));
  const std::string ideal = log_of("ideal", "--robot ideal");
  CHECK(ideal == log_of("ideal-given", "--robot ideal --balance half_width=0.05"));
  CHECK(ideal != log_of("ideal-nao-settings", "--robot ideal " + nao_settings));
}

}  // namespace
