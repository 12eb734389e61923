#pragma once
// The NAO's leg joints and foot sensors as every module indexes them. Figures from the NAO
// reference (H25 V5): joint order of NAOqi's leg chains, FSR positions of the Aldebaran FSR page.

#include <array>
#include <string_view>

#include "naowalk/common/types.hpp"

namespace naowalk {

// The 12 leg joints, left leg then right leg, each torso -> foot in NAOqi order.
// LHipYawPitch and RHipYawPitch are one motor: their angles are always equal.
inline constexpr int kLegJointCount = 12;
inline constexpr int kJointsPerLeg = 6;
using LegAngles = Eigen::Matrix<double, kLegJointCount, 1>;  // rad

// Index of a joint inside one leg (add LegOffset(foot) for the 12-vector).
enum LegJoint : int {
  kHipYawPitch = 0,
  kHipRoll = 1,
  kHipPitch = 2,
  kKneePitch = 3,
  kAnklePitch = 4,
  kAnkleRoll = 5,
};

// First index of a leg's joints inside LegAngles.
constexpr int LegOffset(Foot foot) { return foot == Foot::kLeft ? 0 : kJointsPerLeg; }

inline constexpr std::array<std::string_view, kLegJointCount> kLegJointNames = {
    "LHipYawPitch", "LHipRoll", "LHipPitch", "LKneePitch", "LAnklePitch", "LAnkleRoll",
    "RHipYawPitch", "RHipRoll", "RHipPitch", "RKneePitch", "RAnklePitch", "RAnkleRoll"};

// FootHeight: AnkleRoll axis to sole, 45.19 mm (Aldebaran V3.3+ value; the ros-naoqi URDF's
// 45.11 mm is the V3.2 value). The DH model, the URDF and the FSR frames all use 45.19 mm.
inline constexpr double kFootHeight = 0.04519;

// The 8 force-sensitive resistors: left foot then right foot, each FL, FR, RL, RR.
inline constexpr int kFsrCount = 8;
inline constexpr int kFsrPerFoot = 4;
using FsrForces = Eigen::Matrix<double, kFsrCount, 1>;  // N, normal force on each sensor

// First index of a foot's sensors inside FsrForces.
constexpr int FsrOffset(Foot foot) { return foot == Foot::kLeft ? 0 : kFsrPerFoot; }

inline constexpr std::array<std::string_view, kFsrCount> kFsrNames = {
    "LFsrFL", "LFsrFR", "LFsrRL", "LFsrRR", "RFsrFL", "RFsrFR", "RFsrRL", "RFsrRR"};

// Sensor positions (x, y) in the sole frame of their own foot (the sole frame is the ankle frame
// moved FootHeight down; sensors lie in the sole plane, z = 0), m.
inline constexpr std::array<std::array<double, 2>, kFsrCount> kFsrPositionsInSole = {
    {{0.07025, 0.0299},
     {0.07025, -0.0231},
     {-0.03025, 0.0299},
     {-0.02965, -0.0191},
     {0.07025, 0.0231},
     {0.07025, -0.0299},
     {-0.03025, 0.0191},
     {-0.02965, -0.0299}}};

// The sole as a box in the sole frame (B-Human's edge distances): 114 mm to the front,
// 48 mm to the back, 38 mm to the inner edge, 48 mm to the outer edge. m.
struct SoleOutline {
  double front = 0.114;
  double back = 0.048;
  double inner = 0.038;
  double outer = 0.048;
  // Sole-frame y of the left (+y) and right (-y) edges of this foot's sole.
  constexpr double YMax(Foot foot) const { return foot == Foot::kLeft ? outer : inner; }
  constexpr double YMin(Foot foot) const { return foot == Foot::kLeft ? -inner : -outer; }
};

}  // namespace naowalk
