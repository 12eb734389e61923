#pragma once
// Off-screen rendering of a Scene with OSMesa (Mesa's software OpenGL, no display, no GPU).

#include <memory>

#include "naowalk/render/camera.hpp"
#include "naowalk/render/image.hpp"
#include "naowalk/render/render_options.hpp"
#include "naowalk/render/scene.hpp"

namespace naowalk::render {

// Owns one OSMesa context and its colour/depth buffer of options.width x options.height, created
// once and reused by every Render; mesh files are read once and kept as display lists.
// Use one renderer from one thread at a time.
class OffscreenRenderer {
 public:
  // Validates options (InputError) and creates the context (RenderError if OSMesa cannot).
  explicit OffscreenRenderer(const RenderOptions& options = {});
  ~OffscreenRenderer();
  OffscreenRenderer(OffscreenRenderer&&) noexcept;
  OffscreenRenderer& operator=(OffscreenRenderer&&) noexcept;
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  // The frame of scene seen by camera: RGB8, top row first, options.width x options.height.
  // Deterministic: the same scene and camera give the same bytes. InputError for a bad camera,
  // a non-finite or non-positive size in the scene, or an unreadable mesh file.
  Image Render(const Scene& scene, const Camera& camera);

  // The options the renderer was made with.
  const RenderOptions& options() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace naowalk::render
