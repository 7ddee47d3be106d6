#pragma once

#include <imgui.h>

#include "render/gl_api.h"
#include "render/shaders.h"

namespace teleopsim::render {

// Our own GL 3.3 core renderer of ImDrawData (one shader, one VBO/EBO pair, the font texture,
// scissor rectangles). Debian's prebuilt ImGui_ImplOpenGL3 cannot load its GL functions under
// OSMesa, and this one serves the offscreen video and the GUI alike.
class ImGuiGlRenderer {
 public:
  // Needs a current GL context and a current ImGui context whose font atlas is uploaded here;
  // that context's io.Fonts must stay unchanged while this renderer lives.
  ImGuiGlRenderer();
  ~ImGuiGlRenderer();
  ImGuiGlRenderer(const ImGuiGlRenderer&) = delete;
  ImGuiGlRenderer& operator=(const ImGuiGlRenderer&) = delete;

  // Draws into the bound framebuffer (fb_width x fb_height px) with blending and scissor on,
  // depth and culling off; leaves scissor off and blending on.
  void Render(const ImDrawData& data, int fb_width, int fb_height);

 private:
  ShaderProgram program_;
  GLint u_proj_ = -1;
  GLint u_texture_ = -1;
  GLuint vao_ = 0;
  GLuint vbo_ = 0;
  GLuint ebo_ = 0;
  GLuint font_texture_ = 0;
};

}  // namespace teleopsim::render
