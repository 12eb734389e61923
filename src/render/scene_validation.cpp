#include "naowalk/render/scene_validation.hpp"

#include <cmath>
#include <string>
#include <type_traits>

#include "naowalk/common/error.hpp"

namespace naowalk::render {

namespace {

constexpr double kMaxLineWidthPx = 64.0;
constexpr double kMaxFloorHalfSize = 100.0;

template <typename Matrix>
void RequireAllFinite(const Matrix& m, const std::string& name) {
  for (Eigen::Index i = 0; i < m.size(); ++i) RequireFinite(name, m.data()[i]);
}

void RequirePositive(double value, const std::string& name, const char* unit) {
  RequireInput(std::isfinite(value) && value > 0.0, name, std::string("finite and > 0 ") + unit,
               value);
}

void RequireLineWidth(double width_px, const std::string& name) {
  RequireInput(width_px > 0.0 && width_px <= kMaxLineWidthPx, name, "in (0, 64] pixels", width_px);
}

void ValidateGeometry(const Geometry& geometry, const std::string& name) {
  std::visit(
      [&name](const auto& g) {
        using G = std::decay_t<decltype(g)>;
        if constexpr (std::is_same_v<G, Box>) {
          const char* axes[] = {"x", "y", "z"};
          for (int i = 0; i < 3; ++i) {
            RequirePositive(g.half_extents[i], name + " box half_extents." + axes[i], "m");
          }
        } else if constexpr (std::is_same_v<G, Cylinder>) {
          RequirePositive(g.radius, name + " cylinder radius", "m");
          RequirePositive(g.length, name + " cylinder length", "m");
        } else if constexpr (std::is_same_v<G, Sphere>) {
          RequirePositive(g.radius, name + " sphere radius", "m");
        } else {
          static_assert(std::is_same_v<G, MeshFile>);
          if (g.path.empty()) throw InputError(name + " mesh path must not be empty");
          for (int i = 0; i < 3; ++i) {
            RequireInput(std::isfinite(g.scale[i]) && g.scale[i] != 0.0, name + " mesh scale",
                         "finite and non-zero", g.scale[i]);
          }
        }
      },
      geometry);
}

}  // namespace

void Validate(const Scene& scene) {
  for (std::size_t i = 0; i < scene.shapes.size(); ++i) {
    const Shape& shape = scene.shapes[i];
    const std::string name = "shape " + std::to_string(i);
    ValidateGeometry(shape.geometry, name);
    RequireAllFinite(shape.X_WS.matrix(), name + " pose X_WS");
    RequireColour(shape.colour, name + " colour");
  }
  const Floor& floor = scene.floor;
  RequireAllFinite(floor.centre_W, "floor centre_W");
  RequireInput(floor.half_size > 0.0 && floor.half_size <= kMaxFloorHalfSize, "floor half_size",
               "in (0, 100] m", floor.half_size);
  RequireInput(floor.minor_half_size >= 0.0 && std::isfinite(floor.minor_half_size),
               "floor minor_half_size", "finite and >= 0 m", floor.minor_half_size);
  RequireColour(floor.colour, "floor colour");
  RequireColour(floor.major_line, "floor major_line");
  RequireColour(floor.minor_line, "floor minor_line");
  for (std::size_t i = 0; i < scene.footprints.size(); ++i) {
    const Footprint& footprint = scene.footprints[i];
    const std::string name = "footprint " + std::to_string(i);
    RequireAllFinite(footprint.X_WF.matrix(), name + " pose X_WF");
    RequirePositive(footprint.size.x(), name + " length", "m");
    RequirePositive(footprint.size.y(), name + " width", "m");
    RequireColour(footprint.outline, name + " outline");
    RequireColour(footprint.fill, name + " fill");
    RequireLineWidth(footprint.line_width_px, name + " line_width_px");
  }
  for (std::size_t i = 0; i < scene.polygons.size(); ++i) {
    const FloorPolygon& polygon = scene.polygons[i];
    const std::string name = "polygon " + std::to_string(i);
    for (const Vec2& vertex : polygon.vertices_W) RequireAllFinite(vertex, name + " vertex");
    RequireColour(polygon.outline, name + " outline");
    RequireColour(polygon.fill, name + " fill");
    RequireLineWidth(polygon.line_width_px, name + " line_width_px");
  }
  for (std::size_t i = 0; i < scene.markers.size(); ++i) {
    const Marker& marker = scene.markers[i];
    const std::string name = "marker " + std::to_string(i);
    RequireAllFinite(marker.p_W, name + " p_W");
    RequirePositive(marker.radius, name + " radius", "m");
    RequireColour(marker.colour, name + " colour");
  }
  for (std::size_t i = 0; i < scene.polylines.size(); ++i) {
    const Polyline& polyline = scene.polylines[i];
    const std::string name = "polyline " + std::to_string(i);
    for (const Vec3& point : polyline.points_W) RequireAllFinite(point, name + " point");
    RequireColour(polyline.colour, name + " colour");
    RequireLineWidth(polyline.line_width_px, name + " line_width_px");
  }
  RequireColour(scene.text.colour, "text colour");
  RequireColour(scene.text.background, "text background");
}

}  // namespace naowalk::render
