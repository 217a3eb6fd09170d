// One entry point for reading any clip: BVH by extension, exp-map text (H3.6M or CMU) by its row
// width. Everything that opens a clip (CLI, viewer, training) goes through here.
#pragma once

#include <string>

#include "motion/clip.h"
#include "motion/load_options.h"

namespace mocast::motion {

Result<Clip> loadClip(const std::string& path, const LoadOptions& options = {});

}  // namespace mocast::motion
