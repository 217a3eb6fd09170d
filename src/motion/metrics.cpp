// MPJPE helpers (see metrics.h).
#include "motion/metrics.h"

#include <cassert>
#include <cmath>

namespace mocast::motion {

float jointError(const Positions& a, const Positions& b, int frame, int joint) {
  const float* p = a.at(frame, joint);
  const float* q = b.at(frame, joint);
  double dx = p[0] - q[0], dy = p[1] - q[1], dz = p[2] - q[2];
  return float(std::sqrt(dx * dx + dy * dy + dz * dz));
}

std::vector<float> mpjpePerFrame(const Positions& predicted, const Positions& truth) {
  assert(predicted.frames == truth.frames && predicted.joints == truth.joints &&
         "mpjpePerFrame needs positions of the same shape");
  std::vector<float> out(predicted.frames, 0.0f);
  for (int f = 0; f < predicted.frames; ++f) {
    double sum = 0;
    for (int j = 0; j < predicted.joints; ++j) sum += jointError(predicted, truth, f, j);
    out[f] = predicted.joints ? float(sum / predicted.joints) : 0.0f;
  }
  return out;
}

std::vector<float> errorPerJoint(const Positions& predicted, const Positions& truth, int frame) {
  std::vector<float> out(predicted.joints);
  for (int j = 0; j < predicted.joints; ++j) out[j] = jointError(predicted, truth, frame, j);
  return out;
}

}  // namespace mocast::motion
