#include "naowalk/model/mass_split.hpp"

#include <catch2/catch.hpp>
#include <cmath>

#include "naowalk/model/urdf_model.hpp"

namespace naowalk::model {
namespace {

TEST_CASE("the NAO's mass splits into two legs and the rest, the bent knees ahead", "[model]") {
  const UrdfModel urdf = LoadUrdfModel("urdf/nao.urdf");
  const MassSplit split = SplitMass(urdf);
  CHECK(split.total == Approx(urdf.TotalMass()));
  CHECK(split.leg > 0.9);  // each NAO leg is about 1.2 kg of its 5.3
  CHECK(split.leg < 1.5);
  // The upper body's centre of mass lies above the torso origin, near its middle.
  CHECK(split.p_torso_upper_com.z() > 0.0);
  CHECK(std::abs(split.p_torso_upper_com.y()) < 1e-3);  // left and right alike
  // Bent knees put the leg's mass ahead of the torso-sole line.
  CHECK(split.p_leg_com_offset.x() > 0.0);
}

}  // namespace
}  // namespace naowalk::model
