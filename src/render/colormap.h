// The error heat ramp: a sequential, colour-blind-safe ramp (stops come from configs/palette.json)
// mapping an error in mm to a colour, with the range shown in the legend.
#pragma once

#include <vector>

#include <glm/vec3.hpp>

namespace mocast::render {

struct HeatRamp {
  std::vector<glm::vec3> stops;  // evenly spaced from low to high error
  float maxMm = 150.0f;          // errors at or above this get the last stop

  glm::vec3 at(float errorMm) const;
  static HeatRamp defaultRamp();
};

}  // namespace mocast::render
