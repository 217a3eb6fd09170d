// GL error checks that name the call site, and a counter the tests read to assert that a whole
// session ran without a GL error.
#pragma once

namespace mocast::render {

// Drains glGetError(); logs each error with `where` and counts it. Returns true if none.
bool checkGl(const char* where);
int glErrorCount();

}  // namespace mocast::render

#define MOCAST_GL_CHECK() ::mocast::render::checkGl(__FILE__ ":" MOCAST_STRINGIFY(__LINE__))
#define MOCAST_STRINGIFY(x) MOCAST_STRINGIFY2(x)
#define MOCAST_STRINGIFY2(x) #x
