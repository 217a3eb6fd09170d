// The last step of every reader: apply the user's overrides (fps, units, up axis, skipped frames)
// and record how units and up axis were decided.
#pragma once

#include "motion/clip.h"
#include "motion/load_options.h"

namespace mocast::motion {

void finishClip(Clip& clip, const LoadOptions& options);

}  // namespace mocast::motion
