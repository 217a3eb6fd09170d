// Things drawn over the 3D view with Dear ImGui's draw lists, shared by the viewer and offscreen
// renders (PNG, GIF): the legend (one swatch per sequence, plus the heat ramp when it is on) and
// a caption line. Also the ImGui set-up for offscreen frames.
#pragma once

#include <algorithm>
#include <string>
#include <vector>

#include <glm/vec4.hpp>

#include "render/colormap.h"

struct ImDrawList;

namespace mocast::render {

struct LegendEntry {
  std::string label;
  glm::vec4 color;
};

struct Legend {
  std::vector<LegendEntry> entries;
  bool showHeat = false;
  HeatRamp heat;
};

// The heights in pixels of the legend and of the caption's band at the bottom, so that framing can
// keep the figures out from under them.
inline float legendHeight(const Legend& legend) {
  return 24.0f + 18.0f * (float(legend.entries.size()) + (legend.showHeat ? 2.2f : 0.0f));
}
inline constexpr float kCaptionHeight = 34.0f;
// The legend's width, from its labels in the default font (7 pixels a character).
inline float legendWidth(const Legend& legend) {
  size_t chars = 0;
  for (const LegendEntry& e : legend.entries) chars = std::max(chars, e.label.size());
  return 36.0f + std::max(7.0f * float(chars), legend.showHeat ? 150.0f : 0.0f);
}

// Draws the legend in the top-left corner of the rectangle (x, y, w, h) (ImGui coordinates).
void drawLegend(ImDrawList* list, const Legend& legend, float x, float y);
// Draws a caption in the bottom-left corner.
void drawCaption(ImDrawList* list, const std::string& text, float x, float y, float w, float h);

// ImGui for offscreen frames: a context with the default font and the GL3 backend. It may run on
// a worker thread beside the viewer's own ImGui: begin() takes the UI gate (ui_gate.h) and
// end() gives it back with the previous context current again.
class OffscreenImGui {
 public:
  OffscreenImGui();
  ~OffscreenImGui();
  bool ok() const { return ok_; }
  // Starts a frame of the given size; returns the foreground draw list.
  ImDrawList* begin(int width, int height);
  // Renders what was drawn into the bound framebuffer.
  void end();

 private:
  void* context_ = nullptr;
  void* previous_ = nullptr;  // the context current before begin()
  bool ok_ = false;
};

}  // namespace mocast::render
