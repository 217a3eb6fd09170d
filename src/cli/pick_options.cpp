// The pick's flags and the pick (see pick_options.h).
#include "cli/pick_options.h"

#include <cstdint>
#include <cstdio>

#include "session/clip_benchmark.h"

namespace mocast::app {

void addBlendOption(CLI::App* cmd, bool& blend) {
  cmd->add_flag(
      "--no-blend", [&blend](std::int64_t) { blend = false; },
      "show the picked model's own forecasts, not blended with the baselines by weights fit on the "
      "clip's past");
}

void addNoPickOption(CLI::App* cmd, bool& pick) {
  cmd->add_flag(
      "--no-pick", [&pick](std::int64_t) { pick = false; },
      "with no model named, show the clip alone instead of the committed model that fits it");
}

Result<ModelChoice> pickForClip(const std::string& clip, const ClipOptions& clipOptions,
                                model::Precision precision, bool blend, int before) {
  ClipBenchmarkOptions options;
  MOCAST_ASSIGN_OR_RETURN(options.load, clipOptions.toLoadOptions());
  MOCAST_ASSIGN_OR_RETURN(options.mapping, clipOptions.toMappingOptions());
  options.precision = precision;
  options.blend = blend;
  return pickModel(clip, committedCheckpoints(), before, options);
}

void sayPick(const ModelChoice& choice) {
  std::printf("picked %s: %s\n", choice.name.c_str(), choice.why.c_str());
}

}  // namespace mocast::app
