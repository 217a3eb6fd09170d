// `mocast train` in the model plugin: LearnTrajDep's schedule for either architecture
// (docs/models.md §4), a checkpoint after every epoch (atomic, resumable), the validation and
// test errors each epoch. Deterministic for a seed and a thread count.
#pragma once

#include <string>

#include "base/result.h"
#include "model/model_api.h"

namespace mocast::model {

// Trains what `request` names; progress goes to stderr, one JSON line per epoch to stdout when
// asked. An interrupted run (SIGINT, SIGTERM) keeps its finished epochs and says so.
Result<TrainOutcome> runTraining(const TrainRequest& request);

}  // namespace mocast::model
