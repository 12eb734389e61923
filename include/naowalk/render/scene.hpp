#pragma once
// A plain description of one rendered frame: solid shapes, the floor with its metric grid, overlay
// geometry drawn on the floor (footprints, area of support, CoP markers, paths) and overlay text.
// World frame W: x forward, y left, z up, metres; the floor is the plane z = 0.

#include <string>
#include <variant>
#include <vector>

#include "naowalk/common/types.hpp"
#include "naowalk/render/colour.hpp"

namespace naowalk::render {

// A box centred on its shape frame, edges along the frame axes; half extents along x, y, z (m).
struct Box {
  Vec3 half_extents{0.05, 0.05, 0.05};
};

// A closed cylinder centred on its shape frame with its axis along the frame's z; radius and full
// length (m), as a URDF <cylinder>.
struct Cylinder {
  double radius = 0.05;
  double length = 0.1;
};

// A sphere centred on its shape frame; radius (m).
struct Sphere {
  double radius = 0.05;
};

// A triangle mesh read from a file by assimp (STL, COLLADA, OBJ, ...), vertices in the shape frame
// multiplied per axis by scale (URDF <mesh scale>). A renderer reads each path once and caches it.
struct MeshFile {
  std::string path;
  Vec3 scale{1.0, 1.0, 1.0};
};

// The geometry of one shape.
using Geometry = std::variant<Box, Cylinder, Sphere, MeshFile>;

// One lit solid: geometry placed by X_WS (pose of the shape frame S in the world) and its colour.
// Opaque shapes are drawn first, translucent ones (colour.a < 1) after them in the given order.
struct Shape {
  Geometry geometry;
  Iso3 X_WS = Iso3::Identity();
  Rgba colour = palette::kRobot;
};

// The floor plane z = 0: a square of half_size (m) around centre_W with lines every 1 m (major)
// and, within min(minor_half_size, half_size) (m) of centre_W, every 0.1 m (minor). The lines lie
// on whole metres and decimetres of the world whatever the centre, so centre_W can follow the
// robot. The fine grid is kept near the centre because on the software rasteriser about seventy
// long lines cost as much as filling the whole image. The floor is painted first, under everything
// else, so shapes below z = 0 stay visible.
struct Floor {
  bool visible = true;
  Vec2 centre_W{0.0, 0.0};
  double half_size = 4.0;
  double minor_half_size = 1.5;
  Rgba colour = palette::kFloor;
  Rgba major_line = palette::kGridMajor;
  Rgba minor_line = palette::kGridMinor;
};

// A footprint: a rectangle of size (length along its x, width along its y; m) in the x-y plane of
// X_WF (pose of the footprint centre; normally on the floor), filled and outlined.
// through_solids: drawn over the shapes (never hidden by the robot) instead of depth-tested.
struct Footprint {
  Iso3 X_WF = Iso3::Identity();
  Vec2 size{0.16, 0.088};
  Rgba outline = palette::kFootprint;
  Rgba fill = palette::kFootprintFill;
  double line_width_px = 2.0;
  bool through_solids = false;
};

// A convex polygon on the floor (e.g. the area of support), vertices (m, world x-y) in order
// around it, filled and outlined. Fewer than 3 vertices draws only the outline (a point or
// segment).
struct FloorPolygon {
  std::vector<Vec2> vertices_W;
  Rgba outline = palette::kSupportArea;
  Rgba fill = palette::kSupportAreaFill;
  double line_width_px = 2.0;
  bool through_solids = true;
};

// How a marker is drawn, flat in the horizontal plane through its point.
enum class MarkerStyle {
  kDisc,   // a filled circle of the radius
  kRing,   // a circle outline, 0.3 radius wide
  kCross,  // an X whose arms reach the radius
};

// A point marker (e.g. measured CoP, ground-truth CoP) at p_W with radius (m).
struct Marker {
  Vec3 p_W{0.0, 0.0, 0.0};
  double radius = 0.012;
  MarkerStyle style = MarkerStyle::kDisc;
  Rgba colour = palette::kMeasuredCop;
  bool through_solids = true;
};

// A polyline through points_W (m), e.g. a planned CoM path or a CoP trail.
struct Polyline {
  std::vector<Vec3> points_W;
  Rgba colour{0.2F, 0.2F, 0.2F, 1.0F};
  double line_width_px = 2.0;
  bool through_solids = false;
};

// Text lines drawn in screen space at the top-left corner with the renderer's bitmap font, on a
// panel of the background colour. Printable ASCII; other characters draw as a hollow box.
struct TextOverlay {
  std::vector<std::string> lines;
  Rgba colour = palette::kText;
  Rgba background = palette::kTextPanel;
};

// Everything in one frame. Floor overlays are lifted a few millimetres above z = 0 in the order
// footprints < polygons < polylines < markers, so later kinds lie on top of earlier ones.
struct Scene {
  std::vector<Shape> shapes;
  Floor floor;
  std::vector<Footprint> footprints;
  std::vector<FloorPolygon> polygons;
  std::vector<Marker> markers;
  std::vector<Polyline> polylines;
  TextOverlay text;
};

}  // namespace naowalk::render
