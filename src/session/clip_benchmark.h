// Scoring models on any clip (BVH or dataset text) with rolling windows, the way a user meets
// them: the error on the clip's own joints, at its own rate, over one horizon in real time that
// every model covers, beside the zero- and constant-velocity baselines seen through the same
// joint set (docs/models.md §6.5). `mocast eval --clips` prints it; the benchmark of the shared
// clips runs it.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "base/result.h"
#include "model/precision.h"
#include "motion/load_options.h"
#include "motion/mapped_motion.h"
#include "session/model_fit.h"
#include "session/session.h"

namespace mocast::app {

struct ClipModelScore {
  std::string model;   // its name (meta.json's, or the baseline's)
  std::string source;  // checkpoint folder, or the baseline's name
  std::string jointSet;
  bool baseline = false;
  double meanMm = 0.0;  // MPJPE averaged over the windows and the horizon's frames
  double lastMm = 0.0;  // at the horizon's last frame
  // The baselines through this model's joint set: on the same clip joints and windows.
  double zeroVelocityMm = 0.0, constantVelocityMm = 0.0;
  double horizonMs = 0.0;  // the horizon and windows these errors are over (the score's)
  int windows = 0;
  ModelFit fit;
  // Why the model was not scored ("" when it was): it observes more frames than the clip has
  // before its last window, or it was trained or validated on this clip (meta.json's
  // training.bvh lists its files). Its errors are then NaN.
  std::string skipped;

  bool beatsBaselines() const { return meanMm < zeroVelocityMm && meanMm < constantVelocityMm; }
  // Not scored, for `why` (kept when a reason is there already): every error NaN.
  void leaveOut(const std::string& why) {
    meanMm = lastMm = zeroVelocityMm = constantVelocityMm = std::nan("");
    if (skipped.empty()) skipped = why;
  }
};

struct ClipScore {
  std::string clip;
  double fps = 0.0;  // real frames per second of the clip as scored
  int windows = 0;   // prediction starts, every `step` frames
  int step = 0;
  double horizonMs = 0.0;              // the horizon every model covers, in real milliseconds
  int horizonFrames = 0;               // the same in the clip's frames
  std::vector<ClipModelScore> models;  // checkpoints in the given order, then the baselines
  // Why no model was scored ("" when some were): the clip is shorter than every model's window.
  std::string skipped;
};

struct ClipBenchmarkOptions {
  int minWindows = 20;  // windows per clip at least (when the clip is long enough)
  // Only windows whose horizon lies within these clip frames (-1: the clip's start and end).
  int firstFrame = -1, endFrame = -1;
  motion::LoadOptions load;
  motion::MappingOptions mapping;
  model::Precision precision = model::Precision::Float32;
  // The picker blends its choice with the baselines, fit on the same past (session/blend_fit.h).
  bool blend = true;
  // It averages its choice with the runners-up where that did better on the same past
  // (model/averaged_predictor.h), blended or not.
  bool average = true;
};

// Scores `checkpoints` (folders; built-in baselines are always added) on the clip at `path`.
Result<ClipScore> scoreClip(const std::string& path, const std::vector<std::string>& checkpoints,
                            const ClipBenchmarkOptions& options = {});
// The same for models another session holds (the viewer's own, at its precision), run under
// their locks; options.precision is then unused.
Result<ClipScore> scoreClip(const std::string& path, const std::vector<SharedModel>& models,
                            const ClipBenchmarkOptions& options = {});

// "no better than constant velocity on this clip: 45.8 mm against 41.8 over 400 ms (20 windows)"
// for a scored model that does not beat both baselines; "" otherwise.
std::string baselineWarning(const ClipScore& score, const ClipModelScore& model);

// The committed checkpoints (assets/checkpoints/*, one level deep), sorted.
std::vector<std::string> committedCheckpoints();

}  // namespace mocast::app
