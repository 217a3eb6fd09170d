// Parsing `START:END:STEP` frame ranges (END exclusive; any part may be left out).
#pragma once

#include <string>

#include "motion/fk.h"
#include "base/result.h"

namespace mocast::app {

Result<motion::FrameRange> parseFrameRange(const std::string& text, const std::string& flag);

}  // namespace mocast::app
