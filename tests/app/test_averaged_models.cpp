// The picker's average of two models (model/averaged_predictor.h), opened as "A + B" through
// session/predictors.h: on a real S5 clip the average of the committed H3.6M LearnTraj and
// Dense-GCN is, value for value, the mean of the two checkpoints' own forecasts, and its error
// is no larger than the mean of theirs (the triangle inequality, per joint and frame). A pair of
// another window is refused with a hint.
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "model/averaged_predictor.h"
#include "session/predictors.h"
#include "session/session.h"
#include "test_support.h"

namespace mocast::testing {
namespace {

std::string checkpoint(const std::string& name) {
  return envOr("MOCAST_HOME", sourceDir()) + "/assets/checkpoints/" + name;
}

std::unique_ptr<model::Predictor> open(const std::string& name) {
  auto p = app::openPredictor(name, model::Dataset::H36m);
  EXPECT_TRUE(p.ok()) << p.error().format();
  return p.ok() ? std::move(*p) : nullptr;
}

// Mean joint error of one window's forecast against the clip, over every joint and frame.
double meanError(const app::Forecast& f, const motion::Positions& truth) {
  double sum = 0.0;
  int n = 0;
  for (int d = 0; d < f.predicted.frames; ++d)
    for (int j = 0; j < truth.joints; ++j, ++n) {
      const float* p = f.predicted.at(d, j);
      const float* t = truth.at(f.predicted.frameIndex[size_t(d)], j);
      sum += std::hypot(p[0] - t[0], p[1] - t[1], p[2] - t[2]);
    }
  return sum / n;
}

TEST(AveragedModels, ThePairForecastsTheMeanOfItsTwoCheckpoints) {
  useBuiltModelPlugin();
  const std::string ltd = checkpoint("ltd-h36m-3d-10-10"),
                    dense = checkpoint("dense-h36m-3d-10-10");
  app::Session s;
  ASSERT_TRUE(s.openClip(sharedData() + "/h36m/S5/walking_1.txt").ok());
  ASSERT_TRUE(s.addTrack(open(ltd), ltd).ok());
  ASSERT_TRUE(s.addTrack(open(dense), dense).ok());
  const std::string pair = ltd + model::kAverageJoin + dense;
  std::unique_ptr<model::Predictor> averaged = open(pair);
  ASSERT_NE(averaged, nullptr);
  EXPECT_EQ(averaged->info().name, "ltd-h36m-3d-10-10 + dense-h36m-3d-10-10");
  ASSERT_TRUE(s.addTrack(std::move(averaged), pair).ok());
  for (int start : {0, 57, 200}) {
    SCOPED_TRACE("window at " + std::to_string(start));
    auto a = s.forecast(0, start), b = s.forecast(1, start), mean = s.forecast(2, start);
    ASSERT_TRUE(a && b && mean);
    double largestGap = 0.0;
    for (int d = 0; d < mean->predicted.frames; ++d)
      for (int j = 0; j < s.truth().joints; ++j)
        for (int k = 0; k < 3; ++k)
          largestGap = std::max(
              largestGap, std::fabs(double(mean->predicted.at(d, j)[k]) -
                                    0.5 * (a->predicted.at(d, j)[k] + b->predicted.at(d, j)[k])));
    EXPECT_LT(largestGap, 1e-3);  // mm, float sums in another order
    EXPECT_GT(meanError(*a, s.truth()) + meanError(*b, s.truth()), 0.1);  // they do differ
    EXPECT_LE(meanError(*mean, s.truth()),
              0.5 * (meanError(*a, s.truth()) + meanError(*b, s.truth())) + 1e-3);
  }
}

// The legend's short form keeps the lead's name, counts the others and keeps " (blended)".
TEST(AveragedModels, TheLegendNamesTheLeadAndCountsTheOthers) {
  EXPECT_EQ(model::shortAverageName("a-3d-10-10 + b-3d-10-10 + c-3d-10-10 (blended)"),
            "a-3d-10-10 + 2 more (blended)");
  EXPECT_EQ(model::shortAverageName("a + b"), "a + 1 more");
  EXPECT_EQ(model::shortAverageName("ltd-h36m-3d-10-10 (blended)"), "ltd-h36m-3d-10-10 (blended)");
}

TEST(AveragedModels, RefusesAPairOfAnotherWindow) {
  useBuiltModelPlugin();
  auto p = app::openPredictor(
      checkpoint("ltd-h36m-3d-10-10") + model::kAverageJoin + checkpoint("ltd-cmu-3d-10-25"),
      model::Dataset::H36m);
  ASSERT_FALSE(p.ok());
  EXPECT_NE(p.error().what.find("cannot be averaged"), std::string::npos) << p.error().what;
  EXPECT_FALSE(p.error().hint.empty());
}

}  // namespace
}  // namespace mocast::testing
