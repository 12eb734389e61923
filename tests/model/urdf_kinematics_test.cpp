#include "naowalk/model/urdf_kinematics.hpp"

#include <catch2/catch.hpp>
#include <numbers>

#include "naowalk/common/error.hpp"
#include "test_support.hpp"

namespace naowalk::model {
namespace {

using testing::MaxAbsDiff;

Vec3 Position(const UrdfModel& model, const std::vector<Iso3>& X_W, const char* link) {
  return X_W[static_cast<size_t>(model.LinkIndex(link))].translation();
}

TEST_CASE("zero pose: soles and hand points at the reference's derived positions", "[model]") {
  const UrdfModel model = LoadUrdfModel("urdf/nao.urdf");
  const std::vector<double> q(model.joints.size(), 0.0);
  const std::vector<Iso3> X_T = LinkPoses(model, Iso3::Identity(), q);
  // NAO reference §1.1: sole at (0, +-50, -333.09) mm with FootHeight 45.19; left hand point
  // (218.70, 113.00, 87.69) mm.
  CHECK(MaxAbsDiff(Position(model, X_T, "l_sole"), Vec3(0, 0.05, -0.33309)) < 1e-12);
  CHECK(MaxAbsDiff(Position(model, X_T, "r_sole"), Vec3(0, -0.05, -0.33309)) < 1e-12);
  CHECK(MaxAbsDiff(Position(model, X_T, "l_gripper"), Vec3(0.2187, 0.113, 0.08769)) < 1e-12);
  CHECK(MaxAbsDiff(Position(model, X_T, "r_gripper"), Vec3(0.2187, -0.113, 0.08769)) < 1e-12);
  // Every joint frame is parallel to the torso at the zero pose.
  for (const Iso3& X : X_T) CHECK(MaxAbsDiff(X.linear(), Mat3::Identity()) < 1e-15);
}

TEST_CASE("a right-angle knee swings the tibia backwards", "[model]") {
  const UrdfModel model = LoadUrdfModel("urdf/nao.urdf");
  std::vector<double> q(model.joints.size(), 0.0);
  q[static_cast<size_t>(model.JointIndex("LKneePitch"))] = std::numbers::pi / 2;
  const std::vector<Iso3> X_T = LinkPoses(model, Iso3::Identity(), q);
  // Knee at (0, 0.05, -0.185); the tibia (0.1029) and foot height (0.04519) now point along -x.
  CHECK(MaxAbsDiff(Position(model, X_T, "l_ankle"), Vec3(-0.1029, 0.05, -0.185)) < 1e-12);
  CHECK(MaxAbsDiff(Position(model, X_T, "l_sole"), Vec3(-0.14809, 0.05, -0.185)) < 1e-12);
}

TEST_CASE("mimic joints follow their master whatever their own entry says", "[model]") {
  const UrdfModel model = LoadUrdfModel("urdf/nao.urdf");
  const size_t left = static_cast<size_t>(model.JointIndex("LHipYawPitch"));
  const size_t right = static_cast<size_t>(model.JointIndex("RHipYawPitch"));
  std::vector<double> q(model.joints.size(), 0.0);
  q[left] = 0.3;
  q[right] = -1.0;  // ignored
  const std::vector<double> resolved = ResolveMimics(model, q);
  CHECK(resolved[right] == 0.3);
  const std::vector<Iso3> X_T = LinkPoses(model, Iso3::Identity(), q);
  const Mat3 expected = Eigen::AngleAxisd(0.3, model.joints[right].axis).toRotationMatrix();
  CHECK(MaxAbsDiff(X_T[static_cast<size_t>(model.LinkIndex("RPelvis"))].linear(), expected) <
        1e-15);
}

TEST_CASE("link poses move rigidly with the root pose", "[model]") {
  const UrdfModel model = LoadUrdfModel("urdf/nao.urdf");
  auto rng = testing::SeededRng();
  std::vector<double> q(model.joints.size());
  for (double& x : q) x = testing::Uniform(rng, -1.0, 1.0);
  Iso3 X_W_root = Iso3::Identity();
  X_W_root.linear() = Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  X_W_root.translation() = Vec3(0.4, -0.2, 0.3);
  const std::vector<Iso3> X_T = LinkPoses(model, Iso3::Identity(), q);
  const std::vector<Iso3> X_W = LinkPoses(model, X_W_root, q);
  for (size_t l = 0; l < X_W.size(); ++l) {
    CHECK(MaxAbsDiff((X_W_root * X_T[l]).matrix(), X_W[l].matrix()) < 1e-14);
  }
  CHECK(MaxAbsDiff(CenterOfMass(model, X_W), X_W_root * CenterOfMass(model, X_T)) < 1e-14);
}

TEST_CASE("the zero-pose CoM is the mass-weighted mean of the link CoMs", "[model]") {
  const UrdfModel model = LoadUrdfModel("urdf/nao.urdf");
  const std::vector<double> q(model.joints.size(), 0.0);
  const std::vector<Iso3> X_T = LinkPoses(model, Iso3::Identity(), q);
  // At the zero pose all frames are parallel: CoM = sum m (origin + c) / M.
  Vec3 sum = Vec3::Zero();
  for (size_t l = 0; l < X_T.size(); ++l) {
    const UrdfInertial& inertial = model.links[l].inertial;
    sum += inertial.mass * (X_T[l].translation() + inertial.p_link_com);
  }
  const Vec3 com = CenterOfMass(model, X_T);
  CHECK(MaxAbsDiff(com, Vec3(sum / model.TotalMass())) < 1e-15);
  CHECK(std::abs(com.y()) < 1e-4);  // the V5 model is nearly symmetric
}

TEST_CASE("a wrong number of joint angles is an input error", "[model]") {
  const UrdfModel model = LoadUrdfModel("urdf/nao.urdf");
  const std::vector<double> q(3, 0.0);
  CHECK_THROWS_AS(LinkPoses(model, Iso3::Identity(), q), InputError);
}

}  // namespace
}  // namespace naowalk::model
