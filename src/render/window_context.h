// A GLFW window with a GL 3.3 core context (X11; under Xvfb in tests). Headless machines use
// OffscreenContext instead.
#pragma once

#include <memory>
#include <string>

#include "base/result.h"

struct GLFWwindow;

namespace mocast::render {

class WindowContext {
 public:
  ~WindowContext();
  static Result<std::unique_ptr<WindowContext>> create(int width, int height,
                                                       const std::string& title, bool visible);
  GLFWwindow* window() const { return window_; }
  void framebufferSize(int& width, int& height) const;
  // True when a display is available (DISPLAY or WAYLAND_DISPLAY set).
  static bool displayAvailable();

 private:
  WindowContext() = default;
  GLFWwindow* window_ = nullptr;
};

}  // namespace mocast::render
