// The mean of several models' forecasts (see averaged_predictor.h).
#include "model/averaged_predictor.h"

#include <cassert>

namespace mocast::model {

namespace {

class AveragedPredictor final : public Predictor {
 public:
  explicit AveragedPredictor(std::vector<std::shared_ptr<Predictor>> models)
      : models_(std::move(models)), info_(models_.front()->info()) {
    for (size_t i = 1; i < models_.size(); ++i) {
      assert(canAverage(info_, models_[i]->info()) && "models of one window and rate");
      info_.name += kAverageJoin + models_[i]->info().name;
      info_.checkpoint += kAverageJoin + models_[i]->info().checkpoint;
    }
  }
  const PredictorInfo& info() const override { return info_; }

  void predictNodes(const float* observed, int batch, float* future) override {
    const size_t values = size_t(batch) * info_.spec.outputN * info_.spec.nodeCount;
    models_.front()->predictNodes(observed, batch, future);
    std::vector<float> other(values);
    for (size_t i = 1; i < models_.size(); ++i) {
      models_[i]->predictNodes(observed, batch, other.data());
      for (size_t k = 0; k < values; ++k) future[k] += other[k];
    }
    const float share = 1.0f / float(models_.size());
    for (size_t k = 0; k < values; ++k) future[k] *= share;
  }

 private:
  std::vector<std::shared_ptr<Predictor>> models_;
  PredictorInfo info_;
};

}  // namespace

std::vector<std::string> averagedParts(const std::string& name) {
  std::vector<std::string> parts;
  const std::string join = kAverageJoin;
  size_t from = 0;
  for (size_t at; (at = name.find(join, from)) != std::string::npos; from = at + join.size())
    parts.push_back(name.substr(from, at - from));
  parts.push_back(name.substr(from));
  return parts;
}

std::string shortAverageName(const std::string& name) {
  const std::vector<std::string> parts = averagedParts(name);
  if (parts.size() == 1) return name;
  const std::string blended = " (blended)";
  const std::string& last = parts.back();
  const bool isBlended = last.size() > blended.size() &&
                         last.compare(last.size() - blended.size(), blended.size(), blended) == 0;
  return parts.front() + " + " + std::to_string(parts.size() - 1) + " more" +
         (isBlended ? blended : "");
}

bool canAverage(const PredictorInfo& a, const PredictorInfo& b) {
  return a.jointSet.name == b.jointSet.name && a.spec.inputN == b.spec.inputN &&
         a.spec.outputN == b.spec.outputN && a.spec.nodeCount == b.spec.nodeCount &&
         a.fps == b.fps && a.frameStep == b.frameStep;
}

std::unique_ptr<Predictor> makeAveraged(std::vector<std::shared_ptr<Predictor>> models) {
  return std::make_unique<AveragedPredictor>(std::move(models));
}

}  // namespace mocast::model
