// GL error accounting (see gl_check.h).
#include "render/gl_check.h"

#include <atomic>
#include <cstdio>

#include "render/gl.h"

namespace mocast::render {

namespace {
std::atomic<int> gErrors{0};
}

bool checkGl(const char* where) {
  bool clean = true;
  for (GLenum e = glGetError(); e != GL_NO_ERROR; e = glGetError()) {
    std::fprintf(stderr, "%s: GL error 0x%04x\n", where, unsigned(e));
    ++gErrors;
    clean = false;
  }
  return clean;
}

int glErrorCount() {
  return gErrors;
}

}  // namespace mocast::render
