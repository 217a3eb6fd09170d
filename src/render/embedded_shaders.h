// Shader sources from shaders/*.glsl, embedded at build time so the binary needs no files.
#pragma once

#include <string>
#include <vector>

namespace mocast::render {

struct EmbeddedShader {
  const char* name;  // file name, e.g. "skeleton.vert.glsl"
  const char* source;
};

const std::vector<EmbeddedShader>& embeddedShaders();

}  // namespace mocast::render
