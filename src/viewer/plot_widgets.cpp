// Line plots and bar charts on ImGui draw lists (see plot_widgets.h).
#include "viewer/plot_widgets.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>

#include <imgui.h>

#include "viewer/flat_fills.h"
#include "viewer/plot_texture.h"

namespace mocast::app {

namespace {
constexpr ImU32 kPlotBackground = IM_COL32(30, 32, 36, 255);

ImU32 color(const glm::vec4& c, float alpha = 1.0f) {
  return ImGui::ColorConvertFloat4ToU32(ImVec4(c.r, c.g, c.b, c.a * alpha));
}

// A series longer than the plot is wide: per pixel column, one bar from the lowest to the highest
// value that falls in it (joined to the previous column's last value). It looks like the full
// polyline, and llvmpipe draws a few hundred rectangles instead of thousands of anti-aliased lines.
template <typename YAt>
void drawEnvelope(ImDrawList* dl, const PlotSeries& s, int columns, float left, const YAt& yAt) {
  const int n = int(s.values.size());
  float last = NAN;
  for (int c = 0; c < columns; ++c) {
    const int from = int(int64_t(c) * (n - 1) / columns),
              to = int(int64_t(c + 1) * (n - 1) / columns);
    float lo = last, hi = last;
    for (int i = from; i <= to; ++i) {
      float v = s.values[size_t(i)];
      if (!std::isfinite(v)) continue;
      lo = std::isfinite(lo) ? std::min(lo, v) : v;
      hi = std::isfinite(hi) ? std::max(hi, v) : v;
      last = v;
    }
    if (!std::isfinite(s.values[size_t(to)])) last = NAN;  // a gap stays a gap
    if (!std::isfinite(lo)) continue;
    const float x = left + float(c);
    dl->AddRectFilled(ImVec2(x, yAt(hi) - 0.9f), ImVec2(x + 1.0f, yAt(lo) + 0.9f), color(s.color));
  }
}

}  // namespace

std::optional<int> linePlot(const LinePlotSpec& spec, const std::vector<PlotSeries>& series) {
  ImGui::PushID(spec.id);
  const float width = ImGui::GetContentRegionAvail().x;
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  const float left = 44.0f, bottom = 18.0f;
  ImGui::InvisibleButton("plot", ImVec2(width, spec.height));
  const bool active = ImGui::IsItemActive();
  const bool hovered = ImGui::IsItemHovered();
  ImDrawList* dl = ImGui::GetWindowDrawList();
  ImVec2 p0(origin.x + left, origin.y + 4),
      p1(origin.x + width - 6, origin.y + spec.height - bottom);
  queueFlatFill(p0, p1, kPlotBackground, true);
  int n = 0;
  float yMax = 1.0f;
  for (const PlotSeries& s : series) {
    n = std::max(n, int(s.values.size()));
    for (float v : s.values)
      if (std::isfinite(v)) yMax = std::max(yMax, v);
  }
  yMax = std::ceil(yMax * 1.1f / 10.0f) * 10.0f;
  auto xAt = [&](float i) { return n <= 1 ? p0.x : p0.x + (p1.x - p0.x) * i / float(n - 1); };
  auto yAt = [&](float v) { return p1.y - (p1.y - p0.y) * std::clamp(v / yMax, 0.0f, 1.0f); };
  // The grid and the series: what a cached plot keeps in its texture.
  auto paintSeries = [&](ImDrawList& list) {
    for (int k = 1; k <= 3; ++k) {
      float y = yAt(yMax * k / 4.0f);
      list.AddLine(ImVec2(p0.x, y), ImVec2(p1.x, y), IM_COL32(255, 255, 255, 18));
    }
    const int columns = int(p1.x - p0.x);
    for (const PlotSeries& s : series) {
      if (int(s.values.size()) > 2 * columns) {
        drawEnvelope(&list, s, columns, p0.x, yAt);
        continue;
      }
      bool drawing = false;
      ImVec2 prev;
      for (int i = 0; i < int(s.values.size()); ++i) {
        float v = s.values[size_t(i)];
        if (!std::isfinite(v)) {
          drawing = false;
          continue;
        }
        ImVec2 pt(xAt(float(i)), yAt(v));
        if (drawing)
          list.AddLine(prev, pt, color(s.color), 1.8f);
        else if (i + 1 >= int(s.values.size()) || !std::isfinite(s.values[size_t(i + 1)]))
          list.AddCircleFilled(pt, 2.0f, color(s.color));
        prev = pt;
        drawing = true;
      }
    }
  };
  if (spec.cache) {
    uint64_t key = kHashSeed;  // the scale follows from the values
    for (const PlotSeries& s : series) {
      key = hashBytes(&s.color, sizeof s.color, key);
      key = hashBytes(s.values.data(), s.values.size() * sizeof(float), key);
    }
    spec.cache->draw(*dl, p0, p1, key, kPlotBackground, paintSeries);
  } else {
    paintSeries(*dl);
  }
  if (spec.band && n > 1) {
    float a = xAt(float(std::max(0, spec.band->first))),
          b = xAt(float(std::min(n - 1, spec.band->second)));
    dl->AddRectFilled(ImVec2(a, p0.y), ImVec2(b, p1.y), IM_COL32(86, 180, 233, 40));
  }
  for (int k = 1; k <= 3; ++k) {
    float v = yMax * k / 4.0f;
    char buf[16];
    std::snprintf(buf, sizeof buf, "%.0f", v);
    dl->AddText(ImVec2(origin.x + 2, yAt(v) - 7), IM_COL32(170, 170, 170, 255), buf);
  }
  dl->AddText(ImVec2(origin.x + 2, p0.y - 2), IM_COL32(170, 170, 170, 255), spec.yUnit);
  // x labels: first, middle, last
  for (int i : {0, n / 2, n - 1}) {
    if (i < 0 || n == 0) continue;
    char buf[24];
    float label = i < int(spec.xLabels.size()) ? spec.xLabels[size_t(i)] : float(i);
    std::snprintf(buf, sizeof buf, "%.0f%s", label, spec.xUnit);
    float tw = ImGui::CalcTextSize(buf).x;
    dl->AddText(ImVec2(std::clamp(xAt(float(i)) - tw / 2, p0.x, p1.x - tw), p1.y + 2),
                IM_COL32(170, 170, 170, 255), buf);
  }
  if (spec.cursor && n > 0) {
    float x = xAt(float(std::clamp(*spec.cursor, 0, n - 1)));
    dl->AddLine(ImVec2(x, p0.y), ImVec2(x, p1.y), IM_COL32(255, 255, 255, 160), 1.5f);
  }
  std::optional<int> clicked;
  if (hovered && n > 0) {
    float mx = ImGui::GetIO().MousePos.x;
    int i = std::clamp(int(std::lround((mx - p0.x) / std::max(p1.x - p0.x, 1.0f) * float(n - 1))),
                       0, n - 1);
    ImGui::BeginTooltip();
    float label = i < int(spec.xLabels.size()) ? spec.xLabels[size_t(i)] : float(i);
    ImGui::Text("%.0f%s", label, spec.xUnit);
    for (const PlotSeries& s : series)
      if (i < int(s.values.size()) && std::isfinite(s.values[size_t(i)]))
        ImGui::TextColored(ImVec4(s.color.r, s.color.g, s.color.b, 1), "%s: %.1f %s",
                           s.label.c_str(), s.values[size_t(i)], spec.yUnit);
    ImGui::EndTooltip();
    if (active) clicked = i;
  }
  ImGui::PopID();
  return clicked;
}

}  // namespace mocast::app
