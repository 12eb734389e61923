#include "naowalk/control/walk_command.hpp"

#include <cstdio>
#include <string>

#include "naowalk/common/error.hpp"

namespace naowalk::control {

namespace {

void RequireWithin(std::string_view what, const char* axis, double value, double low, double high,
                   const char* unit) {
  const std::string name = std::string(what) + axis;
  RequireFinite(name, value);
  char range[64];
  std::snprintf(range, sizeof range, "in [%g, %g] %s", low, high, unit);
  RequireInput(value >= low && value <= high, name, range, value);
}

}  // namespace

void Validate(const WalkCommand& command, const CommandLimits& limits, std::string_view what) {
  RequireWithin(what, "vx", command.vx, -limits.vx_backward, limits.vx_forward, "m/s");
  RequireWithin(what, "vy", command.vy, -limits.vy, limits.vy, "m/s");
  RequireWithin(what, "omega", command.omega, -limits.omega, limits.omega, "rad/s");
}

void Validate(const std::vector<CommandSegment>& script, const CommandLimits& limits) {
  RequireInput(!script.empty(), "walk commands", "at least one", 0.0);
  int total = 0;
  for (std::size_t i = 0; i < script.size(); ++i) {
    const std::string name = "command " + std::to_string(i + 1) + " ";
    RequireInput(script[i].steps >= 1 && script[i].steps <= 1000, name + "steps", "in [1, 1000]",
                 script[i].steps);
    Validate(script[i].command, limits, name);
    total += script[i].steps;
  }
  RequireInput(total <= 10000, "walk command steps in all", "<= 10000", total);
}

}  // namespace naowalk::control
