#pragma once
// A standing pose by planar leg geometry: feet straight below the hips, soles flat and parallel
// to the torso, knees bent so that the torso frame is a given height above the soles. Exact for
// that pose (hip roll, ankle roll and HipYawPitch stay 0).

#include <string_view>
#include <utility>

#include "naowalk/common/nao_layout.hpp"
#include "naowalk/model/urdf_model.hpp"

namespace naowalk::model {

// The neutral pose of the joints other than the legs, as NaoSim::PlaceStanding sets it (and the
// renderer redraws logged walks with): head straight, arms hanging at the sides with slightly
// bent elbows, hands closed. rad; joints missing from a model are skipped by both.
inline constexpr std::pair<std::string_view, double> kNeutralUpperBody[] = {
    {"HeadYaw", 0.0},         {"HeadPitch", 0.0},  {"LShoulderPitch", 1.4},
    {"LShoulderRoll", 0.15},  {"LElbowYaw", -1.2}, {"LElbowRoll", -0.5},
    {"LWristYaw", 0.0},       {"LHand", 0.0},      {"RShoulderPitch", 1.4},
    {"RShoulderRoll", -0.15}, {"RElbowYaw", 1.2},  {"RElbowRoll", 0.5},
    {"RWristYaw", 0.0},       {"RHand", 0.0}};

// Leg angles (LegAngles order) putting the torso origin torso_height (m) above both soles.
// Lengths come from the model's joint origins (hip offset z, thigh, tibia, foot height). Throws
// InputError when the model lacks the NAO leg joints or the height cannot be reached.
LegAngles StandingLegAngles(const UrdfModel& model, double torso_height);

}  // namespace naowalk::model
