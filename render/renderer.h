#pragma once

#include <memory>

#include "render/camera.h"
#include "render/gl_context.h"
#include "render/hud.h"
#include "render/image.h"
#include "render/scene.h"
#include "render/scene_mesh.h"

namespace teleopsim::render {

struct RenderConfig {
  int width = 1280;      // framebuffer width, px (even for video)
  int height = 720;      // framebuffer height, px (even for video)
  int msaa_samples = 0;  // anti-aliasing samples: 0 or 1 off (video, tests), 4 in the GUI
  CameraMode camera = CameraMode::kChase;  // camera of Render(frame)
  CameraConfig cameras;
  SceneStyle style;
  HudConfig hud;
};

// Draws a TrackScene and FrameScenes with one GL 3.3 core pipeline, then the ImGui HUD into the
// same framebuffer. A frame depends only on the scene, the camera, the configuration and the
// framebuffer size. Owns an ImGui context of its own (the caller's current one is restored
// after every call). Not thread-safe: ImGui's current context is process-wide.
class Renderer {
 public:
  // `context` must be current and outlive the renderer, and be current when it is destroyed.
  // Throws std::runtime_error when a shader or the MSAA framebuffer cannot be made.
  Renderer(GlContext* context, const RenderConfig& config);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  void SetTrack(const TrackScene& track);
  // Draws one frame into the context's default framebuffer at the context's size.
  void Render(const FrameScene& frame) { Render(frame, config_.camera); }
  void Render(const FrameScene& frame, CameraMode camera);

  // The default framebuffer, row 0 at the top; the second form reuses `out`'s storage.
  Image ReadPixels() const;
  void ReadPixels(Image* out) const;

  // The camera Render(frame, mode) uses, e.g. to find where a world point lands.
  Camera CameraFor(const FrameScene& frame, CameraMode mode) const;
  const RenderConfig& config() const { return config_; }

 private:
  struct Impl;

  GlContext* context_;
  RenderConfig config_;
  TrackScene track_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace teleopsim::render
