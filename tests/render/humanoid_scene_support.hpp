#pragma once
// A crude standing humanoid of 31 boxes, cylinders and spheres (NAO-sized, feet on z = 0) with the
// floor overlays of a walk picture, shared by the render tests and the render benchmark.

#include <cmath>
#include <numbers>
#include <string>

#include "naowalk/render/scene.hpp"

namespace naowalk::testing {

inline Iso3 At(double x, double y, double z) {
  Iso3 X = Iso3::Identity();
  X.translation() = Vec3(x, y, z);
  return X;
}

// A pose at (x, y, z) whose z axis is turned onto the world's `axis` (0 = x, 1 = y, 2 = z).
inline Iso3 AlongAxis(double x, double y, double z, int axis) {
  Iso3 X = At(x, y, z);
  if (axis == 0)
    X.linear() = Eigen::AngleAxisd(0.5 * std::numbers::pi, Vec3::UnitY()).toRotationMatrix();
  if (axis == 1)
    X.linear() = Eigen::AngleAxisd(-0.5 * std::numbers::pi, Vec3::UnitX()).toRotationMatrix();
  return X;
}

// The humanoid's solids, centred on the world z axis, facing +x.
inline std::vector<render::Shape> HumanoidShapes() {
  using render::Box;
  using render::Cylinder;
  using render::Shape;
  using render::Sphere;
  const render::Rgba body = render::palette::kRobot;
  const render::Rgba joint{0.35F, 0.35F, 0.40F, 1.0F};
  const render::Rgba accent{0.20F, 0.45F, 0.85F, 1.0F};
  std::vector<Shape> shapes;
  shapes.push_back({Box{Vec3(0.05, 0.07, 0.08)}, At(0.0, 0.0, 0.40), body});     // torso
  shapes.push_back({Box{Vec3(0.04, 0.06, 0.03)}, At(0.0, 0.0, 0.29), accent});   // pelvis
  shapes.push_back({Cylinder{0.015, 0.03}, At(0.0, 0.0, 0.495), joint});         // neck
  shapes.push_back({Sphere{0.055}, At(0.0, 0.0, 0.56), body});                   // head
  shapes.push_back({Sphere{0.01}, At(0.05, 0.02, 0.57), accent});                // eye
  shapes.push_back({Sphere{0.01}, At(0.05, -0.02, 0.57), accent});               // eye
  shapes.push_back({Box{Vec3(0.03, 0.02, 0.01)}, At(0.0, 0.0, 0.625), accent});  // crown
  for (const double side : {1.0, -1.0}) {
    const double y_arm = side * 0.10;
    shapes.push_back({Sphere{0.025}, At(0.0, y_arm, 0.46), joint});                    // shoulder
    shapes.push_back({Cylinder{0.02, 0.09}, At(0.0, y_arm, 0.40), body});              // upper arm
    shapes.push_back({Sphere{0.018}, At(0.0, y_arm, 0.35), joint});                    // elbow
    shapes.push_back({Cylinder{0.017, 0.05}, AlongAxis(0.03, y_arm, 0.35, 0), body});  // forearm
    shapes.push_back({Box{Vec3(0.02, 0.01, 0.02)}, At(0.075, y_arm, 0.35), accent});   // hand
    const double y_leg = side * 0.05;
    shapes.push_back({Sphere{0.025}, At(0.0, y_leg, 0.26), joint});                       // hip
    shapes.push_back({Cylinder{0.025, 0.09}, At(0.0, y_leg, 0.20), body});                // thigh
    shapes.push_back({Sphere{0.024}, At(0.0, y_leg, 0.145), joint});                      // knee
    shapes.push_back({Cylinder{0.022, 0.08}, At(0.0, y_leg, 0.095), body});               // shin
    shapes.push_back({Sphere{0.02}, At(0.0, y_leg, 0.055), joint});                       // ankle
    shapes.push_back({Box{Vec3(0.08, 0.044, 0.0225)}, At(0.02, y_leg, 0.0225), accent});  // foot
    shapes.push_back({Cylinder{0.012, 0.05}, AlongAxis(0.0, y_leg, 0.26, 1), joint});  // hip axle
  }
  return shapes;
}

// The humanoid with its two footprints, the area of support, both CoPs, a CoM path and text.
inline render::Scene HumanoidScene() {
  render::Scene scene;
  scene.shapes = HumanoidShapes();
  for (const double side : {1.0, -1.0}) {
    render::Footprint footprint;
    footprint.X_WF = At(0.02, side * 0.05, 0.0);
    scene.footprints.push_back(footprint);
  }
  render::FloorPolygon support;
  support.vertices_W = {Vec2(-0.06, -0.094), Vec2(0.10, -0.094), Vec2(0.10, 0.094),
                        Vec2(-0.06, 0.094)};
  scene.polygons.push_back(support);
  render::Marker measured;
  measured.p_W = Vec3(0.015, 0.004, 0.0);
  render::Marker truth;
  truth.p_W = Vec3(0.025, -0.006, 0.0);
  truth.style = render::MarkerStyle::kCross;
  truth.colour = render::palette::kTrueCop;
  scene.markers = {measured, truth};
  render::Polyline com_path;
  for (int i = 0; i <= 20; ++i) {
    com_path.points_W.emplace_back(0.05 * i, 0.02 * std::sin(0.6 * i), 0.0);
  }
  scene.polylines.push_back(com_path);
  scene.text.lines = {"t = 1.240 s", "step 3 (left support)", "margin +0.021 m"};
  return scene;
}

}  // namespace naowalk::testing
