#include "naowalk/render/robot_scene.hpp"

#include <cstddef>
#include <string>

#include "naowalk/common/error.hpp"

namespace naowalk::render {

namespace {

Geometry ToGeometry(const model::UrdfGeometry& geometry) {
  switch (geometry.type) {
    case model::UrdfGeometry::Type::kBox:
      return Box{0.5 * geometry.box_size};
    case model::UrdfGeometry::Type::kCylinder:
      return Cylinder{geometry.radius, geometry.length};
    case model::UrdfGeometry::Type::kSphere:
      return Sphere{geometry.radius};
    case model::UrdfGeometry::Type::kMesh:
      return MeshFile{geometry.mesh_path, geometry.mesh_scale};
  }
  NAOWALK_INVARIANT(false, "unknown URDF geometry type");
}

}  // namespace

Shape VisualShape(const model::UrdfVisual& visual, const Iso3& X_W_link) {
  Shape shape;
  shape.geometry = ToGeometry(visual.geometry);
  shape.X_WS = X_W_link * visual.X_link_geometry;
  shape.colour = Rgba{static_cast<float>(visual.rgba[0]), static_cast<float>(visual.rgba[1]),
                      static_cast<float>(visual.rgba[2]), static_cast<float>(visual.rgba[3])};
  return shape;
}

void AddRobotShapes(const model::UrdfModel& model, std::span<const Iso3> X_W_links,
                    std::vector<Shape>& shapes) {
  RequireInput(X_W_links.size() == model.links.size(), "robot link pose count",
               "the model's link count " + std::to_string(model.links.size()),
               static_cast<double>(X_W_links.size()));
  for (std::size_t i = 0; i < model.links.size(); ++i) {
    for (const model::UrdfVisual& visual : model.links[i].visuals) {
      shapes.push_back(VisualShape(visual, X_W_links[i]));
    }
  }
}

int VisualCount(const model::UrdfModel& model) {
  int count = 0;
  for (const model::UrdfLink& link : model.links) count += static_cast<int>(link.visuals.size());
  return count;
}

}  // namespace naowalk::render
