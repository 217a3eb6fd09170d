// Command-line options shared by every command that opens a clip: unit, up-axis and frame-rate
// overrides, the BVH non-root position policy, and how a BVH clip meets a model (joint map, bone
// scaling, model rate). Defined once here, used by all commands.
#pragma once

#include <string>

#include <CLI/CLI.hpp>

#include "base/result.h"
#include "motion/load_options.h"
#include "motion/mapped_motion.h"

namespace mocast::app {

struct ClipOptions {
  std::string units;                         // --units mm|cm|m|in|ft|cmu
  std::string up;                            // --up y|z
  double sourceFps = 0;                      // --source-fps N
  std::string nonRootPositions = "replace";  // --non-root-positions replace|add
  int skipFrames = 0;                        // --skip-frames N
  std::string map;           // --map [NAME]: a joint map by name; bare --map asks for the mapping
  bool noBoneScale = false;  // --no-bone-scale
  double modelFps = 0;       // --model-fps N
  CLI::Option* mapOption = nullptr;

  // `mapping`: also the options for BVH clips fed to models (--map, --no-bone-scale, --model-fps).
  void addTo(CLI::App* cmd, bool mapping = false);
  Result<motion::LoadOptions> toLoadOptions() const;
  Result<motion::MappingOptions> toMappingOptions() const;
  bool mapGiven() const { return mapOption && mapOption->count() > 0; }
};

}  // namespace mocast::app
