// `mocast eval --clips FILES_OR_FOLDERS`: any clips scored with rolling windows, per clip and per
// model beside both baselines (session/clip_benchmark.h), then the mean over the clips.
#pragma once

#include <string>
#include <vector>

#include "cli/clip_options.h"
#include "model/precision.h"

namespace mocast::app {

struct EvalClipsOptions {
  std::vector<std::string> clips;        // files (.bvh, .txt) and folders of them
  std::vector<std::string> checkpoints;  // none: the committed checkpoints
  bool json = false;
  // Per clip, the model mocast picks on its first half (session/model_picker.h), scored on its
  // second half beside the baselines: how the picker fares on clips it has not judged on.
  bool pick = false;
  bool blend = true;  // the pick is blended with the baselines (--no-blend)
  int threads = 0;    // clips scored side by side, one LibTorch thread each; 0: one per core
  model::Precision precision = model::Precision::Float32;
  ClipOptions clipOptions;
};

int runEvalClips(const EvalClipsOptions& options);

}  // namespace mocast::app
