// WeightAverage (see weight_average.h): the average follows the parameters and the batch-norm
// running statistics alike, as timm's ModelEmaV2 does, so the averaged net is self-consistent.
#include "model/weight_average.h"

#include <algorithm>

#include "model/gcn_modules.h"

namespace mocast::model {

WeightAverage::WeightAverage(GcnNet& net, double decay) : decay_(decay) {
  torch::NoGradGuard guard;
  for (const auto& p : net.parameters()) live_.push_back(p);
  for (const auto& b : net.buffers())
    if (b.is_floating_point()) live_.push_back(b);
  for (const auto& t : live_) average_.push_back(t.detach().clone());
}

void WeightAverage::update() {
  torch::NoGradGuard guard;
  ++steps_;
  const double d = std::min(decay_, (1.0 + double(steps_)) / (10.0 + double(steps_)));
  for (size_t i = 0; i < live_.size(); ++i) average_[i].mul_(d).add_(live_[i].detach(), 1.0 - d);
}

void WeightAverage::swap() {
  torch::NoGradGuard guard;
  for (size_t i = 0; i < live_.size(); ++i) {
    torch::Tensor held = live_[i].detach().clone();
    live_[i].detach().copy_(average_[i]);
    average_[i].copy_(held);
  }
}

}  // namespace mocast::model
