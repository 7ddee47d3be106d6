#include "render/osmesa_context.h"

#include <GL/osmesa.h>

#include <stdexcept>
#include <string>

#include "render/image.h"

namespace teleopsim::render {

OsMesaContext::OsMesaContext(int width, int height) : width_(width), height_(height) {
  if (width <= 0 || height <= 0 || width > kMaxImageWidth || height > kMaxImageHeight) {
    throw std::invalid_argument("OsMesaContext: size must be in 1x1.." +
                                std::to_string(kMaxImageWidth) + "x" +
                                std::to_string(kMaxImageHeight) + ", got " + std::to_string(width) +
                                "x" + std::to_string(height));
  }
  // Mesa returns the highest core version it has (4.5 on llvmpipe) for a 3.3 request.
  const int attribs[] = {OSMESA_FORMAT,
                         OSMESA_RGBA,
                         OSMESA_DEPTH_BITS,
                         24,
                         OSMESA_STENCIL_BITS,
                         8,
                         OSMESA_PROFILE,
                         OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION,
                         3,
                         OSMESA_CONTEXT_MINOR_VERSION,
                         3,
                         0};
  context_ = OSMesaCreateContextAttribs(attribs, nullptr);
  if (context_ == nullptr) {
    throw std::runtime_error(
        "OSMesa: cannot create an OpenGL 3.3 core context (needs Mesa's gallium OSMesa, "
        "libosmesa6 >= 20)");
  }
  buffer_.assign(static_cast<std::size_t>(width) * height * 4, 0);
  try {
    MakeCurrent();
  } catch (...) {
    OSMesaDestroyContext(context_);
    throw;
  }
}

OsMesaContext::~OsMesaContext() {
  OSMesaDestroyContext(context_);
}

void OsMesaContext::MakeCurrent() {
  if (!OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, width_, height_)) {
    throw std::runtime_error("OSMesa: cannot make the context current at " +
                             std::to_string(width_) + "x" + std::to_string(height_));
  }
}

GlContext::Proc OsMesaContext::GetProcAddress(const char* name) const {
  return OSMesaGetProcAddress(name);
}

void OsMesaContext::SwapBuffers() {
  glFinish();
}

}  // namespace teleopsim::render
