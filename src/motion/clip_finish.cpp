// Reader post-processing shared by all formats (see clip_finish.h).
#include "motion/clip_finish.h"

#include <algorithm>

namespace mocast::motion {

namespace {

// The first `count` frames, last first; units and up axis were read from the whole clip.
void keepFirstReversed(Clip& clip, int count) {
  const size_t stride = size_t(clip.skeleton.channelCount);
  clip.frameCount = std::min(count, clip.frameCount);
  clip.values.resize(size_t(clip.frameCount) * stride);
  for (int a = 0, b = clip.frameCount - 1; a < b; ++a, --b)
    std::swap_ranges(clip.row(a), clip.row(a) + stride, clip.row(b));
}

}  // namespace

void finishClip(Clip& clip, const LoadOptions& options) {
  if (options.fps > 0) {
    clip.fps = options.fps;
    clip.frameTime = 1.0 / options.fps;
    clip.fpsEstimated = false;
    if (clip.format == Format::Bvh) clip.datasetFps = options.fps;
  }
  if (options.skipFrames > 0 && clip.frameCount > 0) {
    int skip = std::min(options.skipFrames, clip.frameCount);
    size_t stride = size_t(clip.skeleton.channelCount);
    clip.values.erase(clip.values.begin(), clip.values.begin() + skip * stride);
    clip.frameCount -= skip;
  }
  clip.detectedUp = detectUpAxis(clip);
  clip.up = options.up ? *options.up : clip.detectedUp;
  clip.upOverridden = options.up.has_value();
  clip.units = detectUnits(clip);
  if (options.units) {
    clip.units.units = *options.units;
    clip.units.overridden = true;
    clip.units.reason = "set by the user; the guess was " +
                        std::string(unitsName(clip.units.detected)) + ": " + clip.units.reason;
  }
  if (options.reversedFirstFrames > 0) keepFirstReversed(clip, options.reversedFirstFrames);
}

}  // namespace mocast::motion
