// The two baselines against numbers worked out by hand: zero velocity repeats the last observed
// frame; constant velocity carries on the last step (last frame minus the one before).
#include <gtest/gtest.h>

#include "model/predictor.h"
#include "motion/joint_set.h"

namespace mocast::model {
namespace {

TEST(Baselines, ConstantVelocityCarriesTheLastStepOn) {
  const motion::JointSet& set = motion::h36m22();
  const int n = set.nodeCount(), inN = 3, outN = 4;
  auto cv = makeConstantVelocity(set, inN, outN);
  // Two windows. Node k of frame t holds 100 k + 10 t (window 0) and the same with the last
  // step reversed (window 1: frames 0, 1, then back to frame 0's values).
  std::vector<float> observed(size_t(2) * inN * n), future(size_t(2) * outN * n);
  for (int t = 0; t < inN; ++t)
    for (int k = 0; k < n; ++k) {
      observed[size_t(t) * n + size_t(k)] = float(100 * k + 10 * t);
      observed[size_t(inN + t) * n + size_t(k)] = float(100 * k + 10 * (t == 2 ? 0 : t));
    }
  cv->predictNodes(observed.data(), 2, future.data());
  for (int k : {0, 1, 65}) {
    // Window 0: last 100 k + 20, step +10: 30, 40, 50, 60 above 100 k.
    EXPECT_FLOAT_EQ(future[size_t(0) * n + size_t(k)], 100.0f * k + 30);
    EXPECT_FLOAT_EQ(future[size_t(3) * n + size_t(k)], 100.0f * k + 60);
    // Window 1: last 100 k, step -10 (from 100 k + 10): -10, ..., -40.
    EXPECT_FLOAT_EQ(future[size_t(outN + 0) * n + size_t(k)], 100.0f * k - 10);
    EXPECT_FLOAT_EQ(future[size_t(outN + 3) * n + size_t(k)], 100.0f * k - 40);
  }
  EXPECT_EQ(cv->info().name, "constant-velocity");
  EXPECT_TRUE(isBaseline(cv->info().spec.arch));
}

TEST(Baselines, ZeroVelocityRepeatsTheLastFrame) {
  const motion::JointSet& set = motion::cmu25();
  const int n = set.nodeCount();
  auto zv = makeZeroVelocity(set, 2, 3);
  std::vector<float> observed(size_t(2) * n), future(size_t(3) * n);
  for (int k = 0; k < n; ++k) observed[size_t(k)] = 1.0f, observed[size_t(n + k)] = float(k);
  zv->predictNodes(observed.data(), 1, future.data());
  for (int t = 0; t < 3; ++t)
    for (int k = 0; k < n; ++k) EXPECT_EQ(future[size_t(t * n + k)], float(k));
}

}  // namespace
}  // namespace mocast::model
