#include "naowalk/control/three_mass_model.hpp"

#include <catch2/catch.hpp>
#include <vector>

#include "naowalk/common/error.hpp"
#include "naowalk/control/balance_controller.hpp"
#include "naowalk/control/plan_check.hpp"
#include "naowalk/ik/foot_to_foot_ik.hpp"
#include "naowalk/model/mass_split.hpp"
#include "naowalk/model/standing_pose.hpp"
#include "naowalk/model/urdf_kinematics.hpp"
#include "naowalk/model/urdf_model.hpp"
#include "test_support.hpp"

namespace naowalk::control {
namespace {

ThreeMassModel NaoMasses(const model::UrdfModel& urdf) {
  const model::MassSplit split = model::SplitMass(urdf);
  return {split.total, split.leg, split.p_torso_upper_com, split.p_leg_com_offset};
}

TEST_CASE("the torso for a centre of mass puts the centre of mass there", "[control]") {
  auto rng = testing::SeededRng();
  const ThreeMassModel m{5.3, 1.2, Vec3(0.01, 0.0, 0.05)};
  for (int i = 0; i < 20; ++i) {
    const Vec2 com(testing::Uniform(rng, -0.2, 0.2), testing::Uniform(rng, -0.2, 0.2));
    const Vec2 left(testing::Uniform(rng, -0.2, 0.2), testing::Uniform(rng, -0.2, 0.2));
    const Vec2 right(testing::Uniform(rng, -0.2, 0.2), testing::Uniform(rng, -0.2, 0.2));
    const Mat3 R =
        Eigen::AngleAxisd(testing::Uniform(rng, -3, 3), Vec3::UnitZ()).toRotationMatrix();
    const Vec2 torso = TorsoForCenterOfMass(m, com, R, left, right);
    CHECK((CenterOfMass(m, torso, R, left, right) - com).norm() < 1e-12);
  }
  // Without leg masses the torso carries it all: the centre of mass is the upper body's.
  const ThreeMassModel torso_only{};
  CHECK((CenterOfMass(torso_only, {0.1, 0.2}, Mat3::Identity(), {1, 1}, {2, 2}) - Vec2(0.1, 0.2))
            .norm() < 1e-15);
  CHECK_THROWS_WITH(Validate(ThreeMassModel{5.3, 3.0, Vec3::Zero()}),
                    Catch::Contains("leg mass must be in [0, total / 2) kg"));
}

TEST_CASE(
    "the NAO's three-mass centre of mass is the URDF's within a few mm, standing and with a "
    "foot forward",
    "[control]") {
  const model::UrdfModel urdf = model::LoadUrdfModel("urdf/nao.urdf");
  const ThreeMassModel m = NaoMasses(urdf);
  ik::FootToFootIk ik;
  for (const double forward : {0.0, 0.05}) {
    // Torso 0.3 m over the left sole, the right sole `forward` ahead at the rest width.
    Iso3 X_S_torso = Iso3::Identity();
    X_S_torso.translation() = Vec3(0.0, -0.05, 0.30);
    Iso3 X_S_swing = Iso3::Identity();
    X_S_swing.translation() = Vec3(forward, -0.1, 0.0);
    const ik::IkResult r = ik.Solve(Foot::kLeft, X_S_torso, X_S_swing, BentKneeGuess(),
                                    ik::IkMethod::kLevenbergMarquardt, ik::IkOptions{});
    REQUIRE(r.status == ik::IkStatus::kConverged);
    std::vector<double> q(urdf.joints.size(), 0.0);
    for (const auto& [name, angle] : model::kNeutralUpperBody) {
      if (urdf.FindJoint(name) >= 0) q[static_cast<std::size_t>(urdf.JointIndex(name))] = angle;
    }
    for (int i = 0; i < kLegJointCount; ++i) {
      q[static_cast<std::size_t>(urdf.JointIndex(kLegJointNames[static_cast<std::size_t>(i)]))] =
          r.q[i];
    }
    // The torso frame as the world: soles and the URDF's centre of mass in it.
    const std::vector<Iso3> X = model::LinkPoses(urdf, Iso3::Identity(), q);
    const Iso3 X_T_W = X[static_cast<std::size_t>(urdf.LinkIndex("torso"))].inverse();
    const auto sole = [&](const char* link) {
      return Vec2(
          (X_T_W * X[static_cast<std::size_t>(urdf.LinkIndex(link))].translation()).head<2>());
    };
    const Vec2 truth = (X_T_W * model::CenterOfMass(urdf, X)).head<2>();
    const Vec2 three =
        CenterOfMass(m, Vec2::Zero(), Mat3::Identity(), sole("l_sole"), sole("r_sole"));
    INFO("foot forward " << forward << ": URDF " << truth.transpose() << ", three masses "
                         << three.transpose());
    CHECK((three - truth).norm() < 0.005);
  }
}

}  // namespace
}  // namespace naowalk::control
