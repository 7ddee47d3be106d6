#include "render/renderer.h"

#include <imgui.h>

#include <algorithm>
#include <array>
#include <cfloat>
#include <cstring>
#include <optional>
#include <stdexcept>
#include <string>

#include "render/gl_api.h"
#include "render/imgui_gl_renderer.h"
#include "render/shaders.h"

namespace teleopsim::render {
namespace {

// ImGui only animates with time (cursor blink, fades we do not use); a fixed step keeps frames
// independent of the wall clock.
constexpr float kHudDeltaTime = 1.0F / 30.0F;  // s

void* Offset(std::size_t bytes) {
  return reinterpret_cast<void*>(bytes);
}

float Channel(std::uint8_t c) {
  return static_cast<float>(c) / 255.0F;
}

// One vertex buffer holding the three layers of SceneMeshes back to back.
class GpuMesh {
 public:
  GpuMesh() {
    glGenVertexArrays(1, &vao_);
    glGenBuffers(1, &vbo_);
    glBindVertexArray(vao_);
    glBindBuffer(GL_ARRAY_BUFFER, vbo_);
    glEnableVertexAttribArray(0);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex), Offset(offsetof(Vertex, x)));
    glVertexAttribPointer(1, 4, GL_UNSIGNED_BYTE, GL_TRUE, sizeof(Vertex),
                          Offset(offsetof(Vertex, color)));
    glBindVertexArray(0);
  }
  ~GpuMesh() {
    glDeleteBuffers(1, &vbo_);
    glDeleteVertexArrays(1, &vao_);
  }
  GpuMesh(const GpuMesh&) = delete;
  GpuMesh& operator=(const GpuMesh&) = delete;

  void Upload(const SceneMeshes& meshes) {
    const std::vector<Vertex>* layers[] = {&meshes.ground.vertices(), &meshes.solid.vertices(),
                                           &meshes.overlay.vertices()};
    std::size_t total = 0;
    for (std::size_t i = 0; i < 3; ++i) {
      first_[i] = static_cast<GLint>(total);
      count_[i] = static_cast<GLsizei>(layers[i]->size());
      total += layers[i]->size();
    }
    staging_.clear();
    staging_.reserve(total);
    for (const auto* layer : layers) {
      staging_.insert(staging_.end(), layer->begin(), layer->end());
    }
    glBindBuffer(GL_ARRAY_BUFFER, vbo_);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(total * sizeof(Vertex)), staging_.data(),
                 GL_DYNAMIC_DRAW);
  }

  enum Layer { kGround = 0, kSolid = 1, kOverlay = 2 };
  void Draw(Layer layer) const {
    if (count_[layer] == 0) {
      return;
    }
    glBindVertexArray(vao_);
    glDrawArrays(GL_TRIANGLES, first_[layer], count_[layer]);
  }

 private:
  GLuint vao_ = 0;
  GLuint vbo_ = 0;
  std::array<GLint, 3> first_{};
  std::array<GLsizei, 3> count_{};
  std::vector<Vertex> staging_;
};

// Multisampled colour and depth target resolved into the default framebuffer.
class MsaaTarget {
 public:
  MsaaTarget(int samples, int width, int height) : width_(width), height_(height) {
    glGenFramebuffers(1, &fbo_);
    glGenRenderbuffers(2, rbo_);
    glBindRenderbuffer(GL_RENDERBUFFER, rbo_[0]);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, width, height);
    glBindRenderbuffer(GL_RENDERBUFFER, rbo_[1]);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH24_STENCIL8, width, height);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rbo_[0]);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER,
                              rbo_[1]);
    const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
      glDeleteFramebuffers(1, &fbo_);
      glDeleteRenderbuffers(2, rbo_);
      throw std::runtime_error("MSAA framebuffer with " + std::to_string(samples) +
                               " samples is incomplete (status " + std::to_string(status) + ")");
    }
  }
  ~MsaaTarget() {
    glDeleteFramebuffers(1, &fbo_);
    glDeleteRenderbuffers(2, rbo_);
  }
  MsaaTarget(const MsaaTarget&) = delete;
  MsaaTarget& operator=(const MsaaTarget&) = delete;

  bool Fits(int width, int height) const { return width == width_ && height == height_; }
  void Bind() const { glBindFramebuffer(GL_FRAMEBUFFER, fbo_); }
  void ResolveToDefault() const {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT,
                      GL_NEAREST);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
  }

 private:
  int width_ = 0;
  int height_ = 0;
  GLuint fbo_ = 0;
  GLuint rbo_[2] = {0, 0};
};

// Makes `ours` the current ImGui context for a scope and restores the caller's afterwards.
class ImGuiContextScope {
 public:
  explicit ImGuiContextScope(ImGuiContext* ours) : previous_(ImGui::GetCurrentContext()) {
    ImGui::SetCurrentContext(ours);
  }
  ~ImGuiContextScope() { ImGui::SetCurrentContext(previous_); }
  ImGuiContextScope(const ImGuiContextScope&) = delete;
  ImGuiContextScope& operator=(const ImGuiContextScope&) = delete;

 private:
  ImGuiContext* previous_;
};

// CreateContext makes the new context current when none is; keep the caller's state instead.
ImGuiContext* CreateDetachedImGuiContext() {
  ImGuiContext* previous = ImGui::GetCurrentContext();
  ImGuiContext* created = ImGui::CreateContext();
  ImGui::SetCurrentContext(previous);
  return created;
}

}  // namespace

struct Renderer::Impl {
  // static track meshes per camera mode; they depend on the camera's pixel size
  struct TrackCache {
    std::optional<double> metres_per_pixel;  // empty: not built for the current track
    std::unique_ptr<GpuMesh> mesh;
  };

  explicit Impl(const RenderConfig& config, int height)
      : imgui(CreateDetachedImGuiContext()), program(kSceneVertexShader, kSceneFragmentShader) {
    u_view_proj = program.Uniform("u_view_proj");
    ImGuiContextScope scope(imgui);
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;
    io.LogFilename = nullptr;
    const float font_px =
        config.hud.font_px > 0.0 ? static_cast<float>(config.hud.font_px) : AutoHudFontPx(height);
    fonts = AddHudFonts(io.Fonts, font_px);
    ApplyHudStyle(&ImGui::GetStyle(), font_px);
    imgui_gl = std::make_unique<ImGuiGlRenderer>();
  }
  ~Impl() {
    imgui_gl.reset();
    ImGui::DestroyContext(imgui);
  }

  ImGuiContext* imgui;
  ShaderProgram program;
  GLint u_view_proj = -1;
  HudFonts fonts;
  std::unique_ptr<ImGuiGlRenderer> imgui_gl;
  std::array<TrackCache, 3> track_cache;
  GpuMesh frame_mesh;
  SceneMeshes frame_meshes;
  std::unique_ptr<MsaaTarget> msaa;
};

Renderer::Renderer(GlContext* context, const RenderConfig& config)
    : context_(context),
      config_(config),
      impl_(std::make_unique<Impl>(config, context->height())) {}

Renderer::~Renderer() = default;

void Renderer::SetTrack(const TrackScene& track) {
  track_ = track;
  for (auto& cache : impl_->track_cache) {
    cache.metres_per_pixel.reset();
  }
}

Camera Renderer::CameraFor(const FrameScene& frame, CameraMode mode) const {
  return MakeCamera(mode, config_.cameras, SceneBounds(track_), frame.car, context_->width(),
                    context_->height());
}

void Renderer::Render(const FrameScene& frame, CameraMode mode) {
  Impl& im = *impl_;
  const int width = context_->width();
  const int height = context_->height();
  // MSAA is a nicety: clamp to what the driver has (softpipe has none)
  GLint max_samples = 0;
  glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
  const int samples = std::min(config_.msaa_samples, static_cast<int>(max_samples));
  const bool msaa = samples > 1;
  if (msaa && (im.msaa == nullptr || !im.msaa->Fits(width, height))) {
    im.msaa.reset();
    im.msaa = std::make_unique<MsaaTarget>(samples, width, height);
  }
  if (msaa) {
    im.msaa->Bind();
  } else {
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
  }
  glViewport(0, 0, width, height);
  glDisable(GL_SCISSOR_TEST);
  glDisable(GL_CULL_FACE);
  glDepthMask(GL_TRUE);
  glClearColor(Channel(palette::kSky.r), Channel(palette::kSky.g), Channel(palette::kSky.b), 1.0F);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);

  const Camera camera = CameraFor(frame, mode);
  Impl::TrackCache& cache = im.track_cache[static_cast<std::size_t>(mode)];
  if (cache.metres_per_pixel != camera.metres_per_pixel) {
    SceneMeshes meshes;
    BuildTrackMeshes(track_, config_.style, camera, &meshes);
    if (cache.mesh == nullptr) {
      cache.mesh = std::make_unique<GpuMesh>();
    }
    cache.mesh->Upload(meshes);
    cache.metres_per_pixel = camera.metres_per_pixel;
  }
  for (MeshBuilder* layer :
       {&im.frame_meshes.ground, &im.frame_meshes.solid, &im.frame_meshes.overlay}) {
    layer->Clear();
  }
  BuildFrameMeshes(frame, config_.style, camera, &im.frame_meshes);
  im.frame_mesh.Upload(im.frame_meshes);

  // scene passes: flat ground layers in painter's order, solids depth-tested, overlays on top;
  // alpha accumulates to 1 so the framebuffer stays opaque
  glUseProgram(im.program.id());
  const std::array<float, 16> view_proj = camera.view_proj.ToFloat();
  glUniformMatrix4fv(im.u_view_proj, 1, GL_FALSE, view_proj.data());
  glEnable(GL_BLEND);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  glDisable(GL_DEPTH_TEST);
  cache.mesh->Draw(GpuMesh::kGround);
  im.frame_mesh.Draw(GpuMesh::kGround);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  cache.mesh->Draw(GpuMesh::kSolid);
  im.frame_mesh.Draw(GpuMesh::kSolid);
  glDisable(GL_DEPTH_TEST);
  im.frame_mesh.Draw(GpuMesh::kOverlay);
  glBindVertexArray(0);

  {
    ImGuiContextScope scope(im.imgui);
    ImGuiIO& io = ImGui::GetIO();
    io.DisplaySize = {static_cast<float>(width), static_cast<float>(height)};
    io.DisplayFramebufferScale = {1.0F, 1.0F};
    io.DeltaTime = kHudDeltaTime;
    io.MousePos = {-FLT_MAX, -FLT_MAX};
    ImGui::NewFrame();
    if (config_.hud.show_region_labels) {
      std::vector<ScreenLabel> labels;
      for (const RegionLabel& r : track_.regions) {
        const auto p = camera.Project({r.anchor.x, r.anchor.y, 0.0});
        if (p && p->x >= 0.0 && p->x < width && p->y >= 0.0 && p->y < height) {
          labels.push_back({r.name, static_cast<float>(p->x), static_cast<float>(p->y)});
        }
      }
      DrawScreenLabels(labels, im.fonts);
    }
    BuildHud(frame, config_.hud, im.fonts);
    ImGui::Render();
    im.imgui_gl->Render(*ImGui::GetDrawData(), width, height);
  }

  if (msaa) {
    im.msaa->ResolveToDefault();
  }
  glUseProgram(0);
}

Image Renderer::ReadPixels() const {
  Image image;
  ReadPixels(&image);
  return image;
}

void Renderer::ReadPixels(Image* out) const {
  ReadDefaultFramebuffer(context_->width(), context_->height(), out);
}

}  // namespace teleopsim::render
