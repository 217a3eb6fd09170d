// The past played backwards (see past_backwards.h).
#include "session/past_backwards.h"

#include <algorithm>
#include <cmath>

#include "motion/fk.h"

namespace mocast::app {

ClipBenchmarkOptions playedBackwards(const ClipBenchmarkOptions& past, const motion::Clip& clip) {
  ClipBenchmarkOptions backwards = past;
  // A dataset clip's session frames are every datasetStep-th row of its file.
  backwards.load.reversedFirstFrames = past.endFrame * clip.datasetStep;
  backwards.endFrame = -1;
  return backwards;
}

bool staysInPlace(const motion::Clip& clip, int frames) {
  motion::FkOptions options;
  options.datasetRate = clip.format != motion::Format::Bvh;
  options.frames.end = frames;
  options.yUp = true;
  const motion::Positions positions = motion::forwardKinematics(clip, options);
  if (positions.frames == 0 || positions.joints == 0) return true;
  double low = positions.at(0, 0)[1], high = low;
  for (int j = 0; j < positions.joints; ++j)
    low = std::min(low, double(positions.at(0, j)[1])),
    high = std::max(high, double(positions.at(0, j)[1]));
  const double reach = kInPlaceTravel * (high - low);
  auto centreOverGround = [&](int f) {
    double x = 0.0, z = 0.0;
    for (int j = 0; j < positions.joints; ++j)
      x += positions.at(f, j)[0], z += positions.at(f, j)[2];
    return std::make_pair(x / positions.joints, z / positions.joints);
  };
  const auto [x0, z0] = centreOverGround(0);
  for (int f = 1; f < positions.frames; ++f) {
    const auto [x, z] = centreOverGround(f);
    if (std::hypot(x - x0, z - z0) >= reach) return false;
  }
  return true;
}

ClipScore withWindowsOf(ClipScore forward, const ClipScore& backward) {
  if (!backward.skipped.empty() || backward.models.size() != forward.models.size()) return forward;
  for (size_t i = 0; i < forward.models.size(); ++i) {
    ClipModelScore& f = forward.models[i];
    const ClipModelScore& b = backward.models[i];
    if (f.source != b.source || !f.skipped.empty() || !b.skipped.empty() || b.windows == 0)
      continue;
    const double wf = f.windows, wb = b.windows, all = wf + wb;
    for (double ClipModelScore::*error :
         {&ClipModelScore::meanMm, &ClipModelScore::lastMm, &ClipModelScore::zeroVelocityMm,
          &ClipModelScore::constantVelocityMm})
      f.*error = (wf * f.*error + wb * b.*error) / all;
    f.windows += b.windows;
  }
  return forward;
}

}  // namespace mocast::app
