// Plots cached in a texture (see plot_texture.h).
#include "viewer/plot_texture.h"

#include <cmath>
#include <cstdint>

#include "render/gl.h"

#include <imgui_impl_opengl3.h>

namespace mocast::app {

uint64_t hashBytes(const void* data, size_t size, uint64_t seed) {
  const auto* bytes = static_cast<const unsigned char*>(data);
  for (size_t i = 0; i < size; ++i) seed = (seed ^ bytes[i]) * 1099511628211ull;
  return seed;
}

PlotTexture::~PlotTexture() {
  release();
}

void PlotTexture::release() {
  if (framebuffer_) glDeleteFramebuffers(1, &framebuffer_);
  if (texture_) glDeleteTextures(1, &texture_);
  framebuffer_ = texture_ = 0;
  width_ = height_ = 0;
  valid_ = false;
}

bool PlotTexture::resize(int width, int height) {
  if (framebuffer_ && width == width_ && height == height_) return true;
  release();
  glGenTextures(1, &texture_);
  glBindTexture(GL_TEXTURE_2D, texture_);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  // Shown texel for pixel: nearest is exact, and far cheaper than linear on llvmpipe.
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glBindTexture(GL_TEXTURE_2D, 0);
  glGenFramebuffers(1, &framebuffer_);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture_, 0);
  const bool complete = glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (!complete) {
    release();
    return false;
  }
  width_ = width, height_ = height;
  return true;
}

void PlotTexture::draw(ImDrawList& target, ImVec2 min, ImVec2 max, uint64_t key, ImU32 background,
                       const std::function<void(ImDrawList&)>& paint) {
  const ImVec2 scale = ImGui::GetIO().DisplayFramebufferScale;
  const int width = int(std::lround((max.x - min.x) * scale.x)),
            height = int(std::lround((max.y - min.y) * scale.y));
  if (width <= 0 || height <= 0) return;
  if (failed_ || !resize(width, height)) {
    failed_ = true;
    paint(target);
    return;
  }
  if (!valid_ || key != key_) {
    ImDrawList list(ImGui::GetDrawListSharedData());
    list._ResetForNewFrame();
    list.Flags = target.Flags;
    list.PushClipRect(min, max);
    list.PushTextureID(ImGui::GetIO().Fonts->TexID);
    paint(list);
    ImDrawList* lists[] = {&list};
    ImDrawData data;
    data.Valid = true;
    data.CmdLists = lists;
    data.CmdListsCount = 1;
    data.TotalVtxCount = list.VtxBuffer.Size;
    data.TotalIdxCount = list.IdxBuffer.Size;
    data.DisplayPos = min;
    data.DisplaySize = ImVec2(max.x - min.x, max.y - min.y);
    data.FramebufferScale = scale;

    GLint previous = 0;
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &previous);
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
    const ImVec4 bg = ImGui::ColorConvertU32ToFloat4(background);
    glDisable(GL_SCISSOR_TEST);
    glClearColor(bg.x, bg.y, bg.z, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    ImGui_ImplOpenGL3_RenderDrawData(&data);  // sets its viewport, restores the GL state it uses
    glBindFramebuffer(GL_FRAMEBUFFER, GLuint(previous));
    key_ = key;
    valid_ = true;
  }
  // GL's first row is the bottom one: the image is upright with v running from 1 down to 0.
  target.AddImage(reinterpret_cast<ImTextureID>(intptr_t(texture_)), min, max, ImVec2(0, 1),
                  ImVec2(1, 0));
}

}  // namespace mocast::app
