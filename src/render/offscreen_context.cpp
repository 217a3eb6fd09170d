// OSMesa context (see offscreen_context.h). glad is included before osmesa.h so that osmesa.h's
// <GL/gl.h> is skipped and every GL call goes through glad's pointers.
#include "render/offscreen_context.h"

#include "render/gl.h"

#include <GL/osmesa.h>

#include "base/user_error.h"
#include "render/ui_gate.h"

namespace mocast::render {

OffscreenContext::~OffscreenContext() {
  if (context_) OSMesaDestroyContext(static_cast<OSMesaContext>(context_));
}

Result<std::unique_ptr<OffscreenContext>> OffscreenContext::create(int width, int height) {
  if (width < 16 || height < 16 || width > 8192 || height > 8192)
    return usageError(
        "image size " + std::to_string(width) + "x" + std::to_string(height) + " is out of range",
        "use a size from 16x16 to 8192x8192, e.g. --size 640x480");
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
  OSMesaContext ctx = OSMesaCreateContextAttribs(attribs, nullptr);
  if (!ctx)
    return makeError("OSMesa", 0, 0, "cannot create an OpenGL 3.3 core context",
                     "install libosmesa6 and libgl1-mesa-dri (scripts/setup does)");
  std::unique_ptr<OffscreenContext> c(new OffscreenContext());
  c->context_ = ctx;
  MOCAST_TRY(c->resize(width, height));
  // glad's pointers are shared with the viewer's window, which may be drawing on another thread.
  std::lock_guard<UiGate> gate(uiGate());
  if (!gladLoadGL(reinterpret_cast<GLADloadfunc>(OSMesaGetProcAddress)))
    return makeError("OSMesa", 0, 0, "cannot load OpenGL functions",
                     "the Mesa installation looks broken");
  return c;
}

Status OffscreenContext::resize(int width, int height) {
  width_ = width;
  height_ = height;
  buffer_.assign(size_t(width) * height * 4, 0);
  return makeCurrent();
}

Status OffscreenContext::makeCurrent() {
  if (!OSMesaMakeCurrent(static_cast<OSMesaContext>(context_), buffer_.data(), GL_UNSIGNED_BYTE,
                         width_, height_))
    return makeError("OSMesa", 0, 0, "cannot make the context current",
                     "the Mesa installation looks broken");
  return okStatus();
}

}  // namespace mocast::render
