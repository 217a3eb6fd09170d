// An exponential moving average of a net's weights during training (docs/models.md §4.3): the
// average, not the last step's weights, is what validation, the test table and the checkpoint
// see, so the kept epoch depends less on where the last few noisy steps happened to land.
#pragma once

#include <vector>

#include <torch/torch.h>

namespace mocast::model {

class GcnNet;

class WeightAverage {
 public:
  // `decay` per optimizer step; the first steps use less (timm's warm-up, (1 + n) / (10 + n)),
  // so the random initial weights are forgotten quickly.
  WeightAverage(GcnNet& net, double decay);

  // Folds the net's current parameters and floating-point buffers into the average.
  void update();
  // Exchanges the net's weights with the average (call again to exchange them back).
  void swap();
  // Steps folded in so far: resume restores it with the average itself.
  long long steps() const { return steps_; }
  void setSteps(long long steps) { steps_ = steps; }

 private:
  std::vector<torch::Tensor> live_;     // the net's own tensors, in place
  std::vector<torch::Tensor> average_;  // one per live tensor
  double decay_;
  long long steps_ = 0;
};

// Exchanges the weights for the average while in scope; does nothing without an average.
class AveragedWeightsScope {
 public:
  explicit AveragedWeightsScope(WeightAverage* average) : average_(average) {
    if (average_) average_->swap();
  }
  ~AveragedWeightsScope() {
    if (average_) average_->swap();
  }
  AveragedWeightsScope(const AveragedWeightsScope&) = delete;
  AveragedWeightsScope& operator=(const AveragedWeightsScope&) = delete;

 private:
  WeightAverage* average_;
};

}  // namespace mocast::model
