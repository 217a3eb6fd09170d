// Solid rectangles the viewer clears straight into the framebuffer before ImGui draws, in place of
// ImGui filling them. On llvmpipe a blended, textured ImGui fill of a panel costs milliseconds a
// frame and a scissored glClear almost nothing. Only for a fill that lies under everything else
// drawn there: the docked panels' backgrounds, the menu bar, the plots' backgrounds.
#pragma once

#include <vector>

#include <imgui.h>

namespace mocast::app {

struct FlatFill {
  ImVec2 min, max;  // ImGui screen coordinates (pixels from the top left)
  ImVec4 color;     // opaque
};

// Queues a fill for this frame. clipToWindow (only between ImGui::Begin and End) clips it to the
// current window's clip rectangle, as ImGui would clip its own fill.
void queueFlatFill(ImVec2 min, ImVec2 max, ImU32 color, bool clipToWindow);
void queueFlatFill(ImVec2 min, ImVec2 max, const ImVec4& color, bool clipToWindow);
// This frame's fills, in the order queued; empties the queue.
std::vector<FlatFill> takeFlatFills();
// Clears each fill into the current framebuffer (framebufferHeight pixels tall, `scale` framebuffer
// pixels per ImGui pixel).
void clearFlatFills(const std::vector<FlatFill>& fills, ImVec2 scale, int framebufferHeight);

}  // namespace mocast::app
