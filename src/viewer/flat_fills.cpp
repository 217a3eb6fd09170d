// Flat fills cleared into the framebuffer (see flat_fills.h).
#include "viewer/flat_fills.h"

#include <algorithm>
#include <cmath>

#include "render/gl.h"

namespace mocast::app {

namespace {
std::vector<FlatFill>& queue() {
  static std::vector<FlatFill> fills;
  return fills;
}
}  // namespace

void queueFlatFill(ImVec2 min, ImVec2 max, const ImVec4& color, bool clipToWindow) {
  if (clipToWindow) {
    const ImDrawList* dl = ImGui::GetWindowDrawList();
    const ImVec2 clipMin = dl->GetClipRectMin(), clipMax = dl->GetClipRectMax();
    min = ImVec2(std::max(min.x, clipMin.x), std::max(min.y, clipMin.y));
    max = ImVec2(std::min(max.x, clipMax.x), std::min(max.y, clipMax.y));
  }
  if (max.x > min.x && max.y > min.y) queue().push_back({min, max, color});
}

void queueFlatFill(ImVec2 min, ImVec2 max, ImU32 color, bool clipToWindow) {
  queueFlatFill(min, max, ImGui::ColorConvertU32ToFloat4(color), clipToWindow);
}

std::vector<FlatFill> takeFlatFills() {
  std::vector<FlatFill> fills;
  fills.swap(queue());
  return fills;
}

void clearFlatFills(const std::vector<FlatFill>& fills, ImVec2 scale, int framebufferHeight) {
  glEnable(GL_SCISSOR_TEST);
  for (const FlatFill& f : fills) {
    const int x0 = int(std::lround(f.min.x * scale.x)), x1 = int(std::lround(f.max.x * scale.x));
    const int y0 = int(std::lround(f.min.y * scale.y)), y1 = int(std::lround(f.max.y * scale.y));
    if (x1 <= x0 || y1 <= y0) continue;
    glScissor(x0, framebufferHeight - y1, x1 - x0, y1 - y0);  // GL counts rows from the bottom
    glClearColor(f.color.x, f.color.y, f.color.z, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
  }
  glDisable(GL_SCISSOR_TEST);
}

}  // namespace mocast::app
