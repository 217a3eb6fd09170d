// Offscreen frame rendering (see offscreen_frames.h).
#include "scene/offscreen_frames.h"

#include <imgui.h>

namespace mocast::app {

Result<std::unique_ptr<OffscreenFrames>> OffscreenFrames::create(int width, int height) {
  MOCAST_ASSIGN_OR_RETURN(auto context, render::OffscreenContext::create(width, height));
  std::unique_ptr<OffscreenFrames> f(new OffscreenFrames());
  f->context_ = std::move(context);
  f->renderer_ = std::make_unique<render::Renderer>();
  MOCAST_TRY(f->renderer_->init());
  f->imgui_ = std::make_unique<render::OffscreenImGui>();
  if (!f->imgui_->ok())
    return makeError("OSMesa", 0, 0, "Dear ImGui's OpenGL backend did not start",
                     "the legend needs GL 3.3 core");
  return f;
}

render::Image OffscreenFrames::render(Session& session, const ViewSettings& settings, int step,
                                      const OverlayOptions& overlay) {
  const int w = width(), h = height();
  render::Scene scene = buildScene(session, settings, step, w, h);
  renderer_->render(scene, 0, w, h);
  if (overlay.legend || overlay.caption) {
    ImDrawList* list = imgui_->begin(w, h);
    if (overlay.legend) render::drawLegend(list, buildLegend(session, settings), 0, 0);
    if (overlay.caption)
      render::drawCaption(list, captionText(session, step), 0, 0, float(w), float(h));
    glViewport(0, 0, w, h);
    imgui_->end();
  }
  return renderer_->readPixels(0, w, h);
}

}  // namespace mocast::app
