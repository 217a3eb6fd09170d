// GLFW window creation (see window_context.h).
#include "render/window_context.h"

#include <cstdlib>

#include "render/gl.h"

#include <GLFW/glfw3.h>

namespace mocast::render {

WindowContext::~WindowContext() {
  if (window_) glfwDestroyWindow(window_);
  glfwTerminate();
}

bool WindowContext::displayAvailable() {
  const char* x = std::getenv("DISPLAY");
  const char* w = std::getenv("WAYLAND_DISPLAY");
  return (x && *x) || (w && *w);
}

Result<std::unique_ptr<WindowContext>> WindowContext::create(int width, int height,
                                                             const std::string& title,
                                                             bool visible) {
  if (!glfwInit())
    return makeError("GLFW", 0, 0, "cannot open a window (no display?)",
                     "run `mocast render` for offscreen output, or start an X server");
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_VISIBLE, visible ? GLFW_TRUE : GLFW_FALSE);
  std::unique_ptr<WindowContext> c(new WindowContext());
  c->window_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
  if (!c->window_)
    return makeError("GLFW", 0, 0, "cannot create an OpenGL 3.3 core window",
                     "check the graphics driver (Mesa's llvmpipe works)");
  glfwMakeContextCurrent(c->window_);
  glfwSwapInterval(1);
  if (!gladLoadGL(glfwGetProcAddress))
    return makeError("GLFW", 0, 0, "cannot load OpenGL functions", "check the graphics driver");
  return c;
}

void WindowContext::framebufferSize(int& width, int& height) const {
  glfwGetFramebufferSize(window_, &width, &height);
}

}  // namespace mocast::render
