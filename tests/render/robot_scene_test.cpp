#include "naowalk/render/robot_scene.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>
#include <set>
#include <variant>

#include "nao_scene_support.hpp"
#include "naowalk/common/error.hpp"
#include "naowalk/render/offscreen_renderer.hpp"
#include "test_support.hpp"

using naowalk::Iso3;
using naowalk::Vec3;
using naowalk::model::UrdfGeometry;
using naowalk::model::UrdfVisual;
using naowalk::render::Box;
using naowalk::render::Camera;
using naowalk::render::CameraMode;
using naowalk::render::Cylinder;
using naowalk::render::Image;
using naowalk::render::MeshFile;
using naowalk::render::Shape;
using naowalk::render::Sphere;

namespace {

// Radius (m) of a sphere around the shape frame's origin enclosing the geometry.
double BoundingRadius(const naowalk::render::Geometry& geometry) {
  if (const auto* box = std::get_if<Box>(&geometry)) return box->half_extents.norm();
  if (const auto* cylinder = std::get_if<Cylinder>(&geometry)) {
    return std::hypot(cylinder->radius, 0.5 * cylinder->length);
  }
  return std::get<Sphere>(geometry).radius;
}

Iso3 RandomPose(std::mt19937_64& rng) {
  Iso3 X = Iso3::Identity();
  X.linear() = naowalk::Quat(naowalk::Vec4(naowalk::testing::Uniform(rng, -1, 1),
                                           naowalk::testing::Uniform(rng, -1, 1),
                                           naowalk::testing::Uniform(rng, -1, 1),
                                           naowalk::testing::Uniform(rng, -1, 1)))
                   .normalized()
                   .toRotationMatrix();
  X.translation() =
      Vec3(naowalk::testing::Uniform(rng, -1, 1), naowalk::testing::Uniform(rng, -1, 1),
           naowalk::testing::Uniform(rng, 0, 1));
  return X;
}

}  // namespace

TEST_CASE("VisualShape keeps each URDF geometry, its colour and places it by the link pose",
          "[render]") {
  auto rng = naowalk::testing::SeededRng(11);
  const Iso3 X_W_link = RandomPose(rng);
  UrdfVisual visual;
  visual.X_link_geometry = RandomPose(rng);
  visual.rgba = naowalk::Vec4(0.1, 0.2, 0.3, 0.4);

  visual.geometry.type = UrdfGeometry::Type::kBox;
  visual.geometry.box_size = Vec3(0.1, 0.2, 0.3);
  Shape shape = naowalk::render::VisualShape(visual, X_W_link);
  REQUIRE(std::holds_alternative<Box>(shape.geometry));
  CHECK(naowalk::testing::MaxAbsDiff(std::get<Box>(shape.geometry).half_extents,
                                     Vec3(0.05, 0.1, 0.15)) < 1e-15);
  CHECK(naowalk::testing::MaxAbsDiff(shape.X_WS.matrix(),
                                     (X_W_link * visual.X_link_geometry).matrix()) < 1e-15);
  // A point given in the geometry frame lands where the link frame puts it.
  const Vec3 p_geometry(0.01, -0.02, 0.03);
  CHECK(naowalk::testing::MaxAbsDiff(shape.X_WS * p_geometry,
                                     X_W_link * (visual.X_link_geometry * p_geometry)) < 1e-14);
  CHECK(shape.colour.r == 0.1F);
  CHECK(shape.colour.g == 0.2F);
  CHECK(shape.colour.b == 0.3F);
  CHECK(shape.colour.a == 0.4F);

  visual.geometry.type = UrdfGeometry::Type::kCylinder;
  visual.geometry.radius = 0.02;
  visual.geometry.length = 0.09;
  shape = naowalk::render::VisualShape(visual, X_W_link);
  REQUIRE(std::holds_alternative<Cylinder>(shape.geometry));
  CHECK(std::get<Cylinder>(shape.geometry).radius == 0.02);
  CHECK(std::get<Cylinder>(shape.geometry).length == 0.09);

  visual.geometry.type = UrdfGeometry::Type::kSphere;
  visual.geometry.radius = 0.03;
  shape = naowalk::render::VisualShape(visual, X_W_link);
  REQUIRE(std::holds_alternative<Sphere>(shape.geometry));
  CHECK(std::get<Sphere>(shape.geometry).radius == 0.03);

  visual.geometry.type = UrdfGeometry::Type::kMesh;
  visual.geometry.mesh_path = "/models/foot.stl";
  visual.geometry.mesh_scale = Vec3(0.001, 0.002, -0.001);
  shape = naowalk::render::VisualShape(visual, X_W_link);
  REQUIRE(std::holds_alternative<MeshFile>(shape.geometry));
  CHECK(std::get<MeshFile>(shape.geometry).path == "/models/foot.stl");
  CHECK(std::get<MeshFile>(shape.geometry).scale == Vec3(0.001, 0.002, -0.001));
}

TEST_CASE("AddRobotShapes appends every visual of every link in order", "[render]") {
  const auto model = naowalk::testing::LoadNao();
  const std::vector<Iso3> X_W_links = naowalk::testing::StandingLinkPoses(model, 0.31);
  std::vector<Shape> shapes(1);  // an existing shape stays first
  naowalk::render::AddRobotShapes(model, X_W_links, shapes);
  REQUIRE(static_cast<int>(shapes.size()) == 1 + naowalk::render::VisualCount(model));
  CHECK(naowalk::render::VisualCount(model) >= 30);
  std::size_t next = 1;
  for (std::size_t i = 0; i < model.links.size(); ++i) {
    for (const UrdfVisual& visual : model.links[i].visuals) {
      CHECK(naowalk::testing::MaxAbsDiff(shapes[next].X_WS.matrix(),
                                         (X_W_links[i] * visual.X_link_geometry).matrix()) < 1e-15);
      ++next;
    }
  }
  const std::vector<Iso3> too_few(X_W_links.begin(), X_W_links.end() - 1);
  CHECK_THROWS_AS(naowalk::render::AddRobotShapes(model, too_few, shapes), naowalk::InputError);
}

TEST_CASE("The standing NAO's silhouette covers its projected links and nothing else", "[render]") {
  const auto model = naowalk::testing::LoadNao();
  const double torso_height = 0.31;
  const std::vector<Iso3> X_W_links = naowalk::testing::StandingLinkPoses(model, torso_height);
  naowalk::render::Scene empty;
  naowalk::render::Scene robot;
  naowalk::render::AddRobotShapes(model, X_W_links, robot.shapes);
  naowalk::render::RenderOptions options;
  options.width = 320;
  options.height = 240;
  naowalk::render::OffscreenRenderer renderer(options);
  for (const CameraMode mode :
       {CameraMode::kSide, CameraMode::kFront, CameraMode::kTop, CameraMode::kThreeQuarter}) {
    CAPTURE(naowalk::render::Name(mode));
    Camera camera;
    camera.mode = mode;
    camera.target_W = Vec3(0.0, 0.0, 0.27);
    camera.distance = 1.0;
    const Image background = renderer.Render(empty, camera);
    const Image frame = renderer.Render(robot, camera);
    const auto differs = [&](int x, int y) { return frame.Pixel(x, y) != background.Pixel(x, y); };

    // The centre of every visual is drawn over by the robot.
    std::vector<naowalk::testing::PixelBox> bounds;
    for (const Shape& shape : robot.shapes) {
      const Vec3 p_W_shape = shape.X_WS.translation();
      const auto centre = naowalk::render::ProjectToPixel(camera, options, p_W_shape);
      REQUIRE(centre);
      CHECK(differs(static_cast<int>(centre->x()), static_cast<int>(centre->y())));
      bounds.push_back(naowalk::testing::ProjectedBound(camera, options, p_W_shape,
                                                        BoundingRadius(shape.geometry)));
    }
    // Every changed pixel lies in the projected bound of some visual (1 pixel of rasterisation
    // slack), and the robot covers a good part of the image in many shades.
    int changed = 0;
    int outside = 0;
    std::set<std::array<std::uint8_t, 3>> shades;
    for (int y = 0; y < options.height; ++y) {
      for (int x = 0; x < options.width; ++x) {
        if (!differs(x, y)) continue;
        ++changed;
        shades.insert(frame.Pixel(x, y));
        const bool inside = std::any_of(bounds.begin(), bounds.end(), [&](const auto& box) {
          return box.Contains(x + 0.5, y + 0.5, 1.0);
        });
        if (!inside) ++outside;
      }
    }
    CHECK(outside == 0);
    CHECK(changed > options.width * options.height / 50);
    CHECK(shades.size() > 20);
  }
}

TEST_CASE("The robot's URDF colours are drawn: the blue chest plate seen from the front",
          "[render]") {
  const auto model = naowalk::testing::LoadNao();
  const std::vector<Iso3> X_W_links = naowalk::testing::StandingLinkPoses(model, 0.31);
  const int torso = model.LinkIndex("torso");
  const UrdfVisual* chest = nullptr;
  for (const UrdfVisual& visual : model.links[static_cast<std::size_t>(torso)].visuals) {
    if (visual.rgba.z() > visual.rgba.x() + 0.3) chest = &visual;
  }
  REQUIRE(chest != nullptr);
  naowalk::render::Scene robot;
  naowalk::render::AddRobotShapes(model, X_W_links, robot.shapes);
  naowalk::render::RenderOptions options;
  options.width = 320;
  options.height = 240;
  options.lighting = false;
  naowalk::render::OffscreenRenderer renderer(options);
  Camera camera;
  camera.mode = CameraMode::kFront;
  camera.target_W = X_W_links[static_cast<std::size_t>(torso)].translation();
  camera.distance = 1.0;
  const Image frame = renderer.Render(robot, camera);
  const Vec3 p_W_chest =
      X_W_links[static_cast<std::size_t>(torso)] * chest->X_link_geometry.translation();
  const auto pixel = naowalk::render::ProjectToPixel(camera, options, p_W_chest);
  REQUIRE(pixel);
  const auto rgb = frame.Pixel(static_cast<int>(pixel->x()), static_cast<int>(pixel->y()));
  for (int c = 0; c < 3; ++c) {
    CAPTURE(c);
    CHECK(std::abs(rgb[static_cast<std::size_t>(c)] - 255.0 * chest->rgba[c]) <= 1.0);
  }
}
