// A walking figure that mocast makes itself, on the CMU exp-map skeleton: the built-in demo clip
// (no shared data is shipped, docs/data.md §7). Gait angles are smooth periodic curves with a
// little variation, at 120 Hz like the CMU files.
#pragma once

#include <string>

#include "motion/clip.h"

namespace mocast::motion {

struct WalkSettings {
  double seconds = 20.0;
  double fps = 120.0;
  double stridePeriod = 1.1;  // seconds per gait cycle
  double speedMmPerS = 1300.0;
  unsigned seed = 7;  // variation between cycles
};

Clip syntheticWalk(const WalkSettings& settings = {});

// CMU/H3.6M exp-map text: one comma-separated row of channel values per frame.
std::string formatExpmap(const Clip& clip);
Status saveExpmap(const Clip& clip, const std::string& path);

}  // namespace mocast::motion
