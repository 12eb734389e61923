#pragma once
// What the closed-loop walk is asked to do: a body velocity, and a script of such commands, each
// held for a number of steps, after which the robot stops.

#include <string_view>
#include <vector>

namespace naowalk::control {

// Body velocity in the walking body's own frame: forward, leftward, turning left.
struct WalkCommand {
  double vx = 0.0;     // m/s
  double vy = 0.0;     // m/s
  double omega = 0.0;  // rad/s
};

// The largest command the balance walk takes: about the fastest NAO walks on the real robot
// (forward 0.22-0.30 m/s, sideways about 0.2 m/s; turning 0.5-2 rad/s, here capped lower because
// the per-step turn is limited by HipYawPitch's range over 0.25 s steps).
struct CommandLimits {
  double vx_forward = 0.30;   // m/s
  double vx_backward = 0.10;  // m/s
  double vy = 0.20;           // m/s, either side
  double omega = 1.0;         // rad/s, either way
};

// One part of a scripted walk: `steps` steps at `command`.
struct CommandSegment {
  int steps = 0;
  WalkCommand command;
};

// Throws InputError naming `what` (e.g. "--vx" or "command 2 vx") for a non-finite value or one
// beyond limits.
void Validate(const WalkCommand& command, const CommandLimits& limits, std::string_view what);

// Throws InputError for an empty script, a segment with steps outside [1, 1000], more than 10000
// steps in all, or a command beyond limits (named by its 1-based segment number).
void Validate(const std::vector<CommandSegment>& script, const CommandLimits& limits);

}  // namespace naowalk::control
