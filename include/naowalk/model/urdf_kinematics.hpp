#pragma once
// Forward kinematics of a UrdfModel as a pure tree walk: the world pose of every link from a base
// pose and joint angles. Used to place the robot, to cross-check Bullet, and by the renderer to
// redraw a robot from logged angles.

#include <span>
#include <vector>

#include "naowalk/model/urdf_model.hpp"

namespace naowalk::model {

// The child link frame in the parent link frame for joint angle q (rad):
// X_parent_joint * Rotation(axis, q); q is ignored for a fixed joint.
Iso3 JointTransform(const UrdfJoint& joint, double q);

// The angle every joint actually takes: q_joints[j] for independent joints, the mimic rule
// multiplier * q[master] + offset for mimic joints, 0 for fixed joints.
// q_joints has one entry per model joint (UrdfModel::joints order), rad.
std::vector<double> ResolveMimics(const UrdfModel& model, std::span<const double> q_joints);

// World pose of every link (UrdfModel::links order) for root pose X_W_root and joint angles
// q_joints (one per model joint; mimic entries are recomputed from their masters). Fills X_W_links
// (resized to the link count).
void LinkPoses(const UrdfModel& model, const Iso3& X_W_root, std::span<const double> q_joints,
               std::vector<Iso3>& X_W_links);

// Convenience form returning the poses.
std::vector<Iso3> LinkPoses(const UrdfModel& model, const Iso3& X_W_root,
                            std::span<const double> q_joints);

// Whole-body centre of mass in W from link poses X_W_links (as LinkPoses gives them), m.
Vec3 CenterOfMass(const UrdfModel& model, const std::vector<Iso3>& X_W_links);

}  // namespace naowalk::model
