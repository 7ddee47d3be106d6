#pragma once

#include <string_view>

#include "render/gl_api.h"

namespace teleopsim::render {

// A linked GLSL program, deleted with its owner (its context must be current then).
class ShaderProgram {
 public:
  // Compiles and links; throws std::runtime_error with the driver's log on failure.
  ShaderProgram(std::string_view vertex_source, std::string_view fragment_source);
  ~ShaderProgram();
  ShaderProgram(const ShaderProgram&) = delete;
  ShaderProgram& operator=(const ShaderProgram&) = delete;

  GLuint id() const { return id_; }
  // Throws when the program has no active uniform of that name.
  GLint Uniform(const char* name) const;

 private:
  GLuint id_ = 0;
};

// Scene shader: attribute 0 position (vec3, W), 1 colour (normalised RGBA8); uniform mat4
// u_view_proj.
extern const char* const kSceneVertexShader;
extern const char* const kSceneFragmentShader;

}  // namespace teleopsim::render
