#include "naowalk/model/urdf_model.hpp"

#include <console_bridge/console.h>
#include <tinyxml2.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "naowalk/common/error.hpp"

namespace naowalk::model {

namespace {

// Collects urdfdom's error messages while a document is parsed, so that they can go into the
// InputError instead of onto stderr.
class ErrorCollector : public console_bridge::OutputHandler {
 public:
  ErrorCollector() { console_bridge::useOutputHandler(this); }
  ~ErrorCollector() override { console_bridge::restorePreviousOutputHandler(); }
  ErrorCollector(const ErrorCollector&) = delete;
  ErrorCollector& operator=(const ErrorCollector&) = delete;

  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level < console_bridge::CONSOLE_BRIDGE_LOG_ERROR) return;
    if (!text_.empty()) text_ += "; ";
    text_ += text;
  }
  const std::string& Text() const { return text_; }

 private:
  std::string text_;
};

Iso3 ToIso3(const urdf::Pose& pose) {
  Iso3 X = Iso3::Identity();
  X.translation() = Vec3(pose.position.x, pose.position.y, pose.position.z);
  X.linear() = Quat(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z)
                   .normalized()
                   .toRotationMatrix();
  return X;
}

std::string Where(const std::string& source) { return "URDF " + source + ": "; }

UrdfGeometry ToGeometry(const urdf::Geometry& geometry, const std::string& base_dir,
                        const std::string& source, const std::string& link_name) {
  UrdfGeometry out;
  switch (geometry.type) {
    case urdf::Geometry::BOX: {
      const auto& box = static_cast<const urdf::Box&>(geometry);
      out.type = UrdfGeometry::Type::kBox;
      out.box_size = Vec3(box.dim.x, box.dim.y, box.dim.z);
      break;
    }
    case urdf::Geometry::CYLINDER: {
      const auto& cylinder = static_cast<const urdf::Cylinder&>(geometry);
      out.type = UrdfGeometry::Type::kCylinder;
      out.radius = cylinder.radius;
      out.length = cylinder.length;
      break;
    }
    case urdf::Geometry::SPHERE: {
      const auto& sphere = static_cast<const urdf::Sphere&>(geometry);
      out.type = UrdfGeometry::Type::kSphere;
      out.radius = sphere.radius;
      break;
    }
    case urdf::Geometry::MESH: {
      const auto& mesh = static_cast<const urdf::Mesh&>(geometry);
      out.type = UrdfGeometry::Type::kMesh;
      std::string file = mesh.filename;
      const std::string file_scheme = "file://";
      if (file.rfind(file_scheme, 0) == 0) file = file.substr(file_scheme.size());
      if (file.find("://") != std::string::npos) {
        throw InputError(Where(source) + "link '" + link_name + "' mesh '" + mesh.filename +
                         "': only plain file paths are supported");
      }
      std::filesystem::path path(file);
      if (path.is_relative()) path = std::filesystem::path(base_dir) / path;
      if (!std::filesystem::is_regular_file(path)) {
        throw InputError(Where(source) + "link '" + link_name + "' names mesh file '" +
                         mesh.filename + "', which does not exist (looked for " + path.string() +
                         ")");
      }
      out.mesh_path = path.string();
      out.mesh_scale = Vec3(mesh.scale.x, mesh.scale.y, mesh.scale.z);
      break;
    }
  }
  return out;
}

UrdfInertial ToInertial(const urdf::Inertial& in, const std::string& source,
                        const std::string& link_name) {
  UrdfInertial out;
  const std::string what = Where(source) + "link '" + link_name + "' ";
  if (!(std::isfinite(in.mass) && in.mass > 0.0)) {
    throw InputError(what + "mass must be > 0, got " + std::to_string(in.mass));
  }
  out.mass = in.mass;
  const Iso3 X_link_inertial = ToIso3(in.origin);
  out.p_link_com = X_link_inertial.translation();
  Mat3 I;
  I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
  out.I_com = X_link_inertial.linear() * I * X_link_inertial.linear().transpose();
  const Eigen::SelfAdjointEigenSolver<Mat3> eigen(out.I_com);
  if (!out.I_com.allFinite() || eigen.eigenvalues().minCoeff() <= 0.0) {
    throw InputError(what + "inertia must be positive definite, got smallest principal moment " +
                     std::to_string(eigen.eigenvalues().minCoeff()));
  }
  return out;
}

void AddLink(const urdf::ModelInterface& urdf, const urdf::Link& link, int parent_joint,
             const std::string& base_dir, const std::string& source, UrdfModel& model) {
  if (!link.inertial) {
    throw InputError(Where(source) + "link '" + link.name +
                     "' has no <inertial> (every link needs a mass and an inertia)");
  }
  UrdfLink out;
  out.name = link.name;
  out.parent_joint = parent_joint;
  out.inertial = ToInertial(*link.inertial, source, link.name);
  for (const auto& visual : link.visual_array) {
    if (!visual || !visual->geometry) continue;
    UrdfVisual v;
    v.geometry = ToGeometry(*visual->geometry, base_dir, source, link.name);
    v.X_link_geometry = ToIso3(visual->origin);
    urdf::MaterialSharedPtr material = visual->material;
    if (!material && !visual->material_name.empty()) {
      material = urdf.getMaterial(visual->material_name);
    }
    if (material) {
      v.rgba = Vec4(material->color.r, material->color.g, material->color.b, material->color.a);
    }
    out.visuals.push_back(std::move(v));
  }
  for (const auto& collision : link.collision_array) {
    if (!collision || !collision->geometry) continue;
    UrdfCollision c;
    c.geometry = ToGeometry(*collision->geometry, base_dir, source, link.name);
    c.X_link_geometry = ToIso3(collision->origin);
    out.collisions.push_back(std::move(c));
  }
  model.links.push_back(std::move(out));
  const int link_index = static_cast<int>(model.links.size()) - 1;

  for (const auto& joint : link.child_joints) {
    UrdfJoint j;
    j.name = joint->name;
    j.parent_link = link_index;
    j.X_parent_joint = ToIso3(joint->parent_to_joint_origin_transform);
    const std::string what = Where(source) + "joint '" + joint->name + "' ";
    switch (joint->type) {
      case urdf::Joint::FIXED:
        j.type = UrdfJointType::kFixed;
        break;
      case urdf::Joint::REVOLUTE:
        j.type = UrdfJointType::kRevolute;
        break;
      case urdf::Joint::CONTINUOUS:
        j.type = UrdfJointType::kContinuous;
        break;
      default:
        throw InputError(what + "has an unsupported type (only fixed, revolute, continuous)");
    }
    if (j.IsMovable()) {
      const Vec3 axis(joint->axis.x, joint->axis.y, joint->axis.z);
      if (!(axis.norm() > 1e-9)) throw InputError(what + "has a zero axis");
      j.axis = axis.normalized();
      if (joint->limits) {
        j.lower = joint->limits->lower;
        j.upper = joint->limits->upper;
        j.max_velocity = joint->limits->velocity;
        j.max_effort = joint->limits->effort;
      }
      if (j.type == UrdfJointType::kRevolute && !(j.lower <= j.upper)) {
        throw InputError(what + "lower limit must be <= upper limit, got " +
                         std::to_string(j.lower) + " > " + std::to_string(j.upper));
      }
    }
    if (joint->mimic) {
      if (!j.IsMovable()) throw InputError(what + "is fixed and cannot mimic another joint");
      if (!urdf.getJoint(joint->mimic->joint_name)) {
        throw InputError(what + "mimics joint '" + joint->mimic->joint_name +
                         "', which does not exist");
      }
      j.mimic_multiplier = joint->mimic->multiplier;
      j.mimic_offset = joint->mimic->offset;
    }
    model.joints.push_back(std::move(j));
    const int joint_index = static_cast<int>(model.joints.size()) - 1;
    model.joints[joint_index].child_link = static_cast<int>(model.links.size());
    AddLink(urdf, *urdf.getLink(joint->child_link_name), joint_index, base_dir, source, model);
  }
}

}  // namespace

int UrdfModel::FindLink(std::string_view link_name) const {
  for (size_t i = 0; i < links.size(); ++i) {
    if (links[i].name == link_name) return static_cast<int>(i);
  }
  return -1;
}

int UrdfModel::FindJoint(std::string_view joint_name) const {
  for (size_t i = 0; i < joints.size(); ++i) {
    if (joints[i].name == joint_name) return static_cast<int>(i);
  }
  return -1;
}

int UrdfModel::LinkIndex(std::string_view link_name) const {
  const int index = FindLink(link_name);
  if (index < 0) {
    throw InputError(Where(source) + "has no link '" + std::string(link_name) + "'");
  }
  return index;
}

int UrdfModel::JointIndex(std::string_view joint_name) const {
  const int index = FindJoint(joint_name);
  if (index < 0) {
    throw InputError(Where(source) + "has no joint '" + std::string(joint_name) + "'");
  }
  return index;
}

int UrdfModel::DegreesOfFreedom() const {
  int dof = 0;
  for (const auto& joint : joints) dof += joint.IsIndependent() ? 1 : 0;
  return dof;
}

double UrdfModel::TotalMass() const {
  double mass = 0.0;
  for (const auto& link : links) mass += link.inertial.mass;
  return mass;
}

namespace {

// urdfdom links hold their children by shared_ptr, so a joint from a link to itself makes a cycle
// that outlives the model. Cutting every link's child lists when the model goes frees it.
struct UrdfTreeCutter {
  const urdf::ModelInterfaceSharedPtr& urdf;
  ~UrdfTreeCutter() {
    if (!urdf) return;
    for (auto& [name, link] : urdf->links_) {
      link->child_links.clear();
      link->child_joints.clear();
    }
  }
};

// A joint from a link to itself, found in the XML before urdfdom reads it: urdfdom builds a
// shared_ptr cycle from it that it never frees (also when it then fails), and walking the tree
// through it would never end. XML that does not parse is left to urdfdom's own message.
void RequireNoSelfJoint(const std::string& xml, const std::string& source) {
  tinyxml2::XMLDocument document;
  if (document.Parse(xml.c_str(), xml.size()) != tinyxml2::XML_SUCCESS) return;
  const tinyxml2::XMLElement* robot = document.FirstChildElement("robot");
  if (robot == nullptr) return;
  for (const tinyxml2::XMLElement* joint = robot->FirstChildElement("joint"); joint != nullptr;
       joint = joint->NextSiblingElement("joint")) {
    const tinyxml2::XMLElement* parent = joint->FirstChildElement("parent");
    const tinyxml2::XMLElement* child = joint->FirstChildElement("child");
    const char* parent_link = parent != nullptr ? parent->Attribute("link") : nullptr;
    const char* child_link = child != nullptr ? child->Attribute("link") : nullptr;
    if (parent_link != nullptr && child_link != nullptr &&
        std::string_view(parent_link) == child_link) {
      const char* name = joint->Attribute("name");
      throw InputError(Where(source) + "joint '" + (name != nullptr ? name : "") +
                       "' connects link '" + child_link + "' to itself");
    }
  }
}

// Every link and joint of the file belongs to the tree from the root: a part the tree does not
// reach is refused rather than silently left out.
void RequireOneTree(const urdf::ModelInterface& urdf, const UrdfModel& model,
                    const std::string& source) {
  const std::string tree = " is not in the tree from the root link '" + urdf.getRoot()->name + "'";
  for (const auto& [name, joint] : urdf.joints_) {
    if (model.FindJoint(name) < 0) throw InputError(Where(source) + "joint '" + name + "'" + tree);
  }
  for (const auto& [name, link] : urdf.links_) {
    if (model.FindLink(name) < 0) throw InputError(Where(source) + "link '" + name + "'" + tree);
  }
}

}  // namespace

UrdfModel ParseUrdfModel(const std::string& xml, const std::string& base_dir,
                         const std::string& source) {
  urdf::ModelInterfaceSharedPtr urdf;
  std::string parser_errors;
  RequireNoSelfJoint(xml, source);
  {
    ErrorCollector collector;
    urdf = urdf::parseURDF(xml);
    parser_errors = collector.Text();
  }
  const UrdfTreeCutter cutter{urdf};
  if (!urdf) {
    throw InputError(Where(source) + "malformed URDF" +
                     (parser_errors.empty() ? std::string() : " (" + parser_errors + ")"));
  }
  UrdfModel model;
  model.name = urdf->getName();
  model.source = source;
  AddLink(*urdf, *urdf->getRoot(), -1, base_dir, source, model);
  RequireOneTree(*urdf, model, source);
  // Mimic masters by index, now that every joint has one; a mimic must copy an independent joint.
  for (auto& joint : model.joints) {
    const urdf::JointConstSharedPtr urdf_joint = urdf->getJoint(joint.name);
    if (!urdf_joint->mimic) continue;
    joint.mimic_of = model.JointIndex(urdf_joint->mimic->joint_name);
    if (!model.joints[joint.mimic_of].IsIndependent()) {
      throw InputError(Where(source) + "joint '" + joint.name + "' mimics joint '" +
                       urdf_joint->mimic->joint_name +
                       "', which is not an independent revolute or continuous joint");
    }
  }
  return model;
}

UrdfModel LoadUrdfModel(const std::string& path) {
  if (!std::filesystem::is_regular_file(path)) {
    throw InputError("URDF file '" + path + "' does not exist");
  }
  std::ifstream in(path);
  if (!in) throw InputError("URDF file '" + path + "' cannot be read");
  std::ostringstream text;
  text << in.rdbuf();
  const std::string base_dir = std::filesystem::path(path).parent_path().string();
  return ParseUrdfModel(text.str(), base_dir.empty() ? "." : base_dir, path);
}

}  // namespace naowalk::model
