// The joint rows (servo PD, limits, mimic coupling, friction) of src/sim/multibody_constraints,
// exercised through BulletWorld on a small inline model: a heavy block resting on the ground with
// two arms on pitch joints.
#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "naowalk/sim/bullet_world.hpp"

namespace naowalk::sim {
namespace {

constexpr double kArmMass = 1.0;
constexpr double kArmLever = 0.2;  // m, pivot to arm CoM along x

std::string BlockWithArms(double lower, double upper, const std::string& mimic) {
  const std::string arm_inertial =
      "<inertial><origin xyz=\"0.2 0 0\"/><mass value=\"1\"/>"
      "<inertia ixx=\"1e-4\" iyy=\"3e-3\" izz=\"3e-3\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial>";
  const std::string limit = "<limit lower=\"" + std::to_string(lower) + "\" upper=\"" +
                            std::to_string(upper) + "\" velocity=\"5\" effort=\"10\"/>";
  return R"(<?xml version="1.0"?>
<robot name="block">
  <link name="block"><inertial><mass value="100"/>
    <inertia ixx="1.7" iyy="1.7" izz="2.7" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><geometry><box size="0.4 0.4 0.2"/></geometry></collision></link>
  <link name="arm">)" +
         arm_inertial + R"(</link>
  <link name="other_arm">)" +
         arm_inertial + R"(</link>
  <joint name="pitch" type="revolute"><parent link="block"/><child link="arm"/>
    <origin xyz="0 0.25 0.1"/><axis xyz="0 1 0"/>)" +
         limit + R"(</joint>
  <joint name="other_pitch" type="revolute"><parent link="block"/><child link="other_arm"/>
    <origin xyz="0 -0.25 0.1"/><axis xyz="0 1 0"/>)" +
         limit + mimic + R"(</joint>
</robot>)";
}

// The block resting on the ground (its centre 0.1 m up), arms at the given angles.
void Rest(BulletWorld& world, double q_arm, double q_other) {
  Iso3 X = Iso3::Identity();
  X.translation() = Vec3(0, 0, 0.1);
  std::vector<double> q(2);
  q[static_cast<size_t>(world.Model().JointIndex("pitch"))] = q_arm;
  q[static_cast<size_t>(world.Model().JointIndex("other_pitch"))] = q_other;
  world.SetState(X, q);
}

// Gravity's torque about +y on an arm at angle q (rad) whose CoM is kArmLever along x.
double GravityTorque(double q, double g) { return kArmMass * g * kArmLever * std::cos(q); }

TEST_CASE("servo: the soft PD settles where its torque balances gravity", "[sim]") {
  const model::UrdfModel model = model::ParseUrdfModel(BlockWithArms(-3, 3, ""), ".", "block");
  WorldOptions options;
  BulletWorld world(model, options);
  const int arm = model.JointIndex("pitch");
  const int other = model.JointIndex("other_pitch");
  Rest(world, 0.0, 0.0);
  const double stiffness = 200.0;
  for (int k = 0; k < 3000; ++k) {
    world.SetJointMotor(arm, 0.0, 0.0, stiffness, 5.0, 10.0);
    world.SetJointMotor(other, 0.0, 0.0, stiffness, 5.0, 10.0);
    world.Step();
  }
  // Equilibrium: stiffness (0 - q) + gravity torque(q) = 0, solved by Newton.
  double q = 0.0;
  for (int i = 0; i < 20; ++i) {
    const double f = -stiffness * q + GravityTorque(q, options.gravity);
    const double df = -stiffness - kArmMass * options.gravity * kArmLever * std::sin(q);
    q -= f / df;
  }
  CHECK(q == Approx(0.0098).epsilon(0.01));
  // The servo holds the arm's weight exactly; its sag is the PD's (within 1 %: Bullet's step
  // leaves the damping term a small share of the static torque).
  const double q_arm = world.JointPosition(arm);
  CHECK(world.JointMotorTorque(arm) ==
        Approx(-GravityTorque(q_arm, options.gravity)).epsilon(1e-6));
  CHECK(q_arm == Approx(q).epsilon(0.01));
}

TEST_CASE("servo: the torque bound holds and a weak servo lets the arm drop", "[sim]") {
  const model::UrdfModel model = model::ParseUrdfModel(BlockWithArms(-0.5, 0.5, ""), ".", "block");
  WorldOptions options;
  BulletWorld world(model, options);
  const int arm = model.JointIndex("pitch");
  const int other = model.JointIndex("other_pitch");
  Rest(world, 0.0, 0.0);
  for (int k = 0; k < 2000; ++k) {
    world.SetJointMotor(arm, 0.0, 0.0, 200.0, 5.0, 1.0);  // gravity needs 1.96 N m
    world.SetJointMotor(other, 0.0, 0.0, 200.0, 5.0, 10.0);
    world.Step();
    REQUIRE(std::abs(world.JointMotorTorque(arm)) <= 1.0 + 1e-12);
  }
  CHECK(world.JointPosition(arm) == Approx(0.5).margin(1e-3));  // resting on its upper limit
  CHECK(world.JointMotorTorque(arm) == Approx(-1.0));
  CHECK(world.JointPosition(other) == Approx(0.0098).margin(1e-3));  // the strong one holds
}

TEST_CASE("limits: a free arm falls onto its limit and stays there", "[sim]") {
  const model::UrdfModel model = model::ParseUrdfModel(BlockWithArms(-0.5, 0.5, ""), ".", "block");
  BulletWorld world(model, WorldOptions{});
  const int arm = model.JointIndex("pitch");
  const int other = model.JointIndex("other_pitch");
  Rest(world, -0.4, 0.0);
  double highest = -1.0;
  for (int k = 0; k < 2000; ++k) {
    world.SetJointMotor(arm, 0.0, 0.0, 1.0, 0.0, 0.0);  // free
    world.SetJointMotor(other, 0.0, 0.0, 200.0, 5.0, 10.0);
    world.Step();
    highest = std::max(highest, world.JointPosition(arm));
  }
  CHECK(highest < 0.5 + 2e-3);
  CHECK(world.JointPosition(arm) == Approx(0.5).margin(1e-4));
  CHECK(std::abs(world.JointVelocity(arm)) < 1e-3);
}

TEST_CASE("mimic: the coupled arm follows multiplier and offset under gravity", "[sim]") {
  const std::string mimic = "<mimic joint=\"pitch\" multiplier=\"-0.5\" offset=\"0.1\"/>";
  const model::UrdfModel model = model::ParseUrdfModel(BlockWithArms(-3, 3, mimic), ".", "block");
  REQUIRE(model.DegreesOfFreedom() == 1);
  BulletWorld world(model, WorldOptions{});
  const int arm = model.JointIndex("pitch");
  const int other = model.JointIndex("other_pitch");
  Rest(world, 0.0, 0.1);
  double worst = 0.0;
  for (int k = 0; k < 1500; ++k) {
    const double target = k < 500 ? 0.0 : 0.8;  // a jump: both arms swing
    world.SetJointMotor(arm, target, 0.0, 200.0, 5.0, 10.0);
    world.Step();
    worst = std::max(
        worst, std::abs(world.JointPosition(other) - (-0.5 * world.JointPosition(arm) + 0.1)));
  }
  CHECK(world.JointPosition(arm) == Approx(0.8).margin(0.02));
  CHECK(worst < 1e-5);
}

TEST_CASE("mimic: a compliant coupling gives the mimic joint a motor of its own", "[sim]") {
  const std::string mimic = "<mimic joint=\"pitch\" multiplier=\"1\" offset=\"0\"/>";
  const model::UrdfModel model = model::ParseUrdfModel(BlockWithArms(-3, 3, mimic), ".", "block");
  WorldOptions options;
  options.compliant_couplings = {"other_pitch"};
  BulletWorld world(model, options);
  const int arm = model.JointIndex("pitch");
  const int other = model.JointIndex("other_pitch");
  Rest(world, 0.0, 0.0);
  // Two springs to one motor side at 0: each branch sags under its own arm's weight alone, and a
  // weaker branch sags further (a hard coupling would hold the two equal).
  for (int k = 0; k < 3000; ++k) {
    world.SetJointMotor(arm, 0.0, 0.0, 200.0, 5.0, 10.0);
    world.SetJointMotor(other, 0.0, 0.0, 100.0, 5.0, 10.0);
    world.Step();
  }
  CHECK(world.JointPosition(arm) == Approx(0.0098).epsilon(0.02));
  CHECK(world.JointPosition(other) == Approx(0.0196).epsilon(0.02));
  // Only a mimic joint can have a compliant coupling.
  options.compliant_couplings = {"pitch"};
  CHECK_THROWS_WITH(BulletWorld(model, options), Catch::Contains("'pitch' is not a mimic joint"));
}

TEST_CASE("friction: Coulomb holds a load below it (creeping) and lets a larger one fall",
          "[sim]") {
  const model::UrdfModel model = model::ParseUrdfModel(BlockWithArms(-3, 3, ""), ".", "block");
  const double g = WorldOptions{}.gravity;
  const double held = GravityTorque(0.0, g);  // 1.96 N m on a level arm
  for (const double coulomb : {1.2 * held, 0.5 * held}) {
    WorldOptions options;
    options.joint_friction = {{"pitch", coulomb, 0.0}};
    BulletWorld world(model, options);
    const int arm = model.JointIndex("pitch");
    const int other = model.JointIndex("other_pitch");
    Rest(world, 0.0, 0.0);
    double lowest = -1e9;
    for (int k = 0; k < 300; ++k) {
      world.SetJointMotor(arm, 0.0, 0.0, 1.0, 0.0, 0.0);  // no motor torque: friction alone
      world.SetJointMotor(other, 0.0, 0.0, 200.0, 5.0, 10.0);
      world.Step();
      lowest = std::max(lowest, world.JointPosition(arm));  // + is down for this arm
    }
    if (coulomb > held) {
      // Held: it creeps at the regularised speed, load / Coulomb x 0.01 rad/s.
      CHECK(world.JointVelocity(arm) == Approx(held / coulomb * 0.01).epsilon(0.05));
    } else {
      // Falling under gravity less friction, (G cos q - F) / I = 23 rad/s^2 at first.
      CHECK(lowest > 0.5);
    }
  }
}

TEST_CASE("friction: the viscous row brakes a free arm as -b v", "[sim]") {
  const model::UrdfModel model = model::ParseUrdfModel(BlockWithArms(-3, 3, ""), ".", "block");
  const double viscous = 0.2;  // N m s/rad
  WorldOptions options;
  options.gravity = 0.0;  // the arm spins freely but for the damper
  options.joint_friction = {{"pitch", 0.0, viscous}};
  BulletWorld world(model, options);
  const int arm = model.JointIndex("pitch");
  const int other = model.JointIndex("other_pitch");
  Rest(world, 0.0, 0.0);
  // Spin the arm up with its motor, then release it: v decays as exp(-b t / I) with I the arm's
  // inertia about the pivot, iyy + m r^2 = 3e-3 + 0.04 kg m^2 (the heavy block barely moves).
  for (int k = 0; k < 200; ++k) {
    world.SetJointMotor(arm, 0.0, 2.0, 1e-6, 10.0, 10.0);
    world.SetJointMotor(other, 0.0, 0.0, 200.0, 5.0, 10.0);
    world.Step();
  }
  const double v0 = world.JointVelocity(arm);
  REQUIRE(v0 > 1.5);
  const int steps = 100;
  for (int k = 0; k < steps; ++k) {
    world.SetJointMotor(arm, 0.0, 0.0, 1.0, 0.0, 0.0);
    world.SetJointMotor(other, 0.0, 0.0, 200.0, 5.0, 10.0);
    world.Step();
  }
  const double inertia = 3e-3 + kArmMass * kArmLever * kArmLever;
  const double t = steps * options.dt;
  CHECK(world.JointVelocity(arm) == Approx(v0 * std::exp(-viscous * t / inertia)).epsilon(0.03));
}

TEST_CASE("friction: bad figures and joints are refused by name", "[sim]") {
  const model::UrdfModel model = model::ParseUrdfModel(BlockWithArms(-3, 3, ""), ".", "block");
  WorldOptions options;
  options.joint_friction = {{"elbow", 0.1, 0.0}};
  CHECK_THROWS_WITH(BulletWorld(model, options), Catch::Contains("'elbow' is not a movable joint"));
  options.joint_friction = {{"pitch", -0.1, 0.0}};
  CHECK_THROWS_WITH(BulletWorld(model, options), Catch::Contains("joint coulomb friction"));
  options.joint_friction = {{"pitch", 0.0, std::nan("")}};
  CHECK_THROWS_WITH(BulletWorld(model, options), Catch::Contains("joint viscous friction"));
}

}  // namespace
}  // namespace naowalk::sim
