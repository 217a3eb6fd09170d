// The built-in demo: a real CMU clip committed in assets/clips (captured motion the committed CMU
// checkpoints never trained on) and the checkpoints that fit it (assets/checkpoints/*, CMU
// skeleton). The synthetic walk mocast generates itself stays for tests and `mocast demo-clip`, and
// stands in when the committed clip is missing.
#pragma once

#include <string>
#include <vector>

#include "base/result.h"

namespace mocast::app {

struct Demo {
  std::string clip;                      // assets/clips/cmu_jumping_1.txt, or the generated walk
  std::vector<std::string> checkpoints;  // committed checkpoints for the CMU skeleton
};

Result<Demo> prepareDemo();

// The demo's clip, relative to the resource root.
inline constexpr const char* kDemoClip = "assets/clips/cmu_jumping_1.txt";

// Writes the demo walk to `path` (CMU exp-map text, 120 Hz).
Status writeDemoClip(const std::string& path, double seconds = 20.0);

}  // namespace mocast::app
