// Choices a user can make when a clip is read: how to treat BVH position channels on non-root
// joints, and overrides for the detected units, up axis and frame rate (docs/viewer.md §2).
#pragma once

#include <optional>

#include "base/enum_names.h"
#include "motion/units.h"

namespace mocast::motion {

enum class NonRootPositions { Replace, Add };  // Replace: the channel replaces that OFFSET value
inline constexpr EnumNames<NonRootPositions, 2> kNonRootPositionsNames{{"replace", "add"}};
static_assert(kNonRootPositionsNames.size() == std::size_t(NonRootPositions::Add) + 1,
              "a name per NonRootPositions");

struct LoadOptions {
  NonRootPositions nonRootPositions = NonRootPositions::Replace;
  std::optional<Units> units;  // override the detected units
  std::optional<UpAxis> up;    // override the detected up axis
  double fps = 0.0;            // > 0: override the stated frame rate
  int skipFrames = 0;          // drop this many leading frames (e.g. a T-pose first frame)
  // > 0: keep only the first N frames (after skipFrames), last first. The picker judges on a
  // clip's past played backwards too (docs/viewer.md §3.10); no command-line option sets it.
  int reversedFirstFrames = 0;
};

}  // namespace mocast::motion
