// How well a model fits an open clip, in the terms a user can act on: the rate the model's frames
// are at against the clip's (a BVH clip is resampled to the model's rate), how much of the model's
// joint set the clip's skeleton covers and how much was synthesized, and plain warnings where the
// fit is poor (docs/viewer.md §3.7).
#pragma once

#include <string>
#include <vector>

#include "model/predictor.h"
#include "session/session.h"

namespace mocast::app {

struct ModelFit {
  double modelFps = 0.0;    // the rate of the model's frames, in real frames per second
  double clipFps = 0.0;     // the clip's, the same way
  double resampling = 1.0;  // modelFps / clipFps: above 1 the model sees the clip resampled up
  std::string map;          // the joint map (BVH clips), "" for a dataset clip
  int covered = 0, required = 0, synthesized = 0;
  std::vector<std::string> warnings;
};

// The fit of `model` on `session`'s clip. For a BVH clip, `session` must already hold a model of
// `model`'s joint set (the joint map is the session's).
ModelFit modelFit(const Session& session, const model::PredictorInfo& model);

}  // namespace mocast::app
