#include "naowalk/model/urdf_kinematics.hpp"

#include "naowalk/common/error.hpp"

namespace naowalk::model {

Iso3 JointTransform(const UrdfJoint& joint, double q) {
  if (!joint.IsMovable()) return joint.X_parent_joint;
  Iso3 X = joint.X_parent_joint;
  X.linear() = X.linear() * Eigen::AngleAxisd(q, joint.axis).toRotationMatrix();
  return X;
}

std::vector<double> ResolveMimics(const UrdfModel& model, std::span<const double> q_joints) {
  RequireInput(q_joints.size() == model.joints.size(), "q_joints size",
               "the model's joint count " + std::to_string(model.joints.size()),
               static_cast<double>(q_joints.size()));
  std::vector<double> q(model.joints.size(), 0.0);
  for (size_t j = 0; j < model.joints.size(); ++j) {
    const UrdfJoint& joint = model.joints[j];
    if (!joint.IsMovable()) continue;
    q[j] = joint.mimic_of < 0
               ? q_joints[j]
               : joint.mimic_multiplier * q_joints[static_cast<size_t>(joint.mimic_of)] +
                     joint.mimic_offset;
  }
  return q;
}

void LinkPoses(const UrdfModel& model, const Iso3& X_W_root, std::span<const double> q_joints,
               std::vector<Iso3>& X_W_links) {
  const std::vector<double> q = ResolveMimics(model, q_joints);
  X_W_links.resize(model.links.size());
  X_W_links[0] = X_W_root;
  // links[i + 1] is the child of joints[i] and comes after its parent.
  for (size_t j = 0; j < model.joints.size(); ++j) {
    const UrdfJoint& joint = model.joints[j];
    X_W_links[static_cast<size_t>(joint.child_link)] =
        X_W_links[static_cast<size_t>(joint.parent_link)] * JointTransform(joint, q[j]);
  }
}

std::vector<Iso3> LinkPoses(const UrdfModel& model, const Iso3& X_W_root,
                            std::span<const double> q_joints) {
  std::vector<Iso3> X_W_links;
  LinkPoses(model, X_W_root, q_joints, X_W_links);
  return X_W_links;
}

Vec3 CenterOfMass(const UrdfModel& model, const std::vector<Iso3>& X_W_links) {
  NAOWALK_INVARIANT(X_W_links.size() == model.links.size(), "one pose per link");
  Vec3 sum = Vec3::Zero();
  double mass = 0.0;
  for (size_t i = 0; i < model.links.size(); ++i) {
    const UrdfInertial& inertial = model.links[i].inertial;
    sum += inertial.mass * (X_W_links[i] * inertial.p_link_com);
    mass += inertial.mass;
  }
  return sum / mass;
}

}  // namespace naowalk::model
