// Opening the models a command names: a checkpoint folder (through the LibTorch plugin) or a
// built-in baseline (zero or constant velocity), which is a model wherever a model can appear.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "base/result.h"
#include "model/dataset.h"
#include "model/precision.h"
#include "model/predictor.h"
#include "motion/clip.h"

namespace mocast::app {

inline constexpr const char* kZeroVelocity = "zero-velocity";
inline constexpr const char* kConstantVelocity = "constant-velocity";
// Whether `name` is a built-in baseline rather than a checkpoint folder.
bool isBaselineName(const std::string& name);

// The dataset whose defaults zero-velocity takes for a clip: its own for H3.6M and CMU clips;
// "cmu" for BVH clips, which reach cmu-25 through their joint map (the cgspeed skeleton's set).
model::Dataset datasetHint(motion::Format format);

// `name` is a checkpoint folder, several joined by model::kAverageJoin (their mean), or a
// baseline's name. A baseline takes its joint set and window
// from `like` (another model), or from the dataset defaults (h36m 10→10, cmu 10→25).
// `precision` is the GCN's arithmetic (model/precision.h).
Result<std::unique_ptr<model::Predictor>> openPredictor(
    const std::string& name, model::Dataset datasetHint, const model::Predictor* like = nullptr,
    model::Precision precision = model::Precision::Float32);

// The models of a command line: each --checkpoint, then zero-velocity if asked for.
Result<std::vector<std::unique_ptr<model::Predictor>>> openPredictors(
    const std::vector<std::string>& checkpoints, bool zeroVelocity, model::Dataset datasetHint,
    model::Precision precision = model::Precision::Float32);

}  // namespace mocast::app
