#include "naowalk/render/offscreen_renderer.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "humanoid_scene_support.hpp"
#include "naowalk/common/error.hpp"
#include "naowalk/render/bitmap_font.hpp"
#include "render_test_support.hpp"

using naowalk::Vec2;
using naowalk::Vec3;
using naowalk::render::Camera;
using naowalk::render::CameraMode;
using naowalk::render::Image;
using naowalk::render::OffscreenRenderer;
using naowalk::render::RenderOptions;
using naowalk::render::Rgba;
using naowalk::render::Scene;
using naowalk::render::Shape;
using Rgb = std::array<int, 3>;  // int, so failures print numbers

namespace {

// The bytes Mesa stores for colour: channel * 255 in float, rounded half to even.
Rgb Bytes(const Rgba& colour) {
  auto byte = [](float channel) { return static_cast<int>(std::lrint(channel * 255.0F)); };
  return {byte(colour.r), byte(colour.g), byte(colour.b)};
}

// The pixel at column x, row y as ints.
Rgb PixelOf(const Image& image, int x, int y) {
  const auto p = image.Pixel(x, y);
  return {p[0], p[1], p[2]};
}

// Colour over background blended by the colour's alpha, as bytes.
Rgb Blend(const Rgba& colour, const Rgba& background) {
  return Bytes(Rgba{colour.a * colour.r + (1 - colour.a) * background.r,
                    colour.a * colour.g + (1 - colour.a) * background.g,
                    colour.a * colour.b + (1 - colour.a) * background.b, 1.0F});
}

bool Near(const Rgb& a, const Rgb& b, int tolerance) {
  for (int c = 0; c < 3; ++c) {
    if (std::abs(a[c] - b[c]) > tolerance) return false;
  }
  return true;
}

// Pixel containing the image position of p_W (which must be in front of the camera).
Rgb PixelAt(const Image& image, const Camera& camera, const RenderOptions& options,
            const Vec3& p_W) {
  const auto pixel = naowalk::render::ProjectToPixel(camera, options, p_W);
  REQUIRE(pixel.has_value());
  return PixelOf(image, static_cast<int>(std::floor(pixel->x())),
                 static_cast<int>(std::floor(pixel->y())));
}

Scene OneBox(const Rgba& colour) {
  Scene scene;
  scene.floor.visible = false;
  scene.shapes.push_back(
      Shape{naowalk::render::Box{Vec3(0.2, 0.2, 0.2)}, naowalk::Iso3::Identity(), colour});
  return scene;
}

Camera FrontCamera() {
  Camera camera;
  camera.mode = CameraMode::kFront;
  camera.target_W = Vec3::Zero();
  camera.distance = 2.0;
  camera.elevation_deg = 0.0;
  return camera;
}

RenderOptions Unlit() {
  RenderOptions options;
  options.lighting = false;
  return options;
}

}  // namespace

TEST_CASE("One box in front of the camera: its colour at the centre, background at the corners",
          "[render]") {
  const RenderOptions options = Unlit();
  OffscreenRenderer renderer(options);
  const Rgba red{1.0F, 0.0F, 0.0F, 1.0F};
  const Image image = renderer.Render(OneBox(red), FrontCamera());
  REQUIRE(image.width == 640);
  REQUIRE(image.height == 480);
  REQUIRE(image.rgb.size() == 640U * 480U * 3U);
  CHECK(PixelOf(image, 320, 240) == Bytes(red));
  const Rgb background = Bytes(options.background);
  for (const auto& [x, y] : {std::pair{0, 0}, {639, 0}, {0, 479}, {639, 479}}) {
    CHECK(Near(PixelOf(image, x, y), background, 1));
  }
  // The box's front face (x = 0.2) ends where its projected top and right edges are.
  const Vec2 top = *naowalk::render::ProjectToPixel(FrontCamera(), options, Vec3(0.2, 0.0, 0.2));
  const Vec2 right = *naowalk::render::ProjectToPixel(FrontCamera(), options, Vec3(0.2, 0.2, 0.0));
  CHECK(PixelOf(image, 320, static_cast<int>(top.y()) + 2) == Bytes(red));
  CHECK(Near(PixelOf(image, 320, static_cast<int>(top.y()) - 2), background, 1));
  CHECK(PixelOf(image, static_cast<int>(right.x()) - 2, 240) == Bytes(red));
  CHECK(Near(PixelOf(image, static_cast<int>(right.x()) + 2, 240), background, 1));
}

TEST_CASE("Lighting shades a box without changing its hue", "[render]") {
  OffscreenRenderer lit(RenderOptions{});
  OffscreenRenderer flat(Unlit());
  const Rgba colour{0.8F, 0.4F, 0.2F, 1.0F};
  const Rgb shaded = PixelOf(lit.Render(OneBox(colour), FrontCamera()), 320, 240);
  const Rgb plain = PixelOf(flat.Render(OneBox(colour), FrontCamera()), 320, 240);
  CHECK(plain == Bytes(colour));
  CHECK(shaded[0] < plain[0]);
  CHECK(shaded[0] > plain[0] / 2);
  CHECK(std::abs(2 * shaded[1] - shaded[0]) <= 2);
  CHECK(std::abs(4 * shaded[2] - shaded[0]) <= 4);
}

TEST_CASE("The same scene rendered twice is byte-identical", "[render]") {
  OffscreenRenderer renderer;
  const Scene scene = naowalk::testing::HumanoidScene();
  const Camera camera;
  const Image first = renderer.Render(scene, camera);
  const Image second = renderer.Render(scene, camera);
  CHECK(first.rgb == second.rgb);
  OffscreenRenderer other;
  CHECK(other.Render(scene, camera).rgb == first.rgb);
}

TEST_CASE("The humanoid's silhouette lies where its projected shapes are", "[render]") {
  RenderOptions options = Unlit();
  options.width = 480;
  options.height = 360;
  OffscreenRenderer renderer(options);
  Scene scene;
  scene.floor.visible = false;
  scene.shapes = naowalk::testing::HumanoidShapes();
  const Rgb background = Bytes(options.background);
  for (const CameraMode mode :
       {CameraMode::kSide, CameraMode::kFront, CameraMode::kTop, CameraMode::kThreeQuarter}) {
    Camera camera;
    camera.mode = mode;
    camera.target_W = Vec3(0.0, 0.0, 0.3);
    camera.distance = 1.4;
    INFO("camera " << naowalk::render::Name(mode));
    const Image image = renderer.Render(scene, camera);
    // Every shape centre is covered (by that shape or one in front of it).
    for (const Shape& shape : scene.shapes) {
      CHECK_FALSE(Near(PixelAt(image, camera, options, shape.X_WS.translation()), background, 1));
    }
    // Every covered pixel lies inside the box bounding the projected bounding boxes of the shapes.
    Eigen::AlignedBox2d projected;
    for (const Shape& shape : scene.shapes) {
      const Vec3 half = std::visit(
          [](const auto& g) -> Vec3 {
            using G = std::decay_t<decltype(g)>;
            if constexpr (std::is_same_v<G, naowalk::render::Box>) return g.half_extents;
            if constexpr (std::is_same_v<G, naowalk::render::Cylinder>)
              return Vec3(g.radius, g.radius, g.length / 2);
            if constexpr (std::is_same_v<G, naowalk::render::Sphere>)
              return Vec3::Constant(g.radius);
            return Vec3::Zero();
          },
          shape.geometry);
      for (int corner = 0; corner < 8; ++corner) {
        const Vec3 local((corner & 1) ? half.x() : -half.x(), (corner & 2) ? half.y() : -half.y(),
                         (corner & 4) ? half.z() : -half.z());
        projected.extend(*naowalk::render::ProjectToPixel(camera, options, shape.X_WS * local));
      }
    }
    Eigen::AlignedBox2d covered;
    int covered_count = 0;
    for (int y = 0; y < image.height; ++y) {
      for (int x = 0; x < image.width; ++x) {
        if (Near(PixelOf(image, x, y), background, 1)) continue;
        covered.extend(Vec2(x + 0.5, y + 0.5));
        ++covered_count;
      }
    }
    REQUIRE(covered_count > 0);
    CHECK(projected.min().x() - 1 <= covered.min().x());
    CHECK(projected.min().y() - 1 <= covered.min().y());
    CHECK(covered.max().x() <= projected.max().x() + 1);
    CHECK(covered.max().y() <= projected.max().y() + 1);
    // The silhouette fills most of the tight box (a thin figure, but not a few stray pixels).
    CHECK(covered.sizes().x() > 0.8 * projected.sizes().x());
    CHECK(covered.sizes().y() > 0.8 * projected.sizes().y());
  }
}

TEST_CASE("A lit frame of the humanoid on its floor is not uniform", "[render]") {
  OffscreenRenderer renderer;
  const Image image = renderer.Render(naowalk::testing::HumanoidScene(), Camera{});
  std::set<Rgb> colours;
  for (int y = 0; y < image.height; y += 4) {
    for (int x = 0; x < image.width; x += 4) colours.insert(PixelOf(image, x, y));
  }
  CHECK(colours.size() > 50U);
}

TEST_CASE("Floor overlays: footprints, area of support and both CoPs in their colours",
          "[render]") {
  const RenderOptions options = Unlit();
  OffscreenRenderer renderer(options);
  Camera camera;
  camera.mode = CameraMode::kTop;
  camera.target_W = Vec3(0.0, 0.0, 0.0);
  camera.distance = 1.0;
  Scene scene;
  naowalk::render::Footprint footprint;
  footprint.X_WF = naowalk::testing::At(-0.2, 0.1, 0.0);
  footprint.X_WF.linear() = Eigen::AngleAxisd(0.3, Vec3::UnitZ()).toRotationMatrix();
  scene.footprints.push_back(footprint);
  naowalk::render::FloorPolygon support;
  support.vertices_W = {Vec2(0.05, -0.2), Vec2(0.25, -0.2), Vec2(0.25, 0.0), Vec2(0.05, 0.0)};
  scene.polygons.push_back(support);
  naowalk::render::Marker measured;
  measured.p_W = Vec3(0.15, -0.1, 0.0);
  naowalk::render::Marker truth;
  truth.p_W = Vec3(-0.15, -0.15, 0.0);
  truth.colour = naowalk::render::palette::kTrueCop;
  truth.style = naowalk::render::MarkerStyle::kCross;
  scene.markers = {measured, truth};
  // The points checked stay clear of the grid (lines on multiples of 0.1 m).
  const Image image = renderer.Render(scene, camera);

  CHECK(PixelAt(image, camera, options, measured.p_W) == Bytes(measured.colour));
  CHECK(PixelAt(image, camera, options, truth.p_W) == Bytes(truth.colour));
  // Blending works on the 8-bit floor already stored: within one step of the exact blend.
  CHECK(Near(PixelAt(image, camera, options, Vec3(0.17, -0.05, 0.0)),
             Blend(support.fill, scene.floor.colour), 1));
  CHECK(Near(PixelAt(image, camera, options, footprint.X_WF * Vec3(0.03, 0.01, 0.0)),
             Blend(footprint.fill, scene.floor.colour), 1));
  // Just outside the rotated footprint the floor shows; on its outline the outline colour.
  CHECK(PixelAt(image, camera, options, footprint.X_WF * Vec3(0.0, 0.06, 0.0)) ==
        Bytes(scene.floor.colour));
  CHECK(Near(PixelAt(image, camera, options, footprint.X_WF * Vec3(0.0, 0.044, 0.0)),
             Bytes(footprint.outline), 2));
}

TEST_CASE("The floor grid: metre lines over the floor, decimetre lines near its centre",
          "[render]") {
  const RenderOptions options = Unlit();
  OffscreenRenderer renderer(options);
  Camera camera;
  camera.mode = CameraMode::kTop;
  camera.target_W = Vec3(1.05, 0.0, 0.0);
  camera.distance = 1.5;
  Scene scene;
  scene.floor.centre_W = Vec2(1.05, 0.0);  // not on the grid: lines stay on world decimetres
  scene.floor.minor_half_size = 0.3;
  const Image image = renderer.Render(scene, camera);
  const naowalk::render::Floor& floor = scene.floor;
  // The metre line x = 1 across the whole view, the decimetre line x = 1.2 only within 0.3 m.
  CHECK(PixelAt(image, camera, options, Vec3(1.0, 0.05, 0.0)) == Bytes(floor.major_line));
  CHECK(PixelAt(image, camera, options, Vec3(1.0, 0.45, 0.0)) == Bytes(floor.major_line));
  CHECK(PixelAt(image, camera, options, Vec3(1.2, 0.05, 0.0)) == Bytes(floor.minor_line));
  CHECK(PixelAt(image, camera, options, Vec3(1.2, 0.45, 0.0)) == Bytes(floor.colour));
  CHECK(PixelAt(image, camera, options, Vec3(1.25, 0.05, 0.0)) == Bytes(floor.colour));
  CHECK(PixelAt(image, camera, options, Vec3(1.05, -0.1, 0.0)) == Bytes(floor.minor_line));
  // Beyond half_size there is no floor, only background.
  scene.floor.half_size = 0.2;
  const Image small = renderer.Render(scene, camera);
  CHECK(PixelAt(small, camera, options, Vec3(1.13, 0.15, 0.0)) == Bytes(floor.colour));
  CHECK(PixelAt(small, camera, options, Vec3(1.13, 0.35, 0.0)) == Bytes(options.background));
}

TEST_CASE("Overlays through solids show over the robot, others are hidden by it", "[render]") {
  const RenderOptions options = Unlit();
  OffscreenRenderer renderer(options);
  Camera camera;
  camera.mode = CameraMode::kTop;
  camera.target_W = Vec3::Zero();
  Scene scene;
  const Rgba foot_colour{0.2F, 0.2F, 0.2F, 1.0F};
  scene.shapes.push_back(Shape{naowalk::render::Box{Vec3(0.08, 0.044, 0.02)},
                               naowalk::testing::At(0, 0, 0.02), foot_colour});
  naowalk::render::Marker cop;
  cop.p_W = Vec3(0.02, 0.01, 0.0);
  scene.markers.push_back(cop);
  CHECK(PixelAt(renderer.Render(scene, camera), camera, options, cop.p_W) == Bytes(cop.colour));
  scene.markers[0].through_solids = false;
  CHECK(PixelAt(renderer.Render(scene, camera), camera, options, cop.p_W) == Bytes(foot_colour));
}

TEST_CASE("Overlay text is drawn at the top-left and nowhere else", "[render]") {
  OffscreenRenderer renderer;
  Scene scene = naowalk::testing::HumanoidScene();
  scene.text.lines.clear();
  const Image plain = renderer.Render(scene, Camera{});
  scene.text.lines = {"t = 0.000 s", "step 0"};
  const Image with_text = renderer.Render(scene, Camera{});
  const int scale = naowalk::render::EffectiveTextScale(renderer.options());
  const int right = 3 * 4 * scale + naowalk::render::TextWidth("t = 0.000 s", scale);
  const int bottom =
      3 * 4 * scale + scale * (naowalk::render::kLineAdvance + naowalk::render::kGlyphHeight);
  int changed = 0;
  for (int y = 0; y < plain.height; ++y) {
    for (int x = 0; x < plain.width; ++x) {
      if (PixelOf(plain, x, y) == PixelOf(with_text, x, y)) continue;
      ++changed;
      CHECK((x < right && y < bottom));
    }
  }
  CHECK(changed > 100);
}

TEST_CASE("A mesh file renders where it is placed, in its colour", "[render]") {
  const naowalk::testing::TempDir dir("render-mesh");
  const std::string path = dir.File("tetra.stl");
  {
    // A tetrahedron with a face towards the front camera (+x), unit size.
    std::ofstream stl(path);
    const Vec3 v[] = {Vec3(0.3, -0.3, -0.3), Vec3(0.3, 0.3, -0.3), Vec3(0.3, 0.0, 0.3),
                      Vec3(-0.3, 0.0, 0.0)};
    const int faces[4][3] = {{0, 1, 2}, {0, 3, 1}, {1, 3, 2}, {2, 3, 0}};
    stl << "solid tetra\n";
    for (const auto& f : faces) {
      stl << "facet normal 0 0 0\nouter loop\n";
      for (const int i : f)
        stl << "vertex " << v[i].x() << ' ' << v[i].y() << ' ' << v[i].z() << "\n";
      stl << "endloop\nendfacet\n";
    }
    stl << "endsolid tetra\n";
  }
  const RenderOptions options = Unlit();
  OffscreenRenderer renderer(options);
  Scene scene;
  scene.floor.visible = false;
  const Rgba green{0.0F, 1.0F, 0.0F, 1.0F};
  Shape mesh{naowalk::render::MeshFile{path, Vec3(0.5, 0.5, 0.5)},
             naowalk::testing::At(0.0, 0.3, 0.0), green};
  scene.shapes.push_back(mesh);
  const Camera camera = FrontCamera();
  const Image image = renderer.Render(scene, camera);
  CHECK(PixelAt(image, camera, options, Vec3(0.15, 0.3, -0.05)) == Bytes(green));
  // Scaled by 0.5 the mesh reaches y = 0.3 +- 0.15: nothing at y = 0 or y = 0.6.
  CHECK(
      Near(PixelAt(image, camera, options, Vec3(0.15, 0.0, -0.05)), Bytes(options.background), 1));
  CHECK(
      Near(PixelAt(image, camera, options, Vec3(0.15, 0.5, -0.05)), Bytes(options.background), 1));
  // Cached: rendering again reads no file (it is gone) and gives the same picture.
  std::filesystem::remove(path);
  CHECK(renderer.Render(scene, camera).rgb == image.rgb);
  OffscreenRenderer fresh(options);
  REQUIRE_THROWS_WITH(fresh.Render(scene, camera), Catch::Contains("tetra.stl"));
  // A failed frame leaves the renderer as it was.
  const Scene boxes = OneBox(green);
  for (int i = 0; i < 40; ++i) REQUIRE_THROWS(fresh.Render(scene, camera));
  CHECK(fresh.Render(boxes, camera).rgb == renderer.Render(boxes, camera).rgb);
}

TEST_CASE("Bad options and cameras are input errors", "[render]") {
  RenderOptions options;
  options.height = 0;
  REQUIRE_THROWS_AS(OffscreenRenderer(options), naowalk::InputError);
  OffscreenRenderer renderer(Unlit());
  Camera camera;
  camera.distance = -1.0;
  REQUIRE_THROWS_AS(renderer.Render(Scene{}, camera), naowalk::InputError);
}

TEST_CASE("Renderers of different sizes live side by side", "[render]") {
  RenderOptions small = Unlit();
  small.width = 160;
  small.height = 120;
  OffscreenRenderer a(small);
  OffscreenRenderer b(Unlit());
  const Rgba red{1.0F, 0.0F, 0.0F, 1.0F};
  const Image from_a = a.Render(OneBox(red), FrontCamera());
  const Image from_b = b.Render(OneBox(red), FrontCamera());
  CHECK(from_a.width == 160);
  CHECK(from_b.width == 640);
  CHECK(PixelOf(from_a, 80, 60) == Bytes(red));
  CHECK(a.Render(OneBox(red), FrontCamera()).rgb == from_a.rgb);
  OffscreenRenderer moved = std::move(a);
  CHECK(moved.Render(OneBox(red), FrontCamera()).rgb == from_a.rgb);
}
