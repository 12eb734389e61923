#include "naowalk/model/urdf_model.hpp"

#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "naowalk/common/error.hpp"
#include "naowalk/common/nao_layout.hpp"
#include "test_support.hpp"

namespace naowalk::model {
namespace {

const char* const kNaoUrdf = "urdf/nao.urdf";

// A two-link model with one revolute joint; `extra` goes inside <robot>.
std::string SmallModel(const std::string& extra, const std::string& child_inertial =
                                                     "<inertial><mass value=\"1\"/>"
                                                     "<inertia ixx=\"1e-3\" iyy=\"1e-3\" "
                                                     "izz=\"1e-3\" ixy=\"0\" ixz=\"0\" "
                                                     "iyz=\"0\"/></inertial>") {
  return R"(<?xml version="1.0"?>
<robot name="small">
  <link name="base"><inertial><mass value="2"/>
    <inertia ixx="1e-2" iyy="1e-2" izz="1e-2" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="arm">)" +
         child_inertial + R"(</link>
  <joint name="shoulder" type="revolute"><parent link="base"/><child link="arm"/>
    <origin xyz="0 0 0.1"/><axis xyz="0 1 0"/>
    <limit lower="-1" upper="1" velocity="2" effort="3"/></joint>
)" + extra +
         "</robot>\n";
}

std::string ErrorOf(const std::string& xml, const std::string& base_dir = ".") {
  try {
    ParseUrdfModel(xml, base_dir, "test.urdf");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST_CASE("the project's NAO model has 25 DoF and the V5 mass", "[model]") {
  const UrdfModel model = LoadUrdfModel(kNaoUrdf);
  CHECK(model.DegreesOfFreedom() == 25);
  // Sum of the 25 physical V5 links; the 13 frame and hand links add 2e-6 kg each.
  CHECK(model.TotalMass() == Approx(5.30535).margin(1e-3));
  CHECK(model.links[0].name == "torso");
  for (const UrdfLink& link : model.links) {
    INFO(link.name);
    CHECK(link.inertial.mass > 0.0);
  }
}

TEST_CASE("RHipYawPitch mimics LHipYawPitch one to one", "[model]") {
  const UrdfModel model = LoadUrdfModel(kNaoUrdf);
  const UrdfJoint& right = model.joints[static_cast<size_t>(model.JointIndex("RHipYawPitch"))];
  CHECK(right.mimic_of == model.JointIndex("LHipYawPitch"));
  CHECK(right.mimic_multiplier == 1.0);
  CHECK(right.mimic_offset == 0.0);
  CHECK_FALSE(right.IsIndependent());
}

TEST_CASE("sole, FSR and IMU frames sit where the layout says", "[model]") {
  const UrdfModel model = LoadUrdfModel(kNaoUrdf);
  for (const char* sole : {"l_sole", "r_sole"}) {
    const UrdfLink& link = model.links[static_cast<size_t>(model.LinkIndex(sole))];
    const UrdfJoint& joint = model.joints[static_cast<size_t>(link.parent_joint)];
    CHECK(model.links[static_cast<size_t>(joint.parent_link)].name ==
          std::string(sole[0] == 'l' ? "l_ankle" : "r_ankle"));
    CHECK(testing::MaxAbsDiff(joint.X_parent_joint.translation(), Vec3(0, 0, -kFootHeight)) == 0.0);
  }
  for (int i = 0; i < kFsrCount; ++i) {
    const int index = model.LinkIndex(kFsrNames[static_cast<size_t>(i)]);
    const UrdfLink& link = model.links[static_cast<size_t>(index)];
    const UrdfJoint& joint = model.joints[static_cast<size_t>(link.parent_joint)];
    const auto& p = kFsrPositionsInSole[static_cast<size_t>(i)];
    INFO(link.name);
    CHECK(model.links[static_cast<size_t>(joint.parent_link)].name ==
          std::string(i < kFsrPerFoot ? "l_sole" : "r_sole"));
    CHECK(testing::MaxAbsDiff(joint.X_parent_joint.translation(), Vec3(p[0], p[1], 0.0)) == 0.0);
  }
  CHECK(model.FindLink("imu") >= 0);
}

TEST_CASE("each foot collides as a box spanning the sole outline", "[model]") {
  const UrdfModel model = LoadUrdfModel(kNaoUrdf);
  const SoleOutline sole;
  for (Foot foot : {Foot::kLeft, Foot::kRight}) {
    const int index = model.LinkIndex(foot == Foot::kLeft ? "l_ankle" : "r_ankle");
    const UrdfLink& ankle = model.links[static_cast<size_t>(index)];
    REQUIRE(ankle.collisions.size() == 1);
    const UrdfCollision& box = ankle.collisions[0];
    REQUIRE(box.geometry.type == UrdfGeometry::Type::kBox);
    const Vec3 lo = box.X_link_geometry.translation() - 0.5 * box.geometry.box_size;
    const Vec3 hi = box.X_link_geometry.translation() + 0.5 * box.geometry.box_size;
    INFO(Name(foot));
    CHECK(lo.x() == Approx(-sole.back).margin(1e-12));
    CHECK(hi.x() == Approx(sole.front).margin(1e-12));
    CHECK(lo.y() == Approx(sole.YMin(foot)).margin(1e-12));
    CHECK(hi.y() == Approx(sole.YMax(foot)).margin(1e-12));
    CHECK(lo.z() == Approx(-kFootHeight).margin(1e-12));  // the bottom face is the sole plane
  }
}

TEST_CASE("check_urdf accepts the model when it is installed", "[model]") {
  if (std::system("command -v check_urdf > /dev/null 2>&1") != 0) {
    WARN("check_urdf not installed (Debian liburdfdom-tools); skipped");
    return;
  }
  CHECK(std::system("check_urdf urdf/nao.urdf > /dev/null 2>&1") == 0);
}

TEST_CASE("a small model parses into plain data", "[model]") {
  const UrdfModel model = ParseUrdfModel(SmallModel(""), ".", "small");
  REQUIRE(model.links.size() == 2);
  REQUIRE(model.joints.size() == 1);
  const UrdfJoint& joint = model.joints[0];
  CHECK(joint.type == UrdfJointType::kRevolute);
  CHECK(joint.parent_link == 0);
  CHECK(joint.child_link == 1);
  CHECK(model.links[1].parent_joint == 0);
  CHECK(joint.lower == -1.0);
  CHECK(joint.upper == 1.0);
  CHECK(joint.max_velocity == 2.0);
  CHECK(joint.max_effort == 3.0);
  CHECK(testing::MaxAbsDiff(joint.axis, Vec3::UnitY()) == 0.0);
  CHECK(joint.X_parent_joint.translation().z() == Approx(0.1));
  CHECK(model.TotalMass() == Approx(3.0));
  CHECK(model.DegreesOfFreedom() == 1);
}

TEST_CASE("an inertial origin rotation turns the inertia into link axes", "[model]") {
  const std::string rotated =
      "<inertial><origin xyz=\"0.1 0 0\" rpy=\"0 0 1.5707963267948966\"/><mass value=\"1\"/>"
      "<inertia ixx=\"1e-3\" iyy=\"2e-3\" izz=\"3e-3\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/>"
      "</inertial>";
  const UrdfModel model = ParseUrdfModel(SmallModel("", rotated), ".", "small");
  const UrdfInertial& inertial = model.links[1].inertial;
  CHECK(inertial.p_link_com.x() == Approx(0.1));
  // A quarter turn about z swaps the x and y moments.
  CHECK(inertial.I_com(0, 0) == Approx(2e-3));
  CHECK(inertial.I_com(1, 1) == Approx(1e-3));
  CHECK(inertial.I_com(2, 2) == Approx(3e-3));
}

TEST_CASE("a missing URDF file is named in the error", "[model]") {
  try {
    LoadUrdfModel("no/such/robot.urdf");
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK_THAT(e.what(), Catch::Contains("'no/such/robot.urdf' does not exist"));
  }
}

TEST_CASE("malformed XML is reported as such", "[model]") {
  CHECK_THAT(ErrorOf("<robot name=\"x\"><link name=\"a\">"), Catch::Contains("malformed URDF"));
}

TEST_CASE("a link without inertia is rejected by name", "[model]") {
  CHECK_THAT(ErrorOf(SmallModel("", "")), Catch::Contains("link 'arm' has no <inertial>"));
}

TEST_CASE("a mesh file that does not exist is rejected by name", "[model]") {
  const std::string visual =
      "<link name=\"hand\"><inertial><mass value=\"0.1\"/><inertia ixx=\"1e-4\" iyy=\"1e-4\" "
      "izz=\"1e-4\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial><collision><geometry>"
      "<mesh filename=\"meshes/hand.stl\"/></geometry></collision></link>"
      "<joint name=\"wrist\" type=\"fixed\"><parent link=\"arm\"/><child link=\"hand\"/></joint>";
  CHECK_THAT(
      ErrorOf(SmallModel(visual), "/nonexistent"),
      Catch::Contains("link 'hand' names mesh file 'meshes/hand.stl', which does not exist"));
}

TEST_CASE("a mimic naming a missing joint is rejected by name", "[model]") {
  const std::string mimic =
      "<link name=\"finger\"><inertial><mass value=\"0.1\"/><inertia ixx=\"1e-4\" iyy=\"1e-4\" "
      "izz=\"1e-4\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial></link>"
      "<joint name=\"knuckle\" type=\"revolute\"><parent link=\"arm\"/><child link=\"finger\"/>"
      "<axis xyz=\"1 0 0\"/><limit lower=\"0\" upper=\"1\" velocity=\"1\" effort=\"1\"/>"
      "<mimic joint=\"elbow\"/></joint>";
  CHECK_THAT(ErrorOf(SmallModel(mimic)),
             Catch::Contains("joint 'knuckle' mimics joint 'elbow', which does not exist"));
}

TEST_CASE("a joint from a link to itself is rejected by name (found by fuzzing)", "[model]") {
  // urdfdom accepts it, and the link then hung outside the tree: silently left out before.
  const std::string loop =
      "<link name=\"tip\"><inertial><mass value=\"0.1\"/><inertia ixx=\"1e-4\" iyy=\"1e-4\" "
      "izz=\"1e-4\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial></link>"
      "<joint name=\"twist\" type=\"revolute\"><parent link=\"tip\"/><child link=\"tip\"/>"
      "<axis xyz=\"1 0 0\"/><limit lower=\"0\" upper=\"1\" velocity=\"1\" effort=\"1\"/></joint>";
  CHECK_THAT(ErrorOf(SmallModel(loop)),
             Catch::Contains("joint 'twist' connects link 'tip' to itself"));
  // On the tree's own links too, where walking the tree would never end.
  const std::string arm_loop =
      "<joint name=\"twist\" type=\"revolute\"><parent link=\"arm\"/><child link=\"arm\"/>"
      "<axis xyz=\"1 0 0\"/><limit lower=\"0\" upper=\"1\" velocity=\"1\" effort=\"1\"/></joint>";
  CHECK_THAT(ErrorOf(SmallModel(arm_loop)), Catch::Contains("'arm'"));
}

TEST_CASE("a negative principal moment is rejected", "[model]") {
  const std::string bad =
      "<inertial><mass value=\"1\"/><inertia ixx=\"1e-3\" iyy=\"1e-3\" izz=\"-1e-3\" ixy=\"0\" "
      "ixz=\"0\" iyz=\"0\"/></inertial>";
  CHECK_THAT(ErrorOf(SmallModel("", bad)),
             Catch::Contains("link 'arm' inertia must be positive definite"));
}

TEST_CASE("names resolve to indices and unknown names are errors", "[model]") {
  const UrdfModel model = ParseUrdfModel(SmallModel(""), ".", "small");
  CHECK(model.LinkIndex("arm") == 1);
  CHECK(model.JointIndex("shoulder") == 0);
  CHECK(model.FindLink("leg") == -1);
  CHECK_THROWS_WITH(model.JointIndex("hip"), Catch::Contains("has no joint 'hip'"));
}

}  // namespace
}  // namespace naowalk::model
