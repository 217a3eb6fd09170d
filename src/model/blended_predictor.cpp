// The model blended with the baselines (see blended_predictor.h). The baselines are the built-in
// predictors, made with the model's window and joint set, so the blend is exactly the sum of the
// three tracks a session shows for them.
#include "model/blended_predictor.h"

#include <cassert>
#include <cmath>
#include <cstdio>
#include <numeric>

namespace mocast::model {

namespace {

float mean(const std::vector<float>& v) {
  return v.empty() ? 0.0f : std::accumulate(v.begin(), v.end(), 0.0f) / float(v.size());
}

class BlendedPredictor final : public Predictor {
 public:
  BlendedPredictor(std::shared_ptr<Predictor> model, BlendWeights weights)
      : model_(std::move(model)), weights_(std::move(weights)), info_(model_->info()) {
    const PredictorInfo& i = model_->info();
    assert(int(weights_.model.size()) == i.spec.outputN &&
           int(weights_.constantVelocity.size()) == i.spec.outputN && "a weight per output frame");
    zero_ = makeZeroVelocity(i.jointSet, i.spec.inputN, i.spec.outputN, i.fps, i.frameStep);
    constant_ = makeConstantVelocity(i.jointSet, i.spec.inputN, i.spec.outputN, i.fps, i.frameStep);
    info_.name += " (blended)";  // beside the same model alone, the two tracks must differ
    info_.blend = weights_.describe();
  }
  const PredictorInfo& info() const override { return info_; }

  void predictNodes(const float* observed, int batch, float* future) override {
    const int n = info_.spec.nodeCount, outN = info_.spec.outputN;
    const size_t values = size_t(batch) * outN * n;
    std::vector<float> zero(values), constant(values);
    model_->predictNodes(observed, batch, future);
    zero_->predictNodes(observed, batch, zero.data());
    constant_->predictNodes(observed, batch, constant.data());
    for (int b = 0; b < batch; ++b)
      for (int t = 0; t < outN; ++t) {
        const float a = weights_.model[size_t(t)], c = weights_.constantVelocity[size_t(t)];
        const size_t at = (size_t(b) * outN + t) * n;
        for (size_t k = at; k < at + size_t(n); ++k)
          future[k] = zero[k] + a * (future[k] - zero[k]) + c * (constant[k] - zero[k]);
      }
  }

 private:
  std::shared_ptr<Predictor> model_;
  BlendWeights weights_;
  PredictorInfo info_;
  std::unique_ptr<Predictor> zero_, constant_;
};

}  // namespace

float BlendWeights::meanModel() const {
  return mean(model);
}

float BlendWeights::meanConstantVelocity() const {
  return mean(constantVelocity);
}

std::string BlendWeights::describe() const {
  char text[120];
  std::snprintf(text, sizeof text,
                "on average %.0f%% the model, %.0f%% constant velocity, %.0f%% zero velocity",
                100.0 * meanModel(), 100.0 * meanConstantVelocity(),
                std::fabs(100.0 * meanZeroVelocity()));
  return text;
}

std::unique_ptr<Predictor> makeBlended(std::shared_ptr<Predictor> model, BlendWeights weights) {
  return std::make_unique<BlendedPredictor>(std::move(model), std::move(weights));
}

}  // namespace mocast::model
