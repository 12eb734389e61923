#pragma once
// A URDF robot description read through urdfdom and checked, as plain data (the "model" of the
// model/data split of README.md, Conventions). Every other part of the simulator and the renderer
// read this, never urdfdom itself.

#include <string>
#include <string_view>
#include <vector>

#include "naowalk/common/types.hpp"

namespace naowalk::model {

// A visual or collision shape in its own frame (URDF conventions: a cylinder's axis is z, the box
// is centred on the frame origin).
struct UrdfGeometry {
  enum class Type { kBox, kCylinder, kSphere, kMesh };
  Type type = Type::kBox;
  Vec3 box_size = Vec3::Zero();    // full edge lengths (x, y, z), m (kBox)
  double radius = 0.0;             // m (kCylinder, kSphere)
  double length = 0.0;             // m, along z (kCylinder)
  std::string mesh_path;           // file path, resolved against the URDF's folder (kMesh)
  Vec3 mesh_scale = Vec3::Ones();  // per-axis scale of the mesh vertices (kMesh)
};

// A coloured visual shape of a link.
struct UrdfVisual {
  UrdfGeometry geometry;
  Iso3 X_link_geometry = Iso3::Identity();  // shape frame in the link frame
  Vec4 rgba{0.7, 0.7, 0.7, 1.0};            // colour, each in [0, 1]
};

// A collision shape of a link.
struct UrdfCollision {
  UrdfGeometry geometry;
  Iso3 X_link_geometry = Iso3::Identity();  // shape frame in the link frame
};

// Mass properties of a link.
struct UrdfInertial {
  double mass = 0.0;               // kg, > 0
  Vec3 p_link_com = Vec3::Zero();  // centre of mass in the link frame, m
  Mat3 I_com = Mat3::Identity();   // inertia about the CoM, axes of the link frame, kg m^2
};

// A rigid body of the tree. Its frame is the frame of the joint that moves it.
struct UrdfLink {
  std::string name;
  UrdfInertial inertial;
  std::vector<UrdfVisual> visuals;
  std::vector<UrdfCollision> collisions;
  int parent_joint = -1;  // index into UrdfModel::joints; -1 for the root link
};

// How a joint lets its child move.
enum class UrdfJointType { kFixed, kRevolute, kContinuous };

// A joint between two links. X_parent_child(q) = X_parent_joint * Rotation(axis, q).
struct UrdfJoint {
  std::string name;
  UrdfJointType type = UrdfJointType::kFixed;
  int parent_link = -1;                    // index into UrdfModel::links
  int child_link = -1;                     // index into UrdfModel::links
  Iso3 X_parent_joint = Iso3::Identity();  // joint (= child link) frame at q = 0 in the parent
  Vec3 axis = Vec3::UnitX();               // unit rotation axis in the joint frame
  double lower = 0.0;                      // rad (kRevolute)
  double upper = 0.0;                      // rad (kRevolute)
  double max_velocity = 0.0;               // rad/s, 0 when the URDF gives none
  double max_effort = 0.0;                 // N m, 0 when the URDF gives none
  int mimic_of = -1;                       // index of the joint this one copies, or -1
  double mimic_multiplier = 1.0;           // q = multiplier * q_master + offset
  double mimic_offset = 0.0;               // rad

  // True for revolute and continuous joints.
  bool IsMovable() const { return type != UrdfJointType::kFixed; }
  // True for a movable joint that is not a mimic: a degree of freedom of its own.
  bool IsIndependent() const { return IsMovable() && mimic_of < 0; }
};

// A checked robot tree. links[0] is the root; every link comes after its parent, and
// joints[i] is the parent joint of links[i + 1].
struct UrdfModel {
  std::string name;    // the <robot> name
  std::string source;  // where it was read from (file path or caller's label)
  std::vector<UrdfLink> links;
  std::vector<UrdfJoint> joints;

  // Index of the link or joint with this name; throws InputError when there is none.
  int LinkIndex(std::string_view link_name) const;
  int JointIndex(std::string_view joint_name) const;
  // Index of the link or joint with this name, or -1.
  int FindLink(std::string_view link_name) const;
  int FindJoint(std::string_view joint_name) const;
  // Number of independent movable joints (mimic joints do not count).
  int DegreesOfFreedom() const;
  // Sum of all link masses, kg.
  double TotalMass() const;
};

// Reads and checks a URDF file. Throws InputError naming the file and the problem for: a missing
// file, malformed XML or URDF, a link without <inertial>, a non-positive mass or inertia, an
// unsupported joint type, a mesh file that does not exist, a mimic naming a missing joint.
UrdfModel LoadUrdfModel(const std::string& path);

// The same from URDF text; relative mesh paths resolve against base_dir; source names the text
// in error messages.
UrdfModel ParseUrdfModel(const std::string& xml, const std::string& base_dir,
                         const std::string& source);

}  // namespace naowalk::model
