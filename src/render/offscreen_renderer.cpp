#include "naowalk/render/offscreen_renderer.hpp"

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
#include "osmesa_api.hpp"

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
void SetColour(const OsMesaApi& gl, const Rgba& colour) {
  if (colour.a < 1.0F) {
    gl.glEnable(GL_BLEND);
  } else {
    gl.glDisable(GL_BLEND);
  }
  gl.glColor4f(colour.r, colour.g, colour.b, colour.a);
}

// Compiles mesh into a new display list and returns its name.
GLuint CompileDisplayList(const OsMesaApi& gl, const model::TriangleMesh& mesh) {
  const GLuint list = gl.glGenLists(1);
  NAOWALK_INVARIANT(list != 0, "OpenGL ran out of display lists");
  gl.glNewList(list, GL_COMPILE);
  gl.glBegin(GL_TRIANGLES);
  for (const std::array<int, 3>& triangle : mesh.triangles) {
    for (const int index : triangle) {
      gl.glNormal3dv(mesh.normals[static_cast<std::size_t>(index)].data());
      gl.glVertex3dv(mesh.vertices[static_cast<std::size_t>(index)].data());
    }
  }
  gl.glEnd();
  gl.glEndList();
  return list;
}

// Grid lines of one kind: every `spacing` metres (a whole number of decimetres) within half (m)
// of centre, skipping multiples of `skip` decimetres (0: skip none).
void DrawGridLines(const OsMesaApi& gl, const Vec2& centre, double half, int spacing_dm,
                   int skip_dm) {
  const auto first_x = static_cast<long>(std::ceil((centre.x() - half) * 10.0 / spacing_dm));
  const auto last_x = static_cast<long>(std::floor((centre.x() + half) * 10.0 / spacing_dm));
  const auto first_y = static_cast<long>(std::ceil((centre.y() - half) * 10.0 / spacing_dm));
  const auto last_y = static_cast<long>(std::floor((centre.y() + half) * 10.0 / spacing_dm));
  gl.glBegin(GL_LINES);
  for (long i = first_x; i <= last_x; ++i) {
    if (skip_dm != 0 && (i * spacing_dm) % skip_dm == 0) continue;
    const double x = 0.1 * static_cast<double>(i * spacing_dm);
    gl.glVertex3d(x, centre.y() - half, 0.0);
    gl.glVertex3d(x, centre.y() + half, 0.0);
  }
  for (long i = first_y; i <= last_y; ++i) {
    if (skip_dm != 0 && (i * spacing_dm) % skip_dm == 0) continue;
    const double y = 0.1 * static_cast<double>(i * spacing_dm);
    gl.glVertex3d(centre.x() - half, y, 0.0);
    gl.glVertex3d(centre.x() + half, y, 0.0);
  }
  gl.glEnd();
}

// The floor quad and its grid, painted without depth so everything drawn later lies over it.
void DrawFloor(const OsMesaApi& gl, const Floor& floor) {
  const Vec2& c = floor.centre_W;
  const double h = floor.half_size;
  SetColour(gl, floor.colour);
  gl.glBegin(GL_QUADS);
  gl.glVertex3d(c.x() - h, c.y() - h, 0.0);
  gl.glVertex3d(c.x() + h, c.y() - h, 0.0);
  gl.glVertex3d(c.x() + h, c.y() + h, 0.0);
  gl.glVertex3d(c.x() - h, c.y() + h, 0.0);
  gl.glEnd();
  gl.glLineWidth(1.0F);
  SetColour(gl, floor.minor_line);
  DrawGridLines(gl, c, std::min(floor.minor_half_size, h), 1, 10);
  SetColour(gl, floor.major_line);
  DrawGridLines(gl, c, h, 10, 0);
}

void DrawFootprint(const OsMesaApi& gl, const Footprint& footprint) {
  const Vec2 half = 0.5 * footprint.size;
  const Vec3 lift(0.0, 0.0, kFootprintLift);
  const Vec3 corners[] = {
      footprint.X_WF * Vec3(-half.x(), -half.y(), 0.0) + lift,
      footprint.X_WF * Vec3(half.x(), -half.y(), 0.0) + lift,
      footprint.X_WF * Vec3(half.x(), half.y(), 0.0) + lift,
      footprint.X_WF * Vec3(-half.x(), half.y(), 0.0) + lift,
  };
  SetColour(gl, footprint.fill);
  gl.glBegin(GL_QUADS);
  for (const Vec3& corner : corners) gl.glVertex3dv(corner.data());
  gl.glEnd();
  SetColour(gl, footprint.outline);
  gl.glLineWidth(static_cast<GLfloat>(footprint.line_width_px));
  gl.glBegin(GL_LINE_LOOP);
  for (const Vec3& corner : corners) gl.glVertex3dv(corner.data());
  gl.glEnd();
}

void DrawPolygon(const OsMesaApi& gl, const FloorPolygon& polygon) {
  if (polygon.vertices_W.empty()) return;
  if (polygon.vertices_W.size() >= 3) {
    SetColour(gl, polygon.fill);
    gl.glBegin(GL_POLYGON);
    for (const Vec2& v : polygon.vertices_W) gl.glVertex3d(v.x(), v.y(), kPolygonLift);
    gl.glEnd();
  }
  SetColour(gl, polygon.outline);
  gl.glLineWidth(static_cast<GLfloat>(polygon.line_width_px));
  gl.glPointSize(static_cast<GLfloat>(polygon.line_width_px));
  gl.glBegin(polygon.vertices_W.size() == 1 ? GL_POINTS : GL_LINE_LOOP);
  for (const Vec2& v : polygon.vertices_W) gl.glVertex3d(v.x(), v.y(), kPolygonLift);
  gl.glEnd();
}

void DrawPolyline(const OsMesaApi& gl, const Polyline& polyline) {
  SetColour(gl, polyline.colour);
  gl.glLineWidth(static_cast<GLfloat>(polyline.line_width_px));
  gl.glBegin(GL_LINE_STRIP);
  for (const Vec3& p : polyline.points_W) gl.glVertex3d(p.x(), p.y(), p.z() + kPolylineLift);
  gl.glEnd();
}

void DrawMarker(const OsMesaApi& gl, const Marker& marker) {
  const Vec3 c = marker.p_W + Vec3(0.0, 0.0, kMarkerLift);
  const double r = marker.radius;
  SetColour(gl, marker.colour);
  auto on_circle = [&c](double radius, int i) {
    const double angle = 2.0 * std::numbers::pi * i / kMarkerSegments;
    return Vec3(c.x() + radius * std::cos(angle), c.y() + radius * std::sin(angle), c.z());
  };
  switch (marker.style) {
    case MarkerStyle::kDisc:
      gl.glBegin(GL_TRIANGLE_FAN);
      gl.glVertex3dv(c.data());
      for (int i = 0; i <= kMarkerSegments; ++i) gl.glVertex3dv(on_circle(r, i).data());
      gl.glEnd();
      break;
    case MarkerStyle::kRing:
      gl.glBegin(GL_QUAD_STRIP);
      for (int i = 0; i <= kMarkerSegments; ++i) {
        gl.glVertex3dv(on_circle(r, i).data());
        gl.glVertex3dv(on_circle(0.7 * r, i).data());
      }
      gl.glEnd();
      break;
    case MarkerStyle::kCross: {
      // Two bars along the diagonals, each 2 r long and r / 4 wide.
      gl.glBegin(GL_QUADS);
      for (const double s : {1.0, -1.0}) {
        const Vec3 along = r * Vec3(1.0, s, 0.0).normalized();
        const Vec3 across = r / 8.0 * Vec3(-s, 1.0, 0.0).normalized();
        gl.glVertex3dv(Vec3(c - along - across).data());
        gl.glVertex3dv(Vec3(c + along - across).data());
        gl.glVertex3dv(Vec3(c + along + across).data());
        gl.glVertex3dv(Vec3(c - along + across).data());
      }
      gl.glEnd();
      break;
    }
  }
}

// Draws the floor overlays whose through_solids flag equals through_solids.
void DrawOverlays(const OsMesaApi& gl, const Scene& scene, bool through_solids) {
  for (const Footprint& f : scene.footprints) {
    if (f.through_solids == through_solids) DrawFootprint(gl, f);
  }
  for (const FloorPolygon& p : scene.polygons) {
    if (p.through_solids == through_solids) DrawPolygon(gl, p);
  }
  for (const Polyline& p : scene.polylines) {
    if (p.through_solids == through_solids) DrawPolyline(gl, p);
  }
  for (const Marker& m : scene.markers) {
    if (m.through_solids == through_solids) DrawMarker(gl, m);
  }
}

}  // namespace

struct OffscreenRenderer::Impl {
  const OsMesaApi& gl = LoadedOsMesa();  // first: loaded before anything below needs it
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
    context = gl.OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
    if (context == nullptr) {
      throw RenderError(
          "OSMesa could not create an off-screen OpenGL context (RGBA, 24-bit depth); check that "
          "Mesa's libOSMesa (Debian libosmesa6) is installed");
    }
    try {
      MakeCurrent();
    } catch (const RenderError&) {
      gl.OSMesaDestroyContext(context);
      throw;
    }
    box_list = CompileDisplayList(gl, MakeUnitBox());
    cylinder_list = CompileDisplayList(gl, MakeUnitCylinder(kCylinderSegments));
    sphere_list = CompileDisplayList(gl, MakeUnitSphere(kSphereSlices, kSphereStacks));
  }

  ~Impl() { gl.OSMesaDestroyContext(context); }
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;

  // Binds the context to this renderer's buffer; RenderError if OSMesa refuses.
  void MakeCurrent() {
    if (gl.OSMesaMakeCurrent(context, rgba.data(), GL_UNSIGNED_BYTE, options.width,
                             options.height) == GL_FALSE) {
      throw RenderError("OSMesa could not bind a " + std::to_string(options.width) + "x" +
                        std::to_string(options.height) + " colour buffer to its OpenGL context");
    }
  }

  // The display list of the mesh file at path, read and compiled on first use.
  GLuint MeshList(const std::string& path) {
    const auto found = mesh_lists.find(path);
    if (found != mesh_lists.end()) return found->second;
    const GLuint list = CompileDisplayList(gl, model::LoadMesh(path));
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
    gl.glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
    gl.glLightfv(GL_LIGHT0, GL_DIFFUSE, key);
    gl.glLightfv(GL_LIGHT1, GL_DIFFUSE, fill);
    gl.glMatrixMode(GL_MODELVIEW);
    gl.glLoadIdentity();
    gl.glLightfv(GL_LIGHT0, GL_POSITION, key_direction_eye);
    gl.glLoadMatrixd(view.data());
    gl.glLightfv(GL_LIGHT1, GL_POSITION, fill_direction_world);
    gl.glEnable(GL_LIGHT0);
    gl.glEnable(GL_LIGHT1);
  }

  void DrawShape(const Shape& shape) {
    gl.glPushMatrix();
    gl.glMultMatrixd(shape.X_WS.matrix().data());
    SetColour(gl, shape.colour);
    std::visit(
        [this](const auto& g) {
          using G = std::decay_t<decltype(g)>;
          if constexpr (std::is_same_v<G, Box>) {
            gl.glScaled(g.half_extents.x(), g.half_extents.y(), g.half_extents.z());
            gl.glCallList(box_list);
          } else if constexpr (std::is_same_v<G, Cylinder>) {
            gl.glScaled(g.radius, g.radius, g.length);
            gl.glCallList(cylinder_list);
          } else if constexpr (std::is_same_v<G, Sphere>) {
            gl.glScaled(g.radius, g.radius, g.radius);
            gl.glCallList(sphere_list);
          } else {
            // File meshes may wind either way (and a negative scale mirrors them): no culling.
            gl.glDisable(GL_CULL_FACE);
            gl.glScaled(g.scale.x(), g.scale.y(), g.scale.z());
            gl.glCallList(MeshList(g.path));
            gl.glEnable(GL_CULL_FACE);
          }
        },
        shape.geometry);
    gl.glPopMatrix();
  }

  void DrawShapes(const Scene& scene, bool translucent) {
    if (options.lighting) gl.glEnable(GL_LIGHTING);
    gl.glEnable(GL_CULL_FACE);
    for (const Shape& shape : scene.shapes) {
      if ((shape.colour.a < 1.0F) == translucent) DrawShape(shape);
    }
    gl.glDisable(GL_CULL_FACE);
    gl.glDisable(GL_LIGHTING);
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

    gl.glViewport(0, 0, options.width, options.height);
    gl.glClearColor(options.background.r, options.background.g, options.background.b, 1.0F);
    gl.glClearDepth(1.0);
    gl.glDepthMask(GL_TRUE);  // glClear honours the depth mask, which the last frame left off
    gl.glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    gl.glMatrixMode(GL_PROJECTION);
    gl.glLoadMatrixd(projection.data());
    SetLights(view);
    gl.glShadeModel(GL_SMOOTH);
    gl.glEnable(GL_NORMALIZE);
    gl.glEnable(GL_COLOR_MATERIAL);
    gl.glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
    gl.glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    gl.glDisable(GL_LIGHTING);
    gl.glDisable(GL_CULL_FACE);
    gl.glDepthFunc(GL_LEQUAL);
    gl.glLineWidth(1.0F);
    gl.glPointSize(1.0F);

    // 1. The floor, under everything and writing no depth.
    gl.glDisable(GL_DEPTH_TEST);
    gl.glDepthMask(GL_FALSE);
    if (scene.floor.visible) DrawFloor(gl, scene.floor);
    // 2. Opaque shapes, writing depth.
    gl.glEnable(GL_DEPTH_TEST);
    gl.glDepthMask(GL_TRUE);
    DrawShapes(scene, false);
    // 3. Depth-tested overlays and translucent shapes: hidden by what is in front, writing no
    // depth.
    gl.glDepthMask(GL_FALSE);
    DrawOverlays(gl, scene, false);
    DrawShapes(scene, true);
    // 4. Overlays drawn through the shapes.
    gl.glDisable(GL_DEPTH_TEST);
    DrawOverlays(gl, scene, true);
    gl.glFinish();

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
