// Renders session frames without a window: an OSMesa context, the scene renderer and the
// legend/caption overlay. Used by `mocast render`, GIF and PNG-sequence export, the no-display
// demo and the golden-image tests.
#pragma once

#include <memory>

#include "render/image.h"
#include "render/offscreen_context.h"
#include "render/overlay.h"
#include "render/renderer.h"
#include "scene/scene_builder.h"
#include "session/session.h"

namespace mocast::app {

struct OverlayOptions {
  bool legend = true;
  bool caption = true;
};

class OffscreenFrames {
 public:
  static Result<std::unique_ptr<OffscreenFrames>> create(int width, int height);
  // The frame at horizon step `step` of the session's current window.
  render::Image render(Session& session, const ViewSettings& settings, int step,
                       const OverlayOptions& overlay = {});
  int width() const { return context_->width(); }
  int height() const { return context_->height(); }

 private:
  std::unique_ptr<render::OffscreenContext> context_;
  std::unique_ptr<render::Renderer> renderer_;
  std::unique_ptr<render::OffscreenImGui> imgui_;
};

}  // namespace mocast::app
