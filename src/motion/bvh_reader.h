// BVH reader: a single pass over the whole file, following the policy table in docs/viewer.md §2
// (any channel order per joint, 0-6 channels, End Sites, several roots, any line ending, case-
// insensitive keywords, scientific notation). Bad input gives an Error with line and column.
#pragma once

#include <string>
#include <string_view>

#include "motion/clip.h"
#include "motion/load_options.h"

namespace mocast::motion {

// Parses BVH text. `path` is only used in messages.
Result<Clip> parseBvh(std::string_view path, std::string_view text,
                      const LoadOptions& options = {});

// Reads and parses a BVH file.
Result<Clip> loadBvh(const std::string& path, const LoadOptions& options = {});

// Common frame rates that a stated Frame Time is snapped to when within 0.1% (docs/viewer.md
// §2.10).
double snapFrameRate(double fps);

}  // namespace mocast::motion
