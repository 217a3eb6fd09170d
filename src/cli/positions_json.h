// Joint positions as JSON for --json output: [frame][joint][x, y, z] in mm, rounded.
#pragma once

#include <nlohmann/json.hpp>

#include "motion/positions.h"

namespace mocast::app {

// Each coordinate rounded to `decimals` places (keeps the output short and stable).
nlohmann::json positionsJson(const motion::Positions& p, int decimals);

}  // namespace mocast::app
