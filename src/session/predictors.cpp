// Predictor opening (see predictors.h).
#include "session/predictors.h"

#include "base/user_error.h"
#include "model/averaged_predictor.h"
#include "motion/joint_set.h"
#include "session/model_plugin.h"

namespace mocast::app {

model::Dataset datasetHint(motion::Format format) {
  return format == motion::Format::H36m ? model::Dataset::H36m : model::Dataset::Cmu;
}

namespace {

// "A + B": the checkpoints A and B, their forecasts averaged (model/averaged_predictor.h).
Result<std::unique_ptr<model::Predictor>> openAveraged(const std::string& name,
                                                       model::Precision precision) {
  std::vector<std::shared_ptr<model::Predictor>> models;
  for (const std::string& part : model::averagedParts(name)) {
    MOCAST_ASSIGN_OR_RETURN(auto p, openPredictor(part, model::Dataset::H36m, nullptr, precision));
    if (!models.empty() && !model::canAverage(models.front()->info(), p->info()))
      return usageError(part + " forecasts another window or rate than " +
                            models.front()->info().name + ", so the two cannot be averaged",
                        "average models of one joint set, window and frame rate");
    models.push_back(std::move(p));
  }
  return model::makeAveraged(std::move(models));
}

}  // namespace

bool isBaselineName(const std::string& name) {
  return name == kZeroVelocity || name == kConstantVelocity;
}

Result<std::unique_ptr<model::Predictor>> openPredictor(const std::string& name,
                                                        model::Dataset datasetHint,
                                                        const model::Predictor* like,
                                                        model::Precision precision) {
  if (isBaselineName(name)) {
    auto make = name == kZeroVelocity ? model::makeZeroVelocity : model::makeConstantVelocity;
    if (like) {
      const auto& info = like->info();
      return make(info.jointSet, info.spec.inputN, info.spec.outputN, info.fps, info.frameStep);
    }
    if (datasetHint == model::Dataset::Cmu)
      return make(motion::cmu25(), 10, 25, 25.0, motion::kDatasetFrameStep);
    if (datasetHint == model::Dataset::H36m)
      return make(motion::h36m22(), 10, 10, 25.0, motion::kDatasetFrameStep);
    return usageError(name + " needs to know the dataset",
                      "add a --checkpoint, or name the data folder");
  }
  if (name.find(model::kAverageJoin) != std::string::npos) return openAveraged(name, precision);
  MOCAST_ASSIGN_OR_RETURN(auto api, modelApi());
  return api->loadPredictor(name, precision);
}

Result<std::vector<std::unique_ptr<model::Predictor>>> openPredictors(
    const std::vector<std::string>& checkpoints, bool zeroVelocity, model::Dataset datasetHint,
    model::Precision precision) {
  std::vector<std::unique_ptr<model::Predictor>> out;
  for (const std::string& c : checkpoints) {
    MOCAST_ASSIGN_OR_RETURN(
        auto p,
        openPredictor(c, datasetHint, out.empty() ? nullptr : out.front().get(), precision));
    out.push_back(std::move(p));
  }
  if (zeroVelocity) {
    const model::Predictor* like = nullptr;
    for (const auto& p : out)
      if (!like || p->info().spec.outputN > like->info().spec.outputN) like = p.get();
    MOCAST_ASSIGN_OR_RETURN(auto z, openPredictor(kZeroVelocity, datasetHint, like));
    out.push_back(std::move(z));
  }
  return out;
}

}  // namespace mocast::app
