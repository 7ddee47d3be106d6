#pragma once

#include "render/gl_context.h"

struct GLFWwindow;

namespace teleopsim::app::gui {

// The GUI window's GL 3.3 core context as the renderer's seam. The renderer draws the 3D view
// into the left part of the window: width() is the framebuffer width less the sidebar.
class GlfwContext final : public render::GlContext {
 public:
  GlfwContext(GLFWwindow* window, int sidebar_px) : window_(window), sidebar_px_(sidebar_px) {}

  void MakeCurrent() override;
  int width() const override;   // px of the 3D view
  int height() const override;  // px
  int framebuffer_width() const;
  Proc GetProcAddress(const char* name) const override;
  void SwapBuffers() override;

 private:
  GLFWwindow* window_;
  int sidebar_px_;
};

}  // namespace teleopsim::app::gui
