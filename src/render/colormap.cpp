// Heat ramp interpolation (see colormap.h).
#include "render/colormap.h"

#include <algorithm>
#include <cmath>

namespace mocast::render {

glm::vec3 HeatRamp::at(float errorMm) const {
  if (stops.empty()) return glm::vec3(1.0f);
  if (stops.size() == 1) return stops[0];
  float t = std::clamp(errorMm / std::max(maxMm, 1e-3f), 0.0f, 1.0f) * float(stops.size() - 1);
  size_t i = std::min(size_t(t), stops.size() - 2);
  float f = t - float(i);
  return stops[i] * (1.0f - f) + stops[i + 1] * f;
}

HeatRamp HeatRamp::defaultRamp() {
  // Light blue → grey → yellow, rising in lightness, readable for deuteranopes and light enough
  // to stand out on the dark background (the same stops as configs/palette.json).
  return {{{0.420f, 0.545f, 0.816f},
           {0.576f, 0.624f, 0.741f},
           {0.718f, 0.698f, 0.584f},
           {0.863f, 0.780f, 0.396f},
           {0.992f, 0.906f, 0.216f}},
          150.0f};
}

}  // namespace mocast::render
