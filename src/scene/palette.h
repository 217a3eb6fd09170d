// The colours from configs/palette.json: ground truth, one colour per model family, the heat
// ramp and the viewer's background. Used by the viewer, `mocast render` and every export, so a
// legend means the same everywhere (the GIF palette reserves these exact colours).
#pragma once

#include <string>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "render/colormap.h"
#include "session/session.h"

namespace mocast::app {

struct Palette {
  glm::vec3 background{0.165f, 0.173f, 0.192f};
  glm::vec3 floorA{0.29f, 0.31f, 0.33f}, floorB{0.34f, 0.35f, 0.38f};
  glm::vec4 groundTruth{0.66f, 0.66f, 0.66f, 1.0f};
  glm::vec4 ltd{0.337f, 0.706f, 0.914f, 1.0f};
  glm::vec4 dense{0.902f, 0.624f, 0.0f, 1.0f};
  glm::vec4 simlpe{0.0f, 0.620f, 0.451f, 1.0f};
  glm::vec4 zeroVelocity{0.8f, 0.475f, 0.655f, 1.0f};
  std::vector<glm::vec4> others;
  glm::vec4 observedBand{0.337f, 0.706f, 0.914f, 0.25f};
  render::HeatRamp heat = render::HeatRamp::defaultRamp();

  // The colour of the index-th model named `name` ("ltd-…", "dense-…", "simlpe-…",
  // "zero-velocity", other).
  glm::vec4 modelColor(const std::string& name, int index) const;
};

// The colour of the session's newest track: its family's (modelColor), or, when another track
// already shows that colour (two LearnTraj fine-tunes side by side), the first "other" colour
// no track has, so that every legend entry can be told apart.
glm::vec4 newTrackColor(const Session& session);

// Loads configs/palette.json (falls back to the built-in colours, with a warning, if absent).
const Palette& palette();

// "#rrggbb" or "#rrggbbaa" → colour; false if malformed.
bool parseHexColor(const std::string& hex, glm::vec4& out);

}  // namespace mocast::app
