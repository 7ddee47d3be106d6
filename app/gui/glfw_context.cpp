#include "app/gui/glfw_context.h"

#include <GLFW/glfw3.h>

#include <algorithm>

namespace teleopsim::app::gui {

namespace {
constexpr int kMinViewWidth_px = 64;
}  // namespace

void GlfwContext::MakeCurrent() {
  glfwMakeContextCurrent(window_);
}

int GlfwContext::framebuffer_width() const {
  int w = 0, h = 0;
  glfwGetFramebufferSize(window_, &w, &h);
  return w;
}

int GlfwContext::width() const {
  return std::max(kMinViewWidth_px, framebuffer_width() - sidebar_px_);
}

int GlfwContext::height() const {
  int w = 0, h = 0;
  glfwGetFramebufferSize(window_, &w, &h);
  return std::max(h, 1);
}

render::GlContext::Proc GlfwContext::GetProcAddress(const char* name) const {
  return glfwGetProcAddress(name);
}

void GlfwContext::SwapBuffers() {
  glfwSwapBuffers(window_);
}

}  // namespace teleopsim::app::gui
