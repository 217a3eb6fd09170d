// A motion clip as read from a file: the skeleton, the frame rate and one row of channel values per
// frame (root translation and local rotations, in the file's own units and conventions), plus
// what the reader noticed on the way (warnings) and the units / up-axis decision.
#pragma once

#include <string>
#include <vector>

#include "base/enum_names.h"
#include "base/result.h"
#include "motion/skeleton.h"
#include "motion/units.h"

namespace mocast::motion {

enum class Format { Bvh, H36m, Cmu };
inline constexpr EnumNames<Format, 3> kFormatNames{{"bvh", "h36m", "cmu"}};
static_assert(kFormatNames.size() == std::size_t(Format::Cmu) + 1, "a name per Format");
inline std::string_view formatName(Format f) {
  return kFormatNames[f];
}

struct Warning {
  int line = 0;  // 1-based line in the source file, 0 when it concerns the whole file
  std::string what;
};

struct Clip {
  std::string path;
  Format format = Format::Bvh;
  Skeleton skeleton;

  double fps = 0.0;           // the clip's own rate (frames per second)
  double frameTime = 0.0;     // as stated by the file (BVH), or 1 / fps
  bool fpsEstimated = false;  // true when the file does not state its rate (CMU exp-map)

  // The dataset convention (docs/data.md §6.1): H3.6M and CMU models see every `datasetStep`-th
  // frame and label those frames 40 ms apart (25 Hz), whatever the true rate.
  int datasetStep = 1;
  double datasetFps = 0.0;  // 25 for h36m / cmu; equal to fps for BVH

  int frameCount = 0;
  std::vector<float> values;  // frameCount × skeleton.channelCount, row-major

  UnitsDecision units;  // what the positions' unit is, how it was decided
  UpAxis up = UpAxis::Y;
  UpAxis detectedUp = UpAxis::Y;  // the guess, kept when the user overrides it
  bool upOverridden = false;

  std::vector<Warning> warnings;

  const float* row(int frame) const {
    return values.data() + size_t(frame) * skeleton.channelCount;
  }
  float* row(int frame) { return values.data() + size_t(frame) * skeleton.channelCount; }
  double durationSeconds() const { return fps > 0 ? frameCount / fps : 0.0; }
};

}  // namespace mocast::motion
