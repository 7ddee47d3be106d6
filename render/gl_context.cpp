#include "render/gl_context.h"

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

}  // namespace teleopsim::render
