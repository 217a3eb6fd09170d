// The built-in demo: a walking clip that mocast generates itself (no shared data is
// shipped) and the committed checkpoints that fit it (assets/checkpoints/*, CMU skeleton).
#pragma once

#include <string>
#include <vector>

#include "base/result.h"

namespace mocast::app {

struct Demo {
  std::string clip;                      // generated on first use into the user's cache folder
  std::vector<std::string> checkpoints;  // committed checkpoints for the CMU skeleton
};

Result<Demo> prepareDemo();

// Writes the demo walk to `path` (CMU exp-map text, 120 Hz).
Status writeDemoClip(const std::string& path, double seconds = 20.0);

}  // namespace mocast::app
