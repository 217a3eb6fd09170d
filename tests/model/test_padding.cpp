// How a GCN extends its observed frames before the DCT (ObservedPadding, docs/models.md §3.2), on
// windows of a real CMU clip, against the extension written out frame by frame here: the last
// frame repeated (LearnTrajDep), the last observed step carried on (constant velocity), or carried
// on halving at every frame (damped velocity: summed step by step here).
#include <gtest/gtest.h>
#include <torch/torch.h>

#include "model/dataset.h"
#include "model/gcn_predictor.h"
#include "motion/joint_set.h"
#include "test_support.h"

namespace mocast::model {
namespace {

TEST(ObservedPadding, ExtendsRealWindowsByTheLastFrameOrTheLastStepOrItsHalvings) {
  auto seq = loadDatasetSequence(testing::sharedData() + "/cmu/test/basketball/basketball_1.txt");
  ASSERT_TRUE(seq.ok()) << seq.error().format();
  const motion::JointSet& set = motion::cmu25();
  const int inN = 10, outN = 25, nodes = set.nodeCount();
  const int firsts[] = {40, 200};
  std::vector<float> values;
  for (int first : firsts)
    for (int f = first; f < first + inN; ++f)
      for (int j : set.used)
        for (int a = 0; a < 3; ++a) values.push_back(float(seq->at(f, j)[a]));
  auto observed = torch::from_blob(values.data(), {2, inN, nodes}, torch::kFloat32);
  auto held = padObserved(observed, outN, ObservedPadding::LastFrame);
  auto carried = padObserved(observed, outN, ObservedPadding::ConstantVelocity);
  auto damped = padObserved(observed, outN, ObservedPadding::DampedVelocity);
  ASSERT_EQ(held.sizes(), (std::vector<int64_t>{2, inN + outN, nodes}));
  ASSERT_EQ(carried.sizes(), held.sizes());
  ASSERT_EQ(damped.sizes(), held.sizes());
  double moved = 0.0, dampedFurthest = 0.0;
  for (int b = 0; b < 2; ++b)
    for (int t = 0; t < inN + outN; ++t)
      for (int n = 0; n < nodes; ++n) {
        auto at = [&](int frame) { return values[size_t((b * inN + frame) * nodes + n)]; };
        const float last = at(inN - 1), step = at(inN - 1) - at(inN - 2);
        const float hold = t < inN ? at(t) : last;
        const float carry = t < inN ? at(t) : last + float(t - inN + 1) * step;
        float damp = t < inN ? at(t) : last, share = 1.0f;
        for (int k = inN; k <= t; ++k, share *= 0.5f) damp += share * step;
        ASSERT_FLOAT_EQ(held[b][t][n].item<float>(), hold) << b << " " << t << " " << n;
        ASSERT_NEAR(carried[b][t][n].item<float>(), carry, 1e-3) << b << " " << t << " " << n;
        ASSERT_NEAR(damped[b][t][n].item<float>(), damp, 1e-3) << b << " " << t << " " << n;
        moved = std::max(moved, double(std::abs(carry - hold)));
        dampedFurthest = std::max(dampedFurthest, double(std::abs(damp - last)));
        if (t >= inN) EXPECT_LE(std::abs(damp - last), 2.0f * std::abs(step) + 1e-3f);
      }
  EXPECT_GT(moved, 10.0);          // the clip moves: the two extensions differ by centimetres
  EXPECT_GT(dampedFurthest, 1.0);  // and the damped one leaves the last frame
}

}  // namespace
}  // namespace mocast::model
