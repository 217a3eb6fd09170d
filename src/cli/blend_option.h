// --no-blend, on every command that picks a model for a clip: the pick's own forecasts instead
// of its blend with the baselines (model/blended_predictor.h, docs/viewer.md §3.8).
#pragma once

#include <CLI/CLI.hpp>

namespace mocast::app {

// `blend` is true until the flag is given.
void addBlendOption(CLI::App* cmd, bool& blend);

}  // namespace mocast::app
