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
  // Cividis-like: dark blue → grey → yellow, readable for deuteranopes.
  return {{{0.0f, 0.135f, 0.304f},
           {0.29f, 0.33f, 0.42f},
           {0.49f, 0.49f, 0.47f},
           {0.74f, 0.68f, 0.44f},
           {0.995f, 0.91f, 0.22f}},
          150.0f};
}

}  // namespace mocast::render
