// The fixed skeletons behind the exp-map datasets, as LearnTrajDep defines them
// (docs/data.md §5.4 and §5.5): H3.6M's 32 joints in mm and CMU's 38 joints with offsets × 70.
#pragma once

#include "motion/skeleton.h"

namespace mocast::motion {

// 32 joints; joint 0 has 3 position + 3 exp-map channels, the others 3 exp-map channels (99).
Skeleton h36mSkeleton();
// 38 joints laid out the same way (117 channels).
Skeleton cmuSkeleton();

}  // namespace mocast::motion
