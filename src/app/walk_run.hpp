#pragma once
// One simulated walk: the NAO stands in pose B, the 50 Hz controller walks the plan, every cycle
// goes out over LCM (log file, and live when asked) and optionally into a video; the walk ends
// after the plan (then holds pose B), at a fall, or at SIGINT.

#include <csignal>
#include <optional>
#include <string>

#include "naowalk/control/balance_options.hpp"
#include "naowalk/control/controller_options.hpp"
#include "naowalk/lipm/walk_params.hpp"
#include "naowalk/render/walk_video.hpp"
#include "naowalk/sim/nao_sim.hpp"
#include "walk_summary.hpp"

namespace naowalk::app {

// Which controller walks: the paper's open-loop LIPM walk (§3.1), or the closed-loop balance walk.
enum class ControllerKind { kPaper, kBalance };

// The plan and the controller of a run (the simulation's settings are sim::SimOptions).
struct RunSettings {
  ControllerKind kind = ControllerKind::kPaper;
  lipm::WalkParams walk;                  // the paper's walk
  control::ControllerOptions controller;  // IK, speed fraction, measuring (both controllers)
  control::BalanceOptions balance;        // the balance walk
};

struct WalkOutputs {
  std::string log_path = "out/walk.lcmlog";       // LCM event log, simulated-time stamps
  std::string lcm_url;                            // also publish live here when not empty
  bool realtime = false;                          // pace the simulation to the wall clock
  bool progress = false;                          // a progress line on stderr
  std::optional<render::WalkVideoOptions> video;  // MP4 and/or PNG frames
};

// Time the robot stands in pose B before the walk and after it (not logged), s.
inline constexpr double kHoldS = 0.5;

// Runs the walk. Throws InputError for an unreachable plan or bad settings before anything is
// simulated. stop is polled once per cycle (set by a SIGINT handler). sim_options.pushes are in
// walk time (0 at the walk's first cycle).
WalkSummary RunWalk(const RunSettings& run, const sim::SimOptions& sim_options,
                    const WalkOutputs& outputs, const volatile std::sig_atomic_t& stop);

}  // namespace naowalk::app
