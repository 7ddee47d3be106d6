#include "render/gl_context.h"

#include <cstring>
#include <vector>

#include "render/gl_api.h"

namespace teleopsim::render {
namespace {

std::string GlString(GLenum name) {
  const GLubyte* s = glGetString(name);
  return s != nullptr ? reinterpret_cast<const char*>(s) : "";
}

}  // namespace

GlInfo CurrentGlInfo() {
  return {GlString(GL_RENDERER), GlString(GL_VERSION)};
}

void ReadDefaultFramebuffer(int width, int height, Image* out) {
  if (out->width != width || out->height != height) {
    *out = Image(width, height);
  }
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, out->rgba.data());
  // GL's row 0 is the bottom one
  const std::size_t row = static_cast<std::size_t>(width) * 4;
  std::vector<std::uint8_t> tmp(row);
  for (int y = 0; y < height / 2; ++y) {
    std::uint8_t* a = out->rgba.data() + out->offset(0, y);
    std::uint8_t* b = out->rgba.data() + out->offset(0, height - 1 - y);
    std::memcpy(tmp.data(), a, row);
    std::memcpy(a, b, row);
    std::memcpy(b, tmp.data(), row);
  }
}

}  // namespace teleopsim::render
