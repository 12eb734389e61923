#pragma once
// A robot's URDF visual geometry as renderer shapes, placed by world link poses.

#include <span>
#include <vector>

#include "naowalk/common/types.hpp"
#include "naowalk/model/urdf_model.hpp"
#include "naowalk/render/scene.hpp"

namespace naowalk::render {

// The shape of one URDF visual of a link at X_W_link (world pose of the link frame, m): the box,
// cylinder, sphere or mesh of the visual, placed at X_W_link * visual.X_link_geometry, in the
// visual's colour (its URDF rgba).
Shape VisualShape(const model::UrdfVisual& visual, const Iso3& X_W_link);

// Appends one shape per visual of every link of model to shapes, in link order then visual order.
// X_W_links holds one world pose per model link (UrdfModel::links order, as model::LinkPoses gives
// them); InputError when its size differs from the link count.
void AddRobotShapes(const model::UrdfModel& model, std::span<const Iso3> X_W_links,
                    std::vector<Shape>& shapes);

// Number of visuals over all links of model: the shapes AddRobotShapes appends.
int VisualCount(const model::UrdfModel& model);

}  // namespace naowalk::render
