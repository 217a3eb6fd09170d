// A compiled GL program from two embedded shader files, with uniform setters by name.
#pragma once

#include <string>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "base/result.h"
#include "render/gl.h"

namespace mocast::render {

class ShaderProgram {
 public:
  ShaderProgram() = default;
  ShaderProgram(const ShaderProgram&) = delete;
  ShaderProgram& operator=(const ShaderProgram&) = delete;
  ~ShaderProgram();

  // Compiles "<name>.vert.glsl" + "<name>.frag.glsl" from the embedded shaders.
  Status build(const std::string& name) { return build(name, name); }
  // Compiles "<vertex>.vert.glsl" + "<fragment>.frag.glsl".
  Status build(const std::string& vertex, const std::string& fragment);
  void use() const { glUseProgram(program_); }
  void set(const char* name, const glm::mat4& m) const;
  void set(const char* name, const glm::vec3& v) const;
  void set(const char* name, float v) const;
  void set(const char* name, int v) const;

 private:
  GLuint program_ = 0;
};

}  // namespace mocast::render
