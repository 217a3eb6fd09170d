// Command-line options shared by every command that opens a clip: unit, up-axis and frame-rate
// overrides and the BVH non-root position policy. Defined once here, used by all commands.
#pragma once

#include <string>

#include <CLI/CLI.hpp>

#include "motion/load_options.h"
#include "motion/result.h"

namespace mocast::app {

struct ClipOptions {
  std::string units;           // --units mm|cm|m|in|ft|cmu
  std::string up;              // --up y|z
  double sourceFps = 0;        // --source-fps N
  std::string nonRootPositions = "replace";  // --non-root-positions replace|add
  int skipFrames = 0;          // --skip-frames N

  void addTo(CLI::App* cmd);
  Result<motion::LoadOptions> toLoadOptions() const;
};

}  // namespace mocast::app
