// Parsing `START:END:STEP` frame ranges (END exclusive; any part may be left out).
#pragma once

#include <string>

#include "base/result.h"
#include "motion/fk.h"

namespace mocast::app {

Result<motion::FrameRange> parseFrameRange(const std::string& text, const std::string& flag);

}  // namespace mocast::app
