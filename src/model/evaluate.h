// Scoring predictors on a test set the way LearnTrajDep does (docs/models.md §6.1): the prediction
// starts as a copy of the ground truth, the joint set's coordinates are overwritten with the
// prediction, twins are copied, and MPJPE is averaged over every skeleton joint (32 or 38).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "model/predictor.h"
#include "model/protocol.h"

namespace mocast::model {

// Frames (0-based within the future) at which errors are reported, and their labels in ms.
std::vector<int> horizonFrames(int outputN);
std::vector<int> horizonMs(int outputN, double frameMs = 40.0);

struct EvalRow {
  std::string model;
  std::string action;                        // or "average"
  std::vector<std::optional<double>> mpjpe;  // one per horizon; empty where the model stops short
  int windows = 0;
};

struct EvalTable {
  Protocol protocol = Protocol::Ltd8;
  Dataset dataset = Dataset::H36m;
  std::vector<int> horizonsMs;
  std::vector<EvalRow> rows;
  std::vector<std::string> actions;     // evaluated
  std::vector<std::string> incomplete;  // left out, with reason in the note
  std::string note;
};

// Per-future-frame MPJPE (mm, all skeleton joints) for each window of `set`.
std::vector<std::vector<float>> windowErrors(Predictor& predictor, const TestSet& set);

EvalTable evaluate(const std::vector<Predictor*>& predictors, const TestSet& set);

// Mean error over all windows for each future frame (used as a training validation number).
std::vector<double> meanErrorPerFrame(Predictor& predictor, const TestSet& set);

}  // namespace mocast::model
