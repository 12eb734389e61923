// naowalk info: what the URDF model holds (links, joints with limits, total mass, CoM at the zero
// pose) and how far its leg kinematics is from the DH model's over random leg poses.
#include <algorithm>
#include <array>
#include <cstdio>
#include <memory>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "commands.hpp"
#include "data_file.hpp"
#include "naowalk/common/nao_layout.hpp"
#include "naowalk/kinematics/nao_legs.hpp"
#include "naowalk/model/urdf_kinematics.hpp"
#include "naowalk/model/urdf_model.hpp"

namespace naowalk::app {

namespace {

const char* TypeName(const model::UrdfJoint& joint) {
  if (joint.mimic_of >= 0) return "mimic";
  switch (joint.type) {
    case model::UrdfJointType::kFixed:
      return "fixed";
    case model::UrdfJointType::kRevolute:
      return "revolute";
    case model::UrdfJointType::kContinuous:
      return "continuous";
  }
  return "?";
}

// Largest sole position (m) and orientation (rad) difference between the URDF tree kinematics and
// the DH leg model (kinematics::LegSolePose) over `poses` seeded random leg poses inside the
// joint limits, both HipYawPitch equal.
struct DhComparison {
  double position = 0.0;
  double angle = 0.0;
  int poses = 0;
};

DhComparison CompareWithDh(const model::UrdfModel& model, int poses) {
  DhComparison out;
  out.poses = poses;
  std::array<int, kLegJointCount> joint{};
  for (int i = 0; i < kLegJointCount; ++i) {
    joint[static_cast<size_t>(i)] = model.JointIndex(kLegJointNames[static_cast<size_t>(i)]);
  }
  const std::array<int, 2> sole = {model.LinkIndex("l_sole"), model.LinkIndex("r_sole")};
  const auto& limits = kinematics::LegJointLimits();
  std::mt19937_64 rng(20261213);
  std::vector<double> q(model.joints.size(), 0.0);
  std::vector<Iso3> X_T;
  for (int k = 0; k < poses; ++k) {
    LegAngles q_legs;
    for (int i = 0; i < kLegJointCount; ++i) {
      q_legs[i] = std::uniform_real_distribution<double>(limits.lower[i], limits.upper[i])(rng);
    }
    q_legs[LegOffset(Foot::kRight) + kHipYawPitch] = q_legs[LegOffset(Foot::kLeft) + kHipYawPitch];
    for (int i = 0; i < kLegJointCount; ++i) {
      q[static_cast<size_t>(joint[static_cast<size_t>(i)])] = q_legs[i];
    }
    model::LinkPoses(model, Iso3::Identity(), q, X_T);
    for (Foot foot : {Foot::kLeft, Foot::kRight}) {
      const kinematics::LegVector q_leg = q_legs.segment<kJointsPerLeg>(LegOffset(foot));
      const Iso3 X_dh = kinematics::LegSolePose(foot, q_leg);
      const Iso3& X_urdf = X_T[static_cast<size_t>(sole[static_cast<size_t>(foot)])];
      out.position = std::max(out.position, (X_dh.translation() - X_urdf.translation()).norm());
      const Mat3 R = X_dh.linear().transpose() * X_urdf.linear();
      out.angle = std::max(out.angle, Eigen::AngleAxisd(R).angle());
    }
  }
  return out;
}

void PrintInfo(const std::string& urdf_path) {
  const model::UrdfModel model = model::LoadUrdfModel(urdf_path);
  constexpr double kDeg = 180.0 / std::numbers::pi;
  int movable = 0;
  for (const auto& joint : model.joints) movable += joint.IsMovable() ? 1 : 0;
  std::printf("model %s (%s)\n", model.name.c_str(), model.source.c_str());
  std::printf("links %zu, joints %zu (%d movable, %d degrees of freedom)\n", model.links.size(),
              model.joints.size(), movable, model.DegreesOfFreedom());
  std::printf("total mass %.6f kg\n", model.TotalMass());
  const std::vector<double> zero(model.joints.size(), 0.0);
  const Vec3 com = model::CenterOfMass(model, model::LinkPoses(model, Iso3::Identity(), zero));
  std::printf("CoM at the zero pose, in the %s frame: (%.5f, %.5f, %.5f) m\n",
              model.links[0].name.c_str(), com.x(), com.y(), com.z());
  const DhComparison dh = CompareWithDh(model, 1000);
  std::printf("URDF vs DH leg model (sole poses, %d random leg poses): max %.3g m, %.3g rad\n",
              dh.poses, dh.position, dh.angle);

  std::printf("\n%-16s %-10s %-13s %-13s %9s %9s %9s  %s\n", "joint", "type", "parent", "child",
              "lower deg", "upper deg", "vmax r/s", "effort N m / mimic of");
  for (const auto& joint : model.joints) {
    if (!joint.IsMovable()) continue;
    const std::string& parent = model.links[static_cast<size_t>(joint.parent_link)].name;
    const std::string& child = model.links[static_cast<size_t>(joint.child_link)].name;
    char effort[32];
    std::snprintf(effort, sizeof effort, "%.4g", joint.max_effort);
    std::string last = effort;
    if (joint.mimic_of >= 0) last += " / " + model.joints[static_cast<size_t>(joint.mimic_of)].name;
    std::printf("%-16s %-10s %-13s %-13s %9.2f %9.2f %9.4f  %s\n", joint.name.c_str(),
                TypeName(joint), parent.c_str(), child.c_str(), joint.lower * kDeg,
                joint.upper * kDeg, joint.max_velocity, last.c_str());
  }

  std::printf("\n%-28s %10s  %s\n", "link", "mass kg", "CoM in link frame m");
  for (const auto& link : model.links) {
    const Vec3& c = link.inertial.p_link_com;
    std::printf("%-28s %10.6f  (%.5f, %.5f, %.5f)\n", link.name.c_str(), link.inertial.mass, c.x(),
                c.y(), c.z());
  }
}

}  // namespace

void RegisterInfoCommand(CLI::App& root, int& exit_code) {
  CLI::App* info = root.add_subcommand(
      "info", "Links, joints with limits, total mass and CoM of the URDF model.");
  auto urdf = std::make_shared<std::string>(DataFile("urdf/nao.urdf"));
  info->add_option("--urdf", *urdf, "the robot model")->capture_default_str();
  info->callback([urdf, &exit_code] {
    PrintInfo(*urdf);
    exit_code = kExitOk;
  });
}

}  // namespace naowalk::app
