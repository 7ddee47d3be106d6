#pragma once

#include <string>

#include "render/image.h"

namespace teleopsim::render {

// The seam between the renderer and whoever owns the OpenGL context: OSMesa for headless
// rendering into a CPU buffer, GLFW for the GUI. The renderer is GL 3.3 core code that only
// needs a current context of a known framebuffer size.
class GlContext {
 public:
  using Proc = void (*)();

  virtual ~GlContext() = default;

  virtual void MakeCurrent() = 0;
  virtual int width() const = 0;   // default framebuffer size, px
  virtual int height() const = 0;  // px
  virtual Proc GetProcAddress(const char* name) const = 0;
  // Completes the frame: presents it (window) or waits until it is in memory (offscreen).
  virtual void SwapBuffers() = 0;
};

// GL_RENDERER and GL_VERSION of the current context (recorded next to golden images).
struct GlInfo {
  std::string renderer;
  std::string version;
};
GlInfo CurrentGlInfo();

// The bottom-left width x height px of the current context's default framebuffer (its back
// buffer when double-buffered), row 0 at the top; reuses `out`'s storage when the size matches.
void ReadDefaultFramebuffer(int width, int height, Image* out);

}  // namespace teleopsim::render
