// Shader compilation (see shader.h). Compile errors are programmer errors in shaders/, but they
// are reported as values so a broken driver shows up in the error panel instead of aborting.
#include "render/shader.h"

#include <algorithm>
#include <cstring>
#include <string_view>

#include <glm/gtc/type_ptr.hpp>

#include "render/embedded_shaders.h"

namespace mocast::render {

namespace {

const char* findSource(const std::string& file) {
  for (const EmbeddedShader& s : embeddedShaders())
    if (file == s.name) return s.source;
  return nullptr;
}

// `file`'s text with each line `#include "NAME"` replaced by the embedded NAME (one level: the
// shaders share code, such as shaders/capsule_ray.glsl, without GLSL having includes).
Result<std::string> expandedSource(const std::string& file) {
  const char* source = findSource(file);
  if (!source)
    return makeError(file, 0, 0, "shader not embedded", "add it to shaders/ and re-run cmake");
  std::string out;
  const std::string directive = "#include \"";
  std::string_view rest(source);
  while (!rest.empty()) {
    const size_t end = std::min(rest.find('\n'), rest.size());
    std::string_view line = rest.substr(0, end);
    rest.remove_prefix(std::min(end + 1, rest.size()));
    if (line.rfind(directive, 0) == 0 && line.size() > directive.size() + 1) {
      const std::string name(line.substr(directive.size(), line.size() - directive.size() - 1));
      const char* included = findSource(name);
      if (!included)
        return makeError("shaders/" + file, 0, 0, "includes " + name + ", which is not embedded",
                         "add it to shaders/ and re-run cmake");
      out += included;
    } else {
      out += line;
    }
    out += '\n';
  }
  return out;
}

Result<GLuint> compile(GLenum type, const std::string& file) {
  MOCAST_ASSIGN_OR_RETURN(std::string text, expandedSource(file));
  const char* source = text.c_str();
  GLuint s = glCreateShader(type);
  glShaderSource(s, 1, &source, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048] = {0};
    glGetShaderInfoLog(s, sizeof log - 1, nullptr, log);
    glDeleteShader(s);
    return makeError("shaders/" + file, 0, 0, std::string("shader does not compile: ") + log,
                     "this OpenGL needs 3.3 core; check MESA_GL_VERSION_OVERRIDE");
  }
  return s;
}

}  // namespace

ShaderProgram::~ShaderProgram() {
  if (program_) glDeleteProgram(program_);
}

Status ShaderProgram::build(const std::string& vertex, const std::string& fragment) {
  MOCAST_ASSIGN_OR_RETURN(auto vs, compile(GL_VERTEX_SHADER, vertex + ".vert.glsl"));
  auto fs = compile(GL_FRAGMENT_SHADER, fragment + ".frag.glsl");
  if (!fs) {
    glDeleteShader(vs);
    return fs.error();
  }
  program_ = glCreateProgram();
  glAttachShader(program_, vs);
  glAttachShader(program_, *fs);
  glLinkProgram(program_);
  glDeleteShader(vs);
  glDeleteShader(*fs);
  GLint ok = 0;
  glGetProgramiv(program_, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[2048] = {0};
    glGetProgramInfoLog(program_, sizeof log - 1, nullptr, log);
    return makeError("shaders/" + fragment, 0, 0,
                     std::string("shader program does not link: ") + log,
                     "check the shader interfaces");
  }
  return okStatus();
}

void ShaderProgram::set(const char* name, const glm::mat4& m) const {
  glUniformMatrix4fv(glGetUniformLocation(program_, name), 1, GL_FALSE, glm::value_ptr(m));
}
void ShaderProgram::set(const char* name, const glm::vec3& v) const {
  glUniform3f(glGetUniformLocation(program_, name), v.x, v.y, v.z);
}
void ShaderProgram::set(const char* name, float v) const {
  glUniform1f(glGetUniformLocation(program_, name), v);
}
void ShaderProgram::set(const char* name, int v) const {
  glUniform1i(glGetUniformLocation(program_, name), v);
}

}  // namespace mocast::render
