// Errors between predicted and true positions: MPJPE (mean per-joint position error, mm) per
// frame and per joint, with the dataset convention of averaging over every skeleton joint.
#pragma once

#include <vector>

#include "motion/positions.h"

namespace mocast::motion {

// Euclidean distance of one joint in one frame.
float jointError(const Positions& a, const Positions& b, int frame, int joint);

// Mean over all joints of each frame (both must have the same shape).
std::vector<float> mpjpePerFrame(const Positions& predicted, const Positions& truth);

// Error of each joint in one frame.
std::vector<float> errorPerJoint(const Positions& predicted, const Positions& truth, int frame);

}  // namespace mocast::motion
