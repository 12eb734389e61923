#include "naowalk/sim/torso_push.hpp"

#include <charconv>
#include <cmath>
#include <string>

#include "naowalk/common/error.hpp"

namespace naowalk::sim {

namespace {

// The whole of `text` as a finite number, or false.
bool ParseNumber(std::string_view text, double& value) {
  if (text.empty()) return false;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  return ec == std::errc() && ptr == end && std::isfinite(value);
}

}  // namespace

Vec3 PushForceAt(std::span<const TorsoPush> pushes, double t) {
  Vec3 force = Vec3::Zero();
  for (const TorsoPush& push : pushes) {
    if (t >= push.t_s && t < push.t_s + push.duration_s) force.head<2>() += push.force_W;
  }
  return force;
}

TorsoPush ParsePush(std::string_view text, std::string_view flag) {
  const std::string form = std::string(flag) + " must be T:FX,FY[:DURATION] (s, N, N, s), got '" +
                           std::string(text) + "'";
  const std::size_t colon = text.find(':');
  if (colon == std::string_view::npos) throw InputError(form);
  const std::string_view time = text.substr(0, colon);
  std::string_view rest = text.substr(colon + 1);
  std::string_view duration;
  const std::size_t second = rest.find(':');
  if (second != std::string_view::npos) {
    duration = rest.substr(second + 1);
    rest = rest.substr(0, second);
    if (duration.empty()) throw InputError(form);
  }
  const std::size_t comma = rest.find(',');
  if (comma == std::string_view::npos) throw InputError(form);
  TorsoPush push;
  double fx = 0.0, fy = 0.0;
  if (!ParseNumber(time, push.t_s) || !ParseNumber(rest.substr(0, comma), fx) ||
      !ParseNumber(rest.substr(comma + 1), fy) ||
      (!duration.empty() && !ParseNumber(duration, push.duration_s))) {
    throw InputError(form);
  }
  push.force_W = Vec2(fx, fy);
  RequireInput(push.t_s >= 0.0, std::string(flag) + " time", ">= 0 s", push.t_s);
  RequireInput(push.duration_s > 0.0 && push.duration_s <= 5.0, std::string(flag) + " duration",
               "in (0, 5] s", push.duration_s);
  RequireInput(push.force_W.norm() <= 200.0, std::string(flag) + " force", "at most 200 N",
               push.force_W.norm());
  return push;
}

}  // namespace naowalk::sim
