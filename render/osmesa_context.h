#pragma once

#include <cstdint>
#include <vector>

#include "render/gl_context.h"

struct osmesa_context;  // from <GL/osmesa.h>, kept out of this header

namespace teleopsim::render {

// Headless OpenGL 3.3 core context (Mesa llvmpipe) rendering into a CPU buffer. Current on the
// constructing thread after construction.
class OsMesaContext final : public GlContext {
 public:
  // Throws std::runtime_error when Mesa cannot create the context or bind the buffer.
  OsMesaContext(int width, int height);
  ~OsMesaContext() override;
  OsMesaContext(const OsMesaContext&) = delete;
  OsMesaContext& operator=(const OsMesaContext&) = delete;

  void MakeCurrent() override;
  int width() const override { return width_; }
  int height() const override { return height_; }
  Proc GetProcAddress(const char* name) const override;
  void SwapBuffers() override;

 private:
  osmesa_context* context_ = nullptr;
  int width_ = 0;
  int height_ = 0;
  std::vector<std::uint8_t> buffer_;  // RGBA8 colour buffer, bottom row first
};

}  // namespace teleopsim::render
