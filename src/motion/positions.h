// World joint positions for a run of frames: frames × joints × 3 floats, in millimetres, plus the
// names and parents needed to draw or compare them. The currency between motion, model and render.
#pragma once

#include <string>
#include <vector>

namespace mocast::motion {

struct Positions {
  int frames = 0;
  int joints = 0;
  double fps = 0.0;             // rate of these frames
  std::vector<int> frameIndex;  // source frame index of each frame (at this rate)
  std::vector<float> xyz;       // frames × joints × 3, mm

  float* at(int f, int j) { return xyz.data() + (size_t(f) * joints + j) * 3; }
  const float* at(int f, int j) const { return xyz.data() + (size_t(f) * joints + j) * 3; }
  const float* frame(int f) const { return at(f, 0); }
  void resize(int frameCount, int jointCount) {
    frames = frameCount;
    joints = jointCount;
    xyz.assign(size_t(frames) * joints * 3, 0.0f);
    frameIndex.assign(frames, 0);
  }
};

}  // namespace mocast::motion
