#include "naowalk/control/three_mass_model.hpp"

#include "naowalk/common/error.hpp"

namespace naowalk::control {

void Validate(const ThreeMassModel& m) {
  RequireFinite("total mass", m.total);
  RequireInput(m.total > 0.0, "total mass", "> 0 kg", m.total);
  RequireFinite("leg mass", m.leg);
  RequireInput(m.leg >= 0.0 && 2.0 * m.leg < m.total, "leg mass", "in [0, total / 2) kg", m.leg);
  for (int i = 0; i < 3; ++i) {
    RequireFinite("upper body centre of mass", m.p_torso_upper_com[i]);
    RequireFinite("leg centre of mass offset", m.p_leg_com_offset[i]);
  }
}

namespace {

// The parts of M c that do not move with the torso: M_u R u + m_l (R o_L + R o_R), the legs'
// offsets o_L and its mirror o_R (the lateral parts cancel).
Vec2 FixedMoment(const ThreeMassModel& m, const Mat3& R_torso) {
  const Vec3 legs(2.0 * m.p_leg_com_offset.x(), 0.0, 2.0 * m.p_leg_com_offset.z());
  return (R_torso * (m.Upper() * m.p_torso_upper_com + m.leg * legs)).head<2>();
}

}  // namespace

// M c = M_u (p + R u) + m_l ((p + f_L) / 2 + R o_L + (p + f_R) / 2 + R o_R)
//     = (M_u + m_l) p + (m_l / 2) (f_L + f_R) + FixedMoment.
Vec2 CenterOfMass(const ThreeMassModel& m, const Vec2& p_torso, const Mat3& R_torso,
                  const Vec2& p_left, const Vec2& p_right) {
  return ((m.Upper() + m.leg) * p_torso + 0.5 * m.leg * (p_left + p_right) +
          FixedMoment(m, R_torso)) /
         m.total;
}

Vec2 TorsoForCenterOfMass(const ThreeMassModel& m, const Vec2& com, const Mat3& R_torso,
                          const Vec2& p_left, const Vec2& p_right) {
  return (m.total * com - 0.5 * m.leg * (p_left + p_right) - FixedMoment(m, R_torso)) /
         (m.Upper() + m.leg);
}

double CenterOfMassHeight(const ThreeMassModel& m, double torso_height) {
  return ((m.Upper() + m.leg) * torso_height + m.Upper() * m.p_torso_upper_com.z() +
          2.0 * m.leg * m.p_leg_com_offset.z()) /
         m.total;
}

}  // namespace naowalk::control
