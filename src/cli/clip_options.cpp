// Shared clip options (see clip_options.h).
#include "cli/clip_options.h"

#include "cli/command_table.h"

namespace mocast::app {

void ClipOptions::addTo(CLI::App* cmd, bool mapping) {
  cmd->add_option("--units", units, "override the detected units: mm, cm, m, in, ft or cmu");
  cmd->add_option("--up", up, "override the detected up axis: y or z");
  cmd->add_option("--source-fps", sourceFps, "override the clip's stated frame rate");
  cmd->add_option("--non-root-positions", nonRootPositions,
                  "BVH position channels on non-root joints: replace (default) or add to OFFSET");
  cmd->add_option("--skip-frames", skipFrames,
                  "drop this many frames at the start (e.g. a T-pose)");
  if (!mapping) return;
  mapOption =
      cmd->add_option("--map", map,
                      "BVH clips: the joint map to use (configs/jointmaps); default: detected")
          ->expected(0, 1);
  cmd->add_flag("--no-bone-scale", noBoneScale,
                "BVH clips: feed the clip's own bone lengths instead of the model's");
  cmd->add_option(
      "--model-fps", modelFps,
      "BVH clips: the real rate of the model's frames (default 25 for h36m-22, 60 for cmu-25)");
}

Result<motion::MappingOptions> ClipOptions::toMappingOptions() const {
  motion::MappingOptions o;
  o.map = map;
  o.scaleBones = !noBoneScale;
  if (modelFps < 0 || modelFps > 1000)
    return usageError("--model-fps must be between 0 and 1000", "e.g. --model-fps 25");
  o.modelFps = modelFps;
  MOCAST_ASSIGN_OR_RETURN(auto load, toLoadOptions());
  o.nonRootPositions = load.nonRootPositions;
  return o;
}

Result<motion::LoadOptions> ClipOptions::toLoadOptions() const {
  motion::LoadOptions o;
  if (!units.empty()) {
    auto u = motion::parseUnits(units);
    if (!u) return usageError("unknown unit '" + units + "'", "use one of mm, cm, m, in, ft, cmu");
    o.units = *u;
  }
  if (!up.empty()) {
    auto a = motion::parseUpAxis(up);
    if (!a) return usageError("unknown up axis '" + up + "'", "use y or z");
    o.up = *a;
  }
  if (sourceFps < 0 || sourceFps > 10000)
    return usageError("--source-fps must be between 0 and 10000", "e.g. --source-fps 120");
  o.fps = sourceFps;
  auto positions = motion::kNonRootPositionsNames.parse(nonRootPositions);
  if (!positions)
    return usageError("--non-root-positions must be " + motion::kNonRootPositionsNames.choices(),
                      "e.g. --non-root-positions add");
  o.nonRootPositions = *positions;
  if (skipFrames < 0) return usageError("--skip-frames must be 0 or more", "e.g. --skip-frames 1");
  o.skipFrames = skipFrames;
  return o;
}

}  // namespace mocast::app
