// The clip benchmark (eval --clips) on a real H3.6M clip with the two baselines, against errors
// computed here from the clip's forward kinematics alone: at window start p the zero-velocity
// forecast of frame p + k is frame p - 1, the constant-velocity one frame p - 1 plus (k + 1)
// steps of (p - 1) - (p - 2), on the used joints; twins copy their joint and the constant joints
// are the truth, and MPJPE averages over all 32 joints (docs/models.md §6.1).
#include <cmath>

#include <gtest/gtest.h>
#include <glm/glm.hpp>

#include "motion/fk.h"
#include "motion/joint_set.h"
#include "motion/load.h"
#include "session/clip_benchmark.h"
#include "test_support.h"

namespace mocast::testing {
namespace {

double windowError(const motion::Positions& truth, const motion::JointSet& set, int p, int k,
                   double velocityWeight) {
  std::vector<glm::dvec3> predicted(size_t(truth.joints));
  for (int j = 0; j < truth.joints; ++j) {
    const float* now = truth.at(p + k, j);
    predicted[size_t(j)] = glm::dvec3(now[0], now[1], now[2]);
  }
  auto at = [&](int frame, int j) {
    const float* q = truth.at(frame, j);
    return glm::dvec3(q[0], q[1], q[2]);
  };
  for (int j : set.used)
    predicted[size_t(j)] = at(p - 1, j) + velocityWeight * (k + 1) * (at(p - 1, j) - at(p - 2, j));
  for (auto [twin, of] : set.twins) predicted[size_t(twin)] = predicted[size_t(of)];
  double sum = 0.0;
  for (int j = 0; j < truth.joints; ++j) sum += glm::length(predicted[size_t(j)] - at(p + k, j));
  return sum / truth.joints;
}

TEST(ClipBenchmark, BaselinesOnADatasetClipMatchTheirErrorsFromForwardKinematics) {
  const std::string path = sharedData() + "/h36m/S5/walking_1.txt";
  auto score = app::scoreClip(path, std::vector<std::string>{});
  ASSERT_TRUE(score.ok()) << score.error().format();
  ASSERT_EQ(score->models.size(), 2u);
  EXPECT_GE(score->windows, 20);
  EXPECT_EQ(score->horizonFrames, 10);  // 10 frames at 25 Hz: 400 ms
  EXPECT_DOUBLE_EQ(score->horizonMs, 400.0);

  auto clip = motion::loadClip(path);
  ASSERT_TRUE(clip.ok());
  motion::FkOptions fk;
  fk.zeroRoot = fk.datasetRate = true;
  const motion::Positions truth = motion::forwardKinematics(*clip, fk);
  const motion::JointSet& set = motion::h36m22();
  double expected[2] = {0.0, 0.0};
  int count = 0;
  for (int w = 0; w < score->windows; ++w) {
    const int p = 10 + w * score->step;  // the first prediction start follows 10 observed frames
    for (int k = 0; k < score->horizonFrames; ++k, ++count)
      for (int b = 0; b < 2; ++b) expected[b] += windowError(truth, set, p, k, b);
  }
  for (int b = 0; b < 2; ++b) {
    const app::ClipModelScore& m = score->models[size_t(b)];
    EXPECT_EQ(m.model, b == 0 ? "zero-velocity" : "constant-velocity");
    EXPECT_NEAR(m.meanMm, expected[b] / count, 1e-3) << m.model;
  }
  // Each row carries the baselines of its joint set.
  EXPECT_DOUBLE_EQ(score->models[1].zeroVelocityMm, score->models[0].meanMm);
  EXPECT_DOUBLE_EQ(score->models[0].constantVelocityMm, score->models[1].meanMm);
}

}  // namespace
}  // namespace mocast::testing
