// Legend, caption and offscreen ImGui (see overlay.h).
#include "render/overlay.h"

#include <algorithm>
#include <cstdio>

#include "render/gl.h"
#include "render/ui_gate.h"

#include <imgui.h>
#include <imgui_impl_opengl3.h>

namespace mocast::render {

namespace {
ImU32 toImColor(const glm::vec4& c) {
  return ImGui::ColorConvertFloat4ToU32(ImVec4(c.r, c.g, c.b, c.a));
}
}  // namespace

void drawLegend(ImDrawList* list, const Legend& legend, float x, float y) {
  const float pad = 8.0f, swatch = 12.0f, lineH = 18.0f;
  float width = 0;
  for (const LegendEntry& e : legend.entries)
    width = std::max(width, ImGui::CalcTextSize(e.label.c_str()).x);
  if (legend.showHeat) width = std::max(width, 150.0f);
  float rows = float(legend.entries.size()) + (legend.showHeat ? 2.2f : 0.0f);
  ImVec2 a(x + pad, y + pad), b(x + pad * 3 + swatch + width, y + pad * 2 + rows * lineH);
  list->AddRectFilled(a, b, IM_COL32(20, 22, 26, 190), 4.0f);
  float cy = y + pad * 1.5f;
  for (const LegendEntry& e : legend.entries) {
    list->AddRectFilled(ImVec2(x + pad * 2, cy + 2), ImVec2(x + pad * 2 + swatch, cy + 2 + swatch),
                        toImColor(e.color), 2.0f);
    list->AddText(ImVec2(x + pad * 3 + swatch, cy), IM_COL32(235, 235, 235, 255), e.label.c_str());
    cy += lineH;
  }
  if (legend.showHeat) {
    list->AddText(ImVec2(x + pad * 2, cy), IM_COL32(235, 235, 235, 255), "joint error (mm)");
    cy += lineH;
    const int steps = 32;
    float x0 = x + pad * 2, x1 = x0 + width + swatch;
    for (int i = 0; i < steps; ++i) {
      float t0 = float(i) / steps, t1 = float(i + 1) / steps;
      glm::vec3 c = legend.heat.at(legend.heat.maxMm * (t0 + t1) * 0.5f);
      list->AddRectFilled(ImVec2(x0 + (x1 - x0) * t0, cy),
                          ImVec2(x0 + (x1 - x0) * t1 + 0.5f, cy + 8),
                          toImColor(glm::vec4(c, 1.0f)));
    }
    char hi[32];
    std::snprintf(hi, sizeof hi, "%.0f+", legend.heat.maxMm);
    list->AddText(ImVec2(x0, cy + 9), IM_COL32(200, 200, 200, 255), "0");
    list->AddText(ImVec2(x1 - ImGui::CalcTextSize(hi).x, cy + 9), IM_COL32(200, 200, 200, 255), hi);
  }
}

void drawCaption(ImDrawList* list, const std::string& text, float x, float y, float w, float h) {
  ImVec2 size = ImGui::CalcTextSize(text.c_str());
  ImVec2 a(x + 8, y + h - size.y - 14), b(a.x + size.x + 12, a.y + size.y + 6);
  list->AddRectFilled(a, b, IM_COL32(20, 22, 26, 190), 4.0f);
  list->AddText(ImVec2(a.x + 6, a.y + 3), IM_COL32(235, 235, 235, 255), text.c_str());
}

OffscreenImGui::OffscreenImGui() {
  std::lock_guard<UiGate> gate(uiGate());
  IMGUI_CHECKVERSION();
  ImGuiContext* previous = ImGui::GetCurrentContext();
  ImGuiContext* ctx = ImGui::CreateContext();
  context_ = ctx;
  ImGui::SetCurrentContext(ctx);
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;
  io.LogFilename = nullptr;
  ok_ = ImGui_ImplOpenGL3_Init("#version 330");
  if (previous) ImGui::SetCurrentContext(previous);
}

OffscreenImGui::~OffscreenImGui() {
  std::lock_guard<UiGate> gate(uiGate());
  ImGuiContext* previous = ImGui::GetCurrentContext();
  ImGui::SetCurrentContext(static_cast<ImGuiContext*>(context_));
  if (ok_) ImGui_ImplOpenGL3_Shutdown();
  ImGui::DestroyContext(static_cast<ImGuiContext*>(context_));
  if (previous && previous != context_) ImGui::SetCurrentContext(previous);
}

ImDrawList* OffscreenImGui::begin(int width, int height) {
  uiGate().lock();  // held until end()
  previous_ = ImGui::GetCurrentContext();
  ImGui::SetCurrentContext(static_cast<ImGuiContext*>(context_));
  ImGuiIO& io = ImGui::GetIO();
  io.DisplaySize = ImVec2(float(width), float(height));
  io.DeltaTime = 1.0f / 30.0f;
  ImGui_ImplOpenGL3_NewFrame();
  ImGui::NewFrame();
  return ImGui::GetForegroundDrawList();
}

void OffscreenImGui::end() {
  ImGui::Render();
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  if (previous_ && previous_ != context_)
    ImGui::SetCurrentContext(static_cast<ImGuiContext*>(previous_));
  previous_ = nullptr;
  uiGate().unlock();
}

}  // namespace mocast::render
