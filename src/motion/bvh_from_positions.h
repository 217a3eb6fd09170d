// Joint positions → joint rotations on a fixed skeleton, so that a forecast (positions only) can
// be written as BVH: each joint turns to point its bones at the predicted child positions while
// the bone lengths stay those of the source skeleton.
#pragma once

#include "motion/clip.h"
#include "motion/positions.h"

namespace mocast::motion {

struct PositionFit {
  Clip clip;  // BVH-ready: Euler ZXY channels (root: position too), mm, +Y up
  // |predicted bone length - skeleton bone length| over every frame and non-zero bone, mm.
  double maxBoneDeviationMm = 0, meanBoneDeviationMm = 0;
  // Distance between the fitted skeleton's joints and the given positions, mm.
  double maxPositionErrorMm = 0, meanPositionErrorMm = 0;
};

// `positions` are in mm and +Y up, as forwardKinematics(source, {.yUp = true}) gives them; the
// source skeleton's offsets are converted to the same units and axes. A joint with one bone
// below it takes the smallest turn from its parent's frame; with several, the rotation that fits
// all their directions best (Horn's quaternion method).
Result<PositionFit> fitRotations(const Clip& source, const Positions& positions);

}  // namespace mocast::motion
