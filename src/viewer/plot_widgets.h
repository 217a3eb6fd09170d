// Small plots drawn with Dear ImGui's draw lists (ImPlot is not in Debian): line plots with
// several coloured series and a cursor. They return where the user clicked so that plots can move
// the shared playhead. (The per-joint errors are a table: joint_table.h.)
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <glm/vec4.hpp>

namespace mocast::app {

class PlotTexture;

struct PlotSeries {
  std::string label;
  glm::vec4 color;
  std::vector<float> values;  // NaN = missing
};

struct LinePlotSpec {
  const char* id;
  float height = 120.0f;
  std::vector<float> xLabels;  // one label value per x index (e.g. ms); empty = indices
  const char* xUnit = "";
  const char* yUnit = "mm";
  std::optional<int> cursor;                // x index of the vertical cursor
  std::optional<std::pair<int, int>> band;  // shaded x range
  // Where set, the grid and the series are drawn from this texture, and drawn again only when
  // they change: for long series (the rolling error over a clip), which change seldom.
  PlotTexture* cache = nullptr;
};

// Returns the x index clicked (or dragged to), if any.
std::optional<int> linePlot(const LinePlotSpec& spec, const std::vector<PlotSeries>& series);

}  // namespace mocast::app
