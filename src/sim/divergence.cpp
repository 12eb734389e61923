#include "naowalk/sim/divergence.hpp"

#include <cmath>
#include <sstream>

#include "naowalk/common/error.hpp"

namespace naowalk::sim {

namespace {

std::string Format(double value) {
  std::ostringstream out;
  out.precision(4);
  out << value;
  return out.str();
}

}  // namespace

SimulationDiverged::SimulationDiverged(double time_s, const std::string& reason)
    : std::runtime_error("simulation diverged at t = " + Format(time_s) + " s: " + reason),
      time_s_(time_s) {}

void Validate(const DivergenceLimits& l) {
  RequireInput(l.max_joint_speed > 0.0, "divergence max_joint_speed", "> 0", l.max_joint_speed);
  RequireInput(l.max_link_speed > 0.0, "divergence max_link_speed", "> 0", l.max_link_speed);
  RequireInput(l.max_penetration > 0.0, "divergence max_penetration", "> 0", l.max_penetration);
}

std::string DivergenceReason(const BulletWorld& world, const DivergenceLimits& limits) {
  const model::UrdfModel& model = world.Model();
  const Iso3 X_W_base = world.LinkPose(0);
  if (!X_W_base.matrix().allFinite()) return "the base pose is not finite";
  Vec3 omega_W, v_W;
  world.LinkVelocity(0, omega_W, v_W);
  if (!omega_W.allFinite() || !v_W.allFinite()) return "the base velocity is not finite";
  if (v_W.norm() > limits.max_link_speed) {
    return "the base moves at " + Format(v_W.norm()) + " m/s (limit " +
           Format(limits.max_link_speed) + " m/s)";
  }
  for (size_t j = 0; j < model.joints.size(); ++j) {
    if (!model.joints[j].IsMovable()) continue;
    const int joint = static_cast<int>(j);
    const double q = world.JointPosition(joint), v = world.JointVelocity(joint);
    const std::string& name = model.joints[j].name;
    if (!std::isfinite(q) || !std::isfinite(v)) return "joint " + name + " is not finite";
    if (std::abs(v) > limits.max_joint_speed) {
      return "joint " + name + " turns at " + Format(v) + " rad/s (limit " +
             Format(limits.max_joint_speed) + " rad/s)";
    }
  }
  for (const ContactPoint& c : world.Contacts()) {
    if (c.penetration > limits.max_penetration) {
      return "link " + model.links[static_cast<size_t>(c.link)].name + " is " +
             Format(c.penetration * 1e3) + " mm deep in the ground (limit " +
             Format(limits.max_penetration * 1e3) + " mm)";
    }
  }
  return "";
}

}  // namespace naowalk::sim
