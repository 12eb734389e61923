#include "naowalk/sim/bullet_world.hpp"

#include <catch2/catch.hpp>
#include <filesystem>
#include <sstream>

#include "model/stl_box.hpp"
#include "naowalk/common/error.hpp"
#include "naowalk/kinematics/nao_legs.hpp"
#include "naowalk/model/urdf_kinematics.hpp"
#include "test_support.hpp"

namespace naowalk::sim {
namespace {

using testing::MaxAbsDiff;

Iso3 RandomPose(std::mt19937_64& rng) {
  Iso3 X = Iso3::Identity();
  const Vec3 axis(testing::Uniform(rng, -1, 1), testing::Uniform(rng, -1, 1),
                  testing::Uniform(rng, -1, 1));
  X.linear() =
      Eigen::AngleAxisd(testing::Uniform(rng, -3, 3), axis.normalized()).toRotationMatrix();
  X.translation() = Vec3(testing::Uniform(rng, -1, 1), testing::Uniform(rng, -1, 1),
                         testing::Uniform(rng, 0.5, 2.0));
  return X;
}

TEST_CASE("Bullet's link poses equal the URDF tree kinematics", "[sim]") {
  const model::UrdfModel model = model::LoadUrdfModel("urdf/nao.urdf");
  BulletWorld world(model, WorldOptions{});
  CHECK(world.BodyCount() == 26);  // 26 revolute joints; fixed frames merged into their bodies
  auto rng = testing::SeededRng(11);
  std::vector<Iso3> X_bullet;
  double worst = 0.0;
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<double> q(model.joints.size());
    for (double& x : q) x = testing::Uniform(rng, -1.5, 1.5);
    const Iso3 X_W_root = RandomPose(rng);
    world.SetState(X_W_root, q);
    world.LinkPoses(X_bullet);
    const std::vector<Iso3> X_tree = LinkPoses(model, X_W_root, q);
    for (size_t l = 0; l < X_tree.size(); ++l) {
      worst = std::max(worst, MaxAbsDiff(X_bullet[l].matrix(), X_tree[l].matrix()));
    }
    const MomentumState m = world.Momentum();
    REQUIRE(MaxAbsDiff(m.p_W_com, model::CenterOfMass(model, X_tree)) < 1e-12);
  }
  CHECK(worst < 1e-12);
}

TEST_CASE("Bullet's soles equal the DH model's leg FK: two models of the NAO agree", "[sim]") {
  const model::UrdfModel model = model::LoadUrdfModel("urdf/nao.urdf");
  BulletWorld world(model, WorldOptions{});
  const std::array<int, 2> sole = {model.LinkIndex("l_sole"), model.LinkIndex("r_sole")};
  const auto& limits = kinematics::LegJointLimits();
  auto rng = testing::SeededRng(4);
  double worst_position = 0.0, worst_angle = 0.0;
  for (int trial = 0; trial < 1000; ++trial) {
    // Leg angles inside the joint limits, one HipYawPitch for both legs (one motor); the other
    // joints random too: they must not matter.
    LegAngles q_legs;
    for (int i = 0; i < kLegJointCount; ++i) {
      q_legs[i] = testing::Uniform(rng, limits.lower[i], limits.upper[i]);
    }
    q_legs[LegOffset(Foot::kRight) + kHipYawPitch] = q_legs[LegOffset(Foot::kLeft) + kHipYawPitch];
    std::vector<double> q(model.joints.size());
    for (double& x : q) x = testing::Uniform(rng, -1.0, 1.0);
    for (int i = 0; i < kLegJointCount; ++i) {
      q[static_cast<size_t>(model.JointIndex(kLegJointNames[static_cast<size_t>(i)]))] = q_legs[i];
    }
    world.SetState(Iso3::Identity(), q);  // base (torso) fixed at the world origin
    for (Foot foot : {Foot::kLeft, Foot::kRight}) {
      const kinematics::LegVector q_leg = q_legs.segment<kJointsPerLeg>(LegOffset(foot));
      const Iso3 X_dh = kinematics::LegSolePose(foot, q_leg);
      const Iso3 X_bullet = world.LinkPose(sole[static_cast<size_t>(foot)]);
      worst_position =
          std::max(worst_position, (X_dh.translation() - X_bullet.translation()).norm());
      const Mat3 R = X_dh.linear().transpose() * X_bullet.linear();
      worst_angle = std::max(worst_angle, Eigen::AngleAxisd(R).angle());
    }
  }
  CHECK(worst_position < 1e-9);
  CHECK(worst_angle < 1e-9);
}

TEST_CASE("in free fall the momentum changes by gravity alone", "[sim]") {
  const model::UrdfModel model = model::LoadUrdfModel("urdf/nao.urdf");
  WorldOptions options;
  BulletWorld world(model, options);
  // Joints free (no motor torque) and inside their limits: gravity alone moves every link alike.
  std::vector<double> q(model.joints.size(), 0.0);
  for (size_t j = 0; j < q.size(); ++j) {
    if (model.joints[j].type == model::UrdfJointType::kRevolute) {
      q[j] = 0.5 * (model.joints[j].lower + model.joints[j].upper);
    }
  }
  Iso3 X = Iso3::Identity();
  X.translation() = Vec3(0, 0, 3.0);
  world.SetState(X, q);
  const MomentumState start = world.Momentum();
  const int steps = 200;
  for (int k = 0; k < steps; ++k) world.Step();
  const MomentumState end = world.Momentum();
  const double t = steps * options.dt;
  const double mg = model.TotalMass() * options.gravity;
  CHECK(world.Contacts().empty());
  CHECK(MaxAbsDiff(end.P_W - start.P_W, Vec3(0, 0, -mg * t)) < 1e-9);
  // About the world origin gravity's moment is p_com x m g (p_com moves only along z here).
  const Vec3 moment = start.p_W_com.cross(Vec3(0, 0, -mg));
  CHECK(MaxAbsDiff(end.L_W - start.L_W, Vec3(moment * t)) < 1e-9);
  CHECK(end.mass == Approx(model.TotalMass()).epsilon(1e-14));
}

TEST_CASE("link velocities and momentum are those of the latest Step or SetState", "[sim]") {
  // Read after every change of state: a reading kept from an earlier state would show.
  const model::UrdfModel model = model::LoadUrdfModel("urdf/nao.urdf");
  WorldOptions options;
  BulletWorld world(model, options);
  std::vector<double> q(model.joints.size(), 0.0);
  for (size_t j = 0; j < q.size(); ++j) {
    if (model.joints[j].type == model::UrdfJointType::kRevolute) {
      q[j] = 0.5 * (model.joints[j].lower + model.joints[j].upper);
    }
  }
  Iso3 X = Iso3::Identity();
  X.translation() = Vec3(0, 0, 3.0);
  const int torso = model.LinkIndex("torso");
  const double mg = model.TotalMass() * options.gravity;
  Vec3 omega_W, v_W;
  for (int round = 0; round < 2; ++round) {
    world.SetState(X, q);
    world.LinkVelocity(torso, omega_W, v_W);
    CHECK(v_W.norm() == 0.0);
    CHECK(world.Momentum().P_W.norm() == 0.0);
    for (int k = 1; k <= 5; ++k) {  // free fall: every link at -g t
      world.Step();
      const double t = k * options.dt;
      world.LinkVelocity(torso, omega_W, v_W);
      CHECK(std::abs(v_W.z() + options.gravity * t) < 1e-9);
      CHECK(std::abs(world.Momentum().P_W.z() + mg * t) < 1e-9);
      world.LinkVelocity(torso, omega_W, v_W);  // a second reading of the same state
      CHECK(std::abs(v_W.z() + options.gravity * t) < 1e-9);
    }
  }
}

TEST_CASE("an STL box collides through assimp and rests at its half height", "[sim]") {
  const auto path = std::filesystem::temp_directory_path() / "naowalk_bullet_world_box.stl";
  const Vec3 half(0.05, 0.04, 0.03);
  testing::WriteStlBox(path.string(), half);
  const std::string xml = R"(<?xml version="1.0"?>
<robot name="crate">
  <link name="crate">
    <inertial><mass value="0.5"/>
      <inertia ixx="3e-4" iyy="4e-4" izz="5e-4" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><geometry><mesh filename=")" +
                          path.string() + R"("/></geometry></collision>
  </link>
</robot>)";
  const model::UrdfModel model = model::ParseUrdfModel(xml, ".", "crate");
  REQUIRE(model.links[0].collisions[0].geometry.type == model::UrdfGeometry::Type::kMesh);
  WorldOptions options;
  BulletWorld world(model, options);
  Iso3 X = Iso3::Identity();
  X.translation() = Vec3(0, 0, half.z() + 0.02);
  world.SetState(X, std::vector<double>{});
  // Resting on the ground, the contacts carry the weight: on average over the last 200 steps (a
  // hull's contact points shift from step to step, and one step's sum by about 1 % with them).
  double normal_sum = 0.0;
  for (int k = 0; k < 1000; ++k) {
    world.Step();
    if (k < 800) continue;
    for (const ContactPoint& c : world.Contacts()) normal_sum += c.normal_force;
  }
  const Iso3 X_rest = world.LinkPose(0);
  // The centre at the half height (collision margin 0.5 mm), level.
  CHECK(X_rest.translation().z() == Approx(half.z()).margin(1e-3));
  CHECK(MaxAbsDiff(X_rest.linear(), Mat3::Identity()) < 1e-3);
  CHECK(normal_sum / 200.0 == Approx(0.5 * options.gravity).epsilon(1e-3));
  std::filesystem::remove(path);
}

TEST_CASE("a model with a 13-joint branch runs on Bullet's own solver", "[sim]") {
  // A box with a 13-link tail: more joints in one branch than naowalk's solver takes, so the
  // world falls back to Bullet's (and its default options then give Bullet's results exactly).
  std::ostringstream xml;
  xml << R"(<?xml version="1.0"?>
<robot name="tail">
  <link name="l0"><inertial><mass value="2"/>
    <inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><geometry><box size="0.2 0.2 0.1"/></geometry></collision></link>)";
  for (int k = 1; k <= 13; ++k) {
    xml << "<link name=\"l" << k << "\"><inertial><origin xyz=\"0.02 0 0\"/>"
        << "<mass value=\"0.05\"/><inertia ixx=\"1e-5\" iyy=\"1e-5\" izz=\"1e-5\" ixy=\"0\" "
        << "ixz=\"0\" iyz=\"0\"/></inertial></link>"
        << "<joint name=\"j" << k << "\" type=\"revolute\"><parent link=\"l" << k - 1
        << "\"/><child link=\"l" << k << "\"/><origin xyz=\"" << (k == 1 ? 0.1 : 0.04)
        << " 0 0\"/><axis xyz=\"0 1 0\"/>"
        << "<limit lower=\"-1\" upper=\"1\" velocity=\"5\" effort=\"1\"/></joint>";
  }
  xml << "</robot>";
  const model::UrdfModel model = model::ParseUrdfModel(xml.str(), ".", "tail");
  WorldOptions reference;
  reference.reference_solver = true;
  reference.hard_joint_rows_last = false;
  BulletWorld a(model, WorldOptions{}), b(model, reference);
  Iso3 X = Iso3::Identity();
  X.translation() = Vec3(0, 0, 0.1);
  const std::vector<double> q(model.joints.size(), 0.0);
  a.SetState(X, q);
  b.SetState(X, q);
  for (int k = 0; k < 300; ++k) {
    a.Step();
    b.Step();
  }
  CHECK(a.LinkPose(0).translation().z() < 0.07);  // it landed
  for (size_t j = 0; j < model.joints.size(); ++j) {
    CHECK(a.JointPosition(static_cast<int>(j)) == b.JointPosition(static_cast<int>(j)));
  }
}

TEST_CASE("fixed and mimic joints have no motor", "[sim]") {
  const model::UrdfModel model = model::LoadUrdfModel("urdf/nao.urdf");
  BulletWorld world(model, WorldOptions{});
  CHECK_THROWS_WITH(world.SetJointMotor(model.JointIndex("RHipYawPitch"), 0, 0, 1, 0, 1),
                    Catch::Contains("'RHipYawPitch' has no motor"));
  CHECK_THROWS_AS(world.SetJointMotor(model.JointIndex("l_sole_joint"), 0, 0, 1, 0, 1), InputError);
  CHECK_THROWS_AS(world.SetJointMotor(model.JointIndex("LKneePitch"), 0, 0, 0, 0, 1), InputError);
}

TEST_CASE("bad world options are rejected by name", "[sim]") {
  const model::UrdfModel model = model::LoadUrdfModel("urdf/nao.urdf");
  WorldOptions options;
  options.dt = 0.0;
  CHECK_THROWS_WITH(BulletWorld(model, options), Catch::Contains("dt must be"));
  options = WorldOptions{};
  options.solver_iterations = 0;
  CHECK_THROWS_WITH(BulletWorld(model, options), Catch::Contains("solver_iterations"));
  options = WorldOptions{};
  options.self_collision_links = {"LPelvis", "no_such_link"};
  CHECK_THROWS_WITH(
      BulletWorld(model, options),
      Catch::Contains("self-collision link 'no_such_link' is not a link of the model"));
  options.self_collision_links = {"torso"};
  CHECK_THROWS_WITH(BulletWorld(model, options),
                    Catch::Contains("self-collision link 'torso' is part of the root body"));
}

}  // namespace
}  // namespace naowalk::sim
