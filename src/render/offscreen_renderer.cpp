#include "naowalk/render/offscreen_renderer.hpp"

#include <GL/gl.h>
#include <GL/osmesa.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <numbers>
#include <string>
#include <type_traits>
#include <unordered_map>
#include <vector>

#include "naowalk/common/error.hpp"
#include "naowalk/model/mesh_loader.hpp"
#include "naowalk/render/bitmap_font.hpp"
#include "naowalk/render/primitive_meshes.hpp"
#include "naowalk/render/render_error.hpp"
#include "naowalk/render/scene_validation.hpp"

namespace naowalk::render {

namespace {

// Tessellation of the primitives: fine enough that silhouettes look round at 1280x720.
constexpr int kCylinderSegments = 24;
constexpr int kSphereSlices = 24;
constexpr int kSphereStacks = 12;
constexpr int kMarkerSegments = 24;

// Heights (m) of the floor overlays above z = 0, in drawing order, so later kinds lie on top.
constexpr double kFootprintLift = 0.001;
constexpr double kPolygonLift = 0.002;
constexpr double kPolylineLift = 0.003;
constexpr double kMarkerLift = 0.004;

// Sets the current colour, blending only translucent colours (opaque fragments skip the blend
// unit's read of the colour buffer). Call outside glBegin/glEnd.
void SetColour(const Rgba& colour) {
  if (colour.a < 1.0F) {
    glEnable(GL_BLEND);
  } else {
    glDisable(GL_BLEND);
  }
  glColor4f(colour.r, colour.g, colour.b, colour.a);
}

// Compiles mesh into a new display list and returns its name.
GLuint CompileDisplayList(const model::TriangleMesh& mesh) {
  const GLuint list = glGenLists(1);
  NAOWALK_INVARIANT(list != 0, "OpenGL ran out of display lists");
  glNewList(list, GL_COMPILE);
  glBegin(GL_TRIANGLES);
  for (const std::array<int, 3>& triangle : mesh.triangles) {
    for (const int index : triangle) {
      glNormal3dv(mesh.normals[static_cast<std::size_t>(index)].data());
      glVertex3dv(mesh.vertices[static_cast<std::size_t>(index)].data());
    }
  }
  glEnd();
  glEndList();
  return list;
}

// Grid lines of one kind: every `spacing` metres (a whole number of decimetres) within half (m)
// of centre, skipping multiples of `skip` decimetres (0: skip none).
void DrawGridLines(const Vec2& centre, double half, int spacing_dm, int skip_dm) {
  const auto first_x = static_cast<long>(std::ceil((centre.x() - half) * 10.0 / spacing_dm));
  const auto last_x = static_cast<long>(std::floor((centre.x() + half) * 10.0 / spacing_dm));
  const auto first_y = static_cast<long>(std::ceil((centre.y() - half) * 10.0 / spacing_dm));
  const auto last_y = static_cast<long>(std::floor((centre.y() + half) * 10.0 / spacing_dm));
  glBegin(GL_LINES);
  for (long i = first_x; i <= last_x; ++i) {
    if (skip_dm != 0 && (i * spacing_dm) % skip_dm == 0) continue;
    const double x = 0.1 * static_cast<double>(i * spacing_dm);
    glVertex3d(x, centre.y() - half, 0.0);
    glVertex3d(x, centre.y() + half, 0.0);
  }
  for (long i = first_y; i <= last_y; ++i) {
    if (skip_dm != 0 && (i * spacing_dm) % skip_dm == 0) continue;
    const double y = 0.1 * static_cast<double>(i * spacing_dm);
    glVertex3d(centre.x() - half, y, 0.0);
    glVertex3d(centre.x() + half, y, 0.0);
  }
  glEnd();
}

// The floor quad and its grid, painted without depth so everything drawn later lies over it.
void DrawFloor(const Floor& floor) {
  const Vec2& c = floor.centre_W;
  const double h = floor.half_size;
  SetColour(floor.colour);
  glBegin(GL_QUADS);
  glVertex3d(c.x() - h, c.y() - h, 0.0);
  glVertex3d(c.x() + h, c.y() - h, 0.0);
  glVertex3d(c.x() + h, c.y() + h, 0.0);
  glVertex3d(c.x() - h, c.y() + h, 0.0);
  glEnd();
  glLineWidth(1.0F);
  SetColour(floor.minor_line);
  DrawGridLines(c, std::min(floor.minor_half_size, h), 1, 10);
  SetColour(floor.major_line);
  DrawGridLines(c, h, 10, 0);
}

void DrawFootprint(const Footprint& footprint) {
  const Vec2 half = 0.5 * footprint.size;
  const Vec3 lift(0.0, 0.0, kFootprintLift);
  const Vec3 corners[] = {
      footprint.X_WF * Vec3(-half.x(), -half.y(), 0.0) + lift,
      footprint.X_WF * Vec3(half.x(), -half.y(), 0.0) + lift,
      footprint.X_WF * Vec3(half.x(), half.y(), 0.0) + lift,
      footprint.X_WF * Vec3(-half.x(), half.y(), 0.0) + lift,
  };
  SetColour(footprint.fill);
  glBegin(GL_QUADS);
  for (const Vec3& corner : corners) glVertex3dv(corner.data());
  glEnd();
  SetColour(footprint.outline);
  glLineWidth(static_cast<GLfloat>(footprint.line_width_px));
  glBegin(GL_LINE_LOOP);
  for (const Vec3& corner : corners) glVertex3dv(corner.data());
  glEnd();
}

void DrawPolygon(const FloorPolygon& polygon) {
  if (polygon.vertices_W.empty()) return;
  if (polygon.vertices_W.size() >= 3) {
    SetColour(polygon.fill);
    glBegin(GL_POLYGON);
    for (const Vec2& v : polygon.vertices_W) glVertex3d(v.x(), v.y(), kPolygonLift);
    glEnd();
  }
  SetColour(polygon.outline);
  glLineWidth(static_cast<GLfloat>(polygon.line_width_px));
  glPointSize(static_cast<GLfloat>(polygon.line_width_px));
  glBegin(polygon.vertices_W.size() == 1 ? GL_POINTS : GL_LINE_LOOP);
  for (const Vec2& v : polygon.vertices_W) glVertex3d(v.x(), v.y(), kPolygonLift);
  glEnd();
}

void DrawPolyline(const Polyline& polyline) {
  SetColour(polyline.colour);
  glLineWidth(static_cast<GLfloat>(polyline.line_width_px));
  glBegin(GL_LINE_STRIP);
  for (const Vec3& p : polyline.points_W) glVertex3d(p.x(), p.y(), p.z() + kPolylineLift);
  glEnd();
}

void DrawMarker(const Marker& marker) {
  const Vec3 c = marker.p_W + Vec3(0.0, 0.0, kMarkerLift);
  const double r = marker.radius;
  SetColour(marker.colour);
  auto on_circle = [&c](double radius, int i) {
    const double angle = 2.0 * std::numbers::pi * i / kMarkerSegments;
    return Vec3(c.x() + radius * std::cos(angle), c.y() + radius * std::sin(angle), c.z());
  };
  switch (marker.style) {
    case MarkerStyle::kDisc:
      glBegin(GL_TRIANGLE_FAN);
      glVertex3dv(c.data());
      for (int i = 0; i <= kMarkerSegments; ++i) glVertex3dv(on_circle(r, i).data());
      glEnd();
      break;
    case MarkerStyle::kRing:
      glBegin(GL_QUAD_STRIP);
      for (int i = 0; i <= kMarkerSegments; ++i) {
        glVertex3dv(on_circle(r, i).data());
        glVertex3dv(on_circle(0.7 * r, i).data());
      }
      glEnd();
      break;
    case MarkerStyle::kCross: {
      // Two bars along the diagonals, each 2 r long and r / 4 wide.
      glBegin(GL_QUADS);
      for (const double s : {1.0, -1.0}) {
        const Vec3 along = r * Vec3(1.0, s, 0.0).normalized();
        const Vec3 across = r / 8.0 * Vec3(-s, 1.0, 0.0).normalized();
        glVertex3dv(Vec3(c - along - across).data());
        glVertex3dv(Vec3(c + along - across).data());
        glVertex3dv(Vec3(c + along + across).data());
        glVertex3dv(Vec3(c - along + across).data());
      }
      glEnd();
      break;
    }
  }
}

// Draws the floor overlays whose through_solids flag equals through_solids.
void DrawOverlays(const Scene& scene, bool through_solids) {
  for (const Footprint& f : scene.footprints) {
    if (f.through_solids == through_solids) DrawFootprint(f);
  }
  for (const FloorPolygon& p : scene.polygons) {
    if (p.through_solids == through_solids) DrawPolygon(p);
  }
  for (const Polyline& p : scene.polylines) {
    if (p.through_solids == through_solids) DrawPolyline(p);
  }
  for (const Marker& m : scene.markers) {
    if (m.through_solids == through_solids) DrawMarker(m);
  }
}

}  // namespace

struct OffscreenRenderer::Impl {
  RenderOptions options;
  OSMesaContext context = nullptr;
  std::vector<std::uint8_t> rgba;  // OSMesa's colour buffer, bottom row first
  GLuint box_list = 0;
  GLuint cylinder_list = 0;
  GLuint sphere_list = 0;
  std::unordered_map<std::string, GLuint> mesh_lists;  // by file path

  explicit Impl(const RenderOptions& render_options) : options(render_options) {
    Validate(options);
    rgba.assign(
        4U * static_cast<std::size_t>(options.width) * static_cast<std::size_t>(options.height), 0);
    context = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
    if (context == nullptr) {
      throw RenderError(
          "OSMesa could not create an off-screen OpenGL context (RGBA, 24-bit depth); check that "
          "Mesa's libOSMesa (Debian libosmesa6) is installed");
    }
    try {
      MakeCurrent();
    } catch (const RenderError&) {
      OSMesaDestroyContext(context);
      throw;
    }
    box_list = CompileDisplayList(MakeUnitBox());
    cylinder_list = CompileDisplayList(MakeUnitCylinder(kCylinderSegments));
    sphere_list = CompileDisplayList(MakeUnitSphere(kSphereSlices, kSphereStacks));
  }

  ~Impl() { OSMesaDestroyContext(context); }
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;

  // Binds the context to this renderer's buffer; RenderError if OSMesa refuses.
  void MakeCurrent() {
    if (OSMesaMakeCurrent(context, rgba.data(), GL_UNSIGNED_BYTE, options.width, options.height) ==
        GL_FALSE) {
      throw RenderError("OSMesa could not bind a " + std::to_string(options.width) + "x" +
                        std::to_string(options.height) + " colour buffer to its OpenGL context");
    }
  }

  // The display list of the mesh file at path, read and compiled on first use.
  GLuint MeshList(const std::string& path) {
    const auto found = mesh_lists.find(path);
    if (found != mesh_lists.end()) return found->second;
    const GLuint list = CompileDisplayList(model::LoadMesh(path));
    mesh_lists.emplace(path, list);
    return list;
  }

  // Sets the lights: a key light fixed to the camera (up and to the left of it) so every camera
  // mode sees lit faces, and a weaker one from straight above fixed to the world.
  void SetLights(const Mat4& view) {
    const GLfloat ambient[] = {0.30F, 0.30F, 0.30F, 1.0F};
    const GLfloat key[] = {0.60F, 0.60F, 0.60F, 1.0F};
    const GLfloat fill[] = {0.25F, 0.25F, 0.25F, 1.0F};
    const GLfloat key_direction_eye[] = {-0.4F, 0.6F, 1.0F, 0.0F};
    const GLfloat fill_direction_world[] = {0.0F, 0.0F, 1.0F, 0.0F};
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, key);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, fill);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glLightfv(GL_LIGHT0, GL_POSITION, key_direction_eye);
    glLoadMatrixd(view.data());
    glLightfv(GL_LIGHT1, GL_POSITION, fill_direction_world);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
  }

  void DrawShape(const Shape& shape) {
    glPushMatrix();
    glMultMatrixd(shape.X_WS.matrix().data());
    SetColour(shape.colour);
    std::visit(
        [this](const auto& g) {
          using G = std::decay_t<decltype(g)>;
          if constexpr (std::is_same_v<G, Box>) {
            glScaled(g.half_extents.x(), g.half_extents.y(), g.half_extents.z());
            glCallList(box_list);
          } else if constexpr (std::is_same_v<G, Cylinder>) {
            glScaled(g.radius, g.radius, g.length);
            glCallList(cylinder_list);
          } else if constexpr (std::is_same_v<G, Sphere>) {
            glScaled(g.radius, g.radius, g.radius);
            glCallList(sphere_list);
          } else {
            // File meshes may wind either way (and a negative scale mirrors them): no culling.
            glDisable(GL_CULL_FACE);
            glScaled(g.scale.x(), g.scale.y(), g.scale.z());
            glCallList(MeshList(g.path));
            glEnable(GL_CULL_FACE);
          }
        },
        shape.geometry);
    glPopMatrix();
  }

  void DrawShapes(const Scene& scene, bool translucent) {
    if (options.lighting) glEnable(GL_LIGHTING);
    glEnable(GL_CULL_FACE);
    for (const Shape& shape : scene.shapes) {
      if ((shape.colour.a < 1.0F) == translucent) DrawShape(shape);
    }
    glDisable(GL_CULL_FACE);
    glDisable(GL_LIGHTING);
  }

  Image Render(const Scene& scene, const Camera& camera) {
    Validate(camera);
    Validate(scene);
    MakeCurrent();
    // Read new mesh files first, so a bad one throws before any drawing state is changed.
    for (const Shape& shape : scene.shapes) {
      if (const auto* mesh = std::get_if<MeshFile>(&shape.geometry)) MeshList(mesh->path);
    }
    const Mat4 view = ViewMatrix(camera);
    const Mat4 projection = ProjectionMatrix(options);

    glViewport(0, 0, options.width, options.height);
    glClearColor(options.background.r, options.background.g, options.background.b, 1.0F);
    glClearDepth(1.0);
    glDepthMask(GL_TRUE);  // glClear honours the depth mask, which the last frame left off
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadMatrixd(projection.data());
    SetLights(view);
    glShadeModel(GL_SMOOTH);
    glEnable(GL_NORMALIZE);
    glEnable(GL_COLOR_MATERIAL);
    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glDisable(GL_LIGHTING);
    glDisable(GL_CULL_FACE);
    glDepthFunc(GL_LEQUAL);
    glLineWidth(1.0F);
    glPointSize(1.0F);

    // 1. The floor, under everything and writing no depth.
    glDisable(GL_DEPTH_TEST);
    glDepthMask(GL_FALSE);
    if (scene.floor.visible) DrawFloor(scene.floor);
    // 2. Opaque shapes, writing depth.
    glEnable(GL_DEPTH_TEST);
    glDepthMask(GL_TRUE);
    DrawShapes(scene, false);
    // 3. Depth-tested overlays and translucent shapes: hidden by what is in front, writing no
    // depth.
    glDepthMask(GL_FALSE);
    DrawOverlays(scene, false);
    DrawShapes(scene, true);
    // 4. Overlays drawn through the shapes.
    glDisable(GL_DEPTH_TEST);
    DrawOverlays(scene, true);
    glFinish();

    Image image(options.width, options.height);
    const auto width = static_cast<std::size_t>(options.width);
    for (int y = 0; y < options.height; ++y) {
      const std::uint8_t* source =
          rgba.data() + 4U * width * static_cast<std::size_t>(options.height - 1 - y);
      std::uint8_t* target = image.rgb.data() + 3U * width * static_cast<std::size_t>(y);
      for (std::size_t x = 0; x < width; ++x) {
        target[3 * x] = source[4 * x];
        target[3 * x + 1] = source[4 * x + 1];
        target[3 * x + 2] = source[4 * x + 2];
      }
    }
    DrawTextOverlay(image, scene.text, EffectiveTextScale(options));
    return image;
  }
};

OffscreenRenderer::OffscreenRenderer(const RenderOptions& options)
    : impl_(std::make_unique<Impl>(options)) {}
OffscreenRenderer::~OffscreenRenderer() = default;
OffscreenRenderer::OffscreenRenderer(OffscreenRenderer&&) noexcept = default;
OffscreenRenderer& OffscreenRenderer::operator=(OffscreenRenderer&&) noexcept = default;

Image OffscreenRenderer::Render(const Scene& scene, const Camera& camera) {
  return impl_->Render(scene, camera);
}

const RenderOptions& OffscreenRenderer::options() const { return impl_->options; }

}  // namespace naowalk::render
