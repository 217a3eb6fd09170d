// A model's forecast blended with the two baselines: each future frame is a weighted sum of the
// model's, constant velocity's and zero velocity's frame, with weights that sum to one and that
// were fit on the clip's own past (session/blend_fit.h). On slow gestures a model trained on
// walking overshoots where carrying the last velocity on, or standing still, is closer; the blend
// keeps what each does best (docs/viewer.md §3.8).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "model/predictor.h"

namespace mocast::model {

// Per output frame of the model: its weight and constant velocity's; zero velocity gets the rest.
struct BlendWeights {
  std::vector<float> model, constantVelocity;

  float meanModel() const;
  float meanConstantVelocity() const;
  float meanZeroVelocity() const { return 1.0f - meanModel() - meanConstantVelocity(); }
  // "on average 64% the model, 30% constant velocity, 6% zero velocity"
  std::string describe() const;
};

// `model` with its forecasts blended by `weights` (one pair per output frame). Its info is the
// model's, named "NAME (blended)", with `blend` set to weights.describe().
std::unique_ptr<Predictor> makeBlended(std::shared_ptr<Predictor> model, BlendWeights weights);

}  // namespace mocast::model
