// WeightAverage (src/model/weight_average.h) on a small LearnTraj net: after two steps with the
// live weights set to 1 and then to 3, the average is the warm-up formula worked out by hand
// from the starting weights; swap() exchanges it with the live weights and back, BatchNorm's
// running statistics included.
#include <gtest/gtest.h>

#include "model/gcn_modules.h"
#include "model/model_spec.h"
#include "model/weight_average.h"

namespace mocast::model {
namespace {

std::vector<torch::Tensor> floatingTensors(GcnNet& net) {
  std::vector<torch::Tensor> all;
  for (const auto& p : net.parameters()) all.push_back(p.detach());
  for (const auto& b : net.buffers())
    if (b.is_floating_point()) all.push_back(b);
  return all;
}

void fillAll(GcnNet& net, double value) {
  torch::NoGradGuard guard;
  for (auto& t : floatingTensors(net)) t.fill_(value);
}

TEST(WeightAverage, FollowsTheWarmUpFormulaAndSwapsBothWays) {
  ModelSpec spec;
  ASSERT_TRUE(applyPreset("h36m-3d-10-10", spec));
  spec.hidden = 16;
  spec.numStage = 1;
  auto net = makeNet(spec);
  std::vector<torch::Tensor> start;
  for (const auto& t : floatingTensors(*net)) start.push_back(t.clone());
  ASSERT_GT(start.size(), 5u);

  WeightAverage average(*net, 0.2);
  fillAll(*net, 1.0);
  average.update();  // step 1: decay min(0.2, 2/11)
  fillAll(*net, 3.0);
  average.update();  // step 2: decay min(0.2, 3/12) = 0.2
  EXPECT_EQ(average.steps(), 2);
  const double d1 = 2.0 / 11.0, d2 = 0.2;

  average.swap();
  auto swapped = floatingTensors(*net);
  for (size_t i = 0; i < start.size(); ++i) {
    torch::Tensor expected = d2 * (d1 * start[i] + (1 - d1) * 1.0) + (1 - d2) * 3.0;
    EXPECT_LT((swapped[i] - expected).abs().max().item<double>(), 1e-5) << "tensor " << i;
  }
  average.swap();
  for (const auto& t : floatingTensors(*net)) EXPECT_EQ(t.min().item<double>(), 3.0);
  for (const auto& t : floatingTensors(*net)) EXPECT_EQ(t.max().item<double>(), 3.0);
}

}  // namespace
}  // namespace mocast::model
