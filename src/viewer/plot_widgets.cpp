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

constexpr ImU32 kAxisText = IM_COL32(170, 170, 170, 255);

// One line plot, drawn in named steps: the frame, the grid and series (cached or not), the band,
// the axes' labels, the cursor, and the hover tooltip that reports a click.
class LinePlot {
 public:
  LinePlot(const LinePlotSpec& spec, const std::vector<PlotSeries>& series)
      : spec_(spec), series_(series) {}

  std::optional<int> draw() {
    layOut();
    if (spec_.cache)
      spec_.cache->draw(*dl_, p0_, p1_, seriesKey(), kPlotBackground,
                        [&](ImDrawList& list) { paintSeries(list); });
    else
      paintSeries(*dl_);
    drawBand();
    drawLabels();
    drawCursor();
    return hover();
  }

 private:
  void layOut() {
    const float width = ImGui::GetContentRegionAvail().x;
    origin_ = ImGui::GetCursorScreenPos();
    const float left = 44.0f, bottom = 18.0f;
    ImGui::InvisibleButton("plot", ImVec2(width, spec_.height));
    active_ = ImGui::IsItemActive();
    hovered_ = ImGui::IsItemHovered();
    dl_ = ImGui::GetWindowDrawList();
    p0_ = ImVec2(origin_.x + left, origin_.y + 4);
    p1_ = ImVec2(origin_.x + width - 6, origin_.y + spec_.height - bottom);
    queueFlatFill(p0_, p1_, kPlotBackground, true);
    for (const PlotSeries& s : series_) {
      n_ = std::max(n_, int(s.values.size()));
      for (float v : s.values)
        if (std::isfinite(v)) yMax_ = std::max(yMax_, v);
    }
    yMax_ = std::ceil(yMax_ * 1.1f / 10.0f) * 10.0f;
  }

  float xAt(float i) const { return n_ <= 1 ? p0_.x : p0_.x + (p1_.x - p0_.x) * i / float(n_ - 1); }
  float yAt(float v) const { return p1_.y - (p1_.y - p0_.y) * std::clamp(v / yMax_, 0.0f, 1.0f); }
  float xLabel(int i) const {
    return i < int(spec_.xLabels.size()) ? spec_.xLabels[size_t(i)] : float(i);
  }

  // What a cached plot is keyed on: the scale follows from the values.
  uint64_t seriesKey() const {
    uint64_t key = kHashSeed;
    for (const PlotSeries& s : series_) {
      key = hashBytes(&s.color, sizeof s.color, key);
      key = hashBytes(s.values.data(), s.values.size() * sizeof(float), key);
    }
    return key;
  }

  // The grid and the series: what a cached plot keeps in its texture.
  void paintSeries(ImDrawList& list) const {
    for (int k = 1; k <= 3; ++k) {
      float y = yAt(yMax_ * k / 4.0f);
      list.AddLine(ImVec2(p0_.x, y), ImVec2(p1_.x, y), IM_COL32(255, 255, 255, 18));
    }
    const int columns = int(p1_.x - p0_.x);
    for (const PlotSeries& s : series_) {
      if (int(s.values.size()) > 2 * columns)
        drawEnvelope(&list, s, columns, p0_.x, [this](float v) { return yAt(v); });
      else
        paintPolyline(list, s);
    }
  }

  // Lines between finite neighbours; a value alone between gaps is a dot.
  void paintPolyline(ImDrawList& list, const PlotSeries& s) const {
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

  void drawBand() const {
    if (!spec_.band || n_ <= 1) return;
    float a = xAt(float(std::max(0, spec_.band->first))),
          b = xAt(float(std::min(n_ - 1, spec_.band->second)));
    dl_->AddRectFilled(ImVec2(a, p0_.y), ImVec2(b, p1_.y), IM_COL32(86, 180, 233, 40));
  }

  // y: three grid values and the unit; x: the first, middle and last labels.
  void drawLabels() const {
    for (int k = 1; k <= 3; ++k) {
      float v = yMax_ * k / 4.0f;
      char buf[16];
      std::snprintf(buf, sizeof buf, "%.0f", v);
      dl_->AddText(ImVec2(origin_.x + 2, yAt(v) - 7), kAxisText, buf);
    }
    dl_->AddText(ImVec2(origin_.x + 2, p0_.y - 2), kAxisText, spec_.yUnit);
    for (int i : {0, n_ / 2, n_ - 1}) {
      if (i < 0 || n_ == 0) continue;
      char buf[24];
      std::snprintf(buf, sizeof buf, "%.0f%s", xLabel(i), spec_.xUnit);
      float tw = ImGui::CalcTextSize(buf).x;
      dl_->AddText(ImVec2(std::clamp(xAt(float(i)) - tw / 2, p0_.x, p1_.x - tw), p1_.y + 2),
                   kAxisText, buf);
    }
  }

  void drawCursor() const {
    if (!spec_.cursor || n_ <= 0) return;
    float x = xAt(float(std::clamp(*spec_.cursor, 0, n_ - 1)));
    dl_->AddLine(ImVec2(x, p0_.y), ImVec2(x, p1_.y), IM_COL32(255, 255, 255, 160), 1.5f);
  }

  // The values under the mouse in a tooltip; the x index when the plot is pressed.
  std::optional<int> hover() const {
    if (!hovered_ || n_ <= 0) return std::nullopt;
    float mx = ImGui::GetIO().MousePos.x;
    int i = std::clamp(
        int(std::lround((mx - p0_.x) / std::max(p1_.x - p0_.x, 1.0f) * float(n_ - 1))), 0, n_ - 1);
    ImGui::BeginTooltip();
    ImGui::Text("%.0f%s", xLabel(i), spec_.xUnit);
    for (const PlotSeries& s : series_)
      if (i < int(s.values.size()) && std::isfinite(s.values[size_t(i)]))
        ImGui::TextColored(ImVec4(s.color.r, s.color.g, s.color.b, 1), "%s: %.1f %s",
                           s.label.c_str(), s.values[size_t(i)], spec_.yUnit);
    ImGui::EndTooltip();
    return active_ ? std::optional<int>(i) : std::nullopt;
  }

  const LinePlotSpec& spec_;
  const std::vector<PlotSeries>& series_;
  ImDrawList* dl_ = nullptr;
  ImVec2 origin_, p0_, p1_;
  bool active_ = false, hovered_ = false;
  int n_ = 0;
  float yMax_ = 1.0f;
};

}  // namespace

std::optional<int> linePlot(const LinePlotSpec& spec, const std::vector<PlotSeries>& series) {
  ImGui::PushID(spec.id);
  std::optional<int> clicked = LinePlot(spec, series).draw();
  ImGui::PopID();
  return clicked;
}

}  // namespace mocast::app
