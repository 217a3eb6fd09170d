// --no-blend (see blend_option.h).
#include "cli/blend_option.h"

#include <cstdint>

namespace mocast::app {

void addBlendOption(CLI::App* cmd, bool& blend) {
  cmd->add_flag(
      "--no-blend", [&blend](std::int64_t) { blend = false; },
      "show the picked model's own forecasts, not blended with the baselines by weights fit on the "
      "clip's past");
}

}  // namespace mocast::app
