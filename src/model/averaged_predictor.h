// The mean of several models' forecasts: models of one joint set, window and rate, each forecast
// from the same observed frames, averaged frame by frame. Two models that err differently err
// less together, and a clip's short past picks the better of two models unreliably; their mean
// is steadier (docs/viewer.md §3.9).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "model/predictor.h"

namespace mocast::model {

// Joins the names, and the checkpoint folders, of the averaged models: "A + B".
inline constexpr const char* kAverageJoin = " + ";

// The parts of a name or checkpoint list joined by kAverageJoin ("A + B" → {A, B}); {name} for
// one model.
std::vector<std::string> averagedParts(const std::string& name);

// A legend's short form of an average's name: "A + 2 more (blended)" for "A + B + C (blended)";
// other names as they are.
std::string shortAverageName(const std::string& name);

// Whether `a` and `b` forecast the same nodes from the same window at the same rate, so that
// their forecasts can be averaged.
bool canAverage(const PredictorInfo& a, const PredictorInfo& b);

// The mean of `models` (at least one; all canAverage with the first). Its info is the first's,
// with the names and the checkpoint folders joined by kAverageJoin.
std::unique_ptr<Predictor> makeAveraged(std::vector<std::shared_ptr<Predictor>> models);

}  // namespace mocast::model
