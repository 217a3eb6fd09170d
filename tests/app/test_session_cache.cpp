// The session's forecast cache on a real H3.6M clip with zero-velocity (no plugin needed): after
// computeAll every window start has its rolling error, only the windows nearest the current
// start stay cached, and an evicted window comes back, on demand, equal to what was scored.
#include <cmath>

#include <gtest/gtest.h>

#include "session/predictors.h"
#include "session/session.h"
#include "test_support.h"

namespace mocast::testing {
namespace {

int cachedCount(const app::Session& s) {
  int n = 0;
  for (int start = 0; start <= s.lastStart(); ++start) n += s.cachedForecast(0, start) != nullptr;
  return n;
}

TEST(SessionCache, KeepsEveryRollingErrorButOnlyTheNearestForecasts) {
  app::Session s;
  ASSERT_TRUE(s.openClip(sharedData() + "/h36m/S5/walking_1.txt").ok());
  auto zero = app::openPredictor(app::kZeroVelocity, app::datasetHint(s.clip().format));
  ASSERT_TRUE(zero.ok());
  ASSERT_TRUE(s.addTrack(std::move(*zero), app::kZeroVelocity).ok());
  ASSERT_GT(s.lastStart() + 1, app::Session::kResidentForecasts) << "the clip is too short";
  s.setWindowStart(s.lastStart() / 2);
  s.computeAll();

  std::vector<float> rolling = s.rollingError(0);
  ASSERT_EQ(int(rolling.size()), s.lastStart() + 1);
  for (float e : rolling) ASSERT_TRUE(std::isfinite(e));
  EXPECT_LE(cachedCount(s), app::Session::kResidentForecasts + 1);
  EXPECT_NE(s.cachedForecast(0, s.windowStart()), nullptr);
  EXPECT_EQ(s.cachedForecast(0, 0), nullptr) << "the far end should have been evicted";

  // Recomputed on demand, it scores what computeAll scored; the walk's later frames move, so the
  // zero-velocity error is not zero.
  auto far = s.forecast(0, 0);
  ASSERT_NE(far, nullptr);
  double sum = 0;
  for (float e : far->mpjpe) sum += e;
  EXPECT_NEAR(sum / far->mpjpe.size(), rolling[0], 1e-4);
  EXPECT_GT(rolling[0], 1.0f);
  EXPECT_LE(cachedCount(s), app::Session::kResidentForecasts + app::Session::kOnDemandBatch + 1);
}

}  // namespace
}  // namespace mocast::testing
