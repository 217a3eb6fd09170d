// A plot's slow-changing part (its series) drawn once into a texture and shown as one image, and
// drawn again only when what it shows changes. On llvmpipe every ImGui triangle costs set-up time,
// and a clip-long error series is thousands of them each frame, though it changes only while
// forecasts fill in.
#pragma once

#include <cstdint>
#include <functional>

#include <imgui.h>

namespace mocast::app {

class PlotTexture {
 public:
  PlotTexture() = default;
  PlotTexture(const PlotTexture&) = delete;
  PlotTexture& operator=(const PlotTexture&) = delete;
  ~PlotTexture();

  // Draws `min`..`max` (ImGui screen coordinates) into `target`: from the texture when it already
  // holds `key` at this size, otherwise after drawing `paint` into it (on `background`). `paint`
  // gets a draw list whose coordinates are those of the screen. Falls back to painting straight
  // into `target` when no framebuffer can be made.
  void draw(ImDrawList& target, ImVec2 min, ImVec2 max, uint64_t key, ImU32 background,
            const std::function<void(ImDrawList&)>& paint);
  // Frees the GL objects; the window's context must be current.
  void release();

 private:
  bool resize(int width, int height);

  unsigned framebuffer_ = 0, texture_ = 0;  // GL names
  int width_ = 0, height_ = 0;
  uint64_t key_ = 0;
  bool valid_ = false, failed_ = false;
};

// FNV-1a over raw bytes, for plot keys: chain calls by passing the last result as `seed`.
constexpr uint64_t kHashSeed = 1469598103934665603ull;
uint64_t hashBytes(const void* data, size_t size, uint64_t seed = kHashSeed);

}  // namespace mocast::app
