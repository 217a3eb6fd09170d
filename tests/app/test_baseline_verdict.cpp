// The viewer's flag for a model that loses to a baseline: on a 25 Hz CMU running clip (a DAZ
// hierarchy, mapped to cmu-25 and resampled 2.4x up) the committed CMU LearnTraj is far behind
// constant velocity over the whole clip, and the verdict says so; the verdict's means are the
// session's rolling errors averaged over the windows all three have.
#include <cmath>

#include <gtest/gtest.h>

#include "session/baseline_verdict.h"
#include "session/predictors.h"
#include "session/session.h"
#include "test_support.h"

namespace mocast::testing {
namespace {

TEST(BaselineVerdict, FlagsAModelThatLosesToConstantVelocity) {
  useBuiltModelPlugin();
  app::Session s;
  ASSERT_TRUE(s.openClip(sharedData() + "/bvh/cmu_49_04_run_leap_daz165.bvh").ok());
  const std::string ltd =
      envOr("MOCAST_HOME", sourceDir()) + "/assets/checkpoints/ltd-cmu-3d-10-25";
  auto model = app::openPredictor(ltd, model::Dataset::Cmu);
  ASSERT_TRUE(model.ok()) << model.error().format();
  ASSERT_TRUE(s.addTrack(std::move(*model), ltd).ok());
  EXPECT_FALSE(app::baselineVerdict(s, 0)) << "no verdict without the baselines";
  for (const char* name : {app::kZeroVelocity, app::kConstantVelocity}) {
    auto p = app::openPredictor(name, model::Dataset::Cmu, s.tracks()[0].predictor.get());
    ASSERT_TRUE(p.ok()) << p.error().format();
    ASSERT_TRUE(s.addTrack(std::move(*p), name).ok());
  }
  s.computeAll();

  auto v = app::baselineVerdict(s, 0);
  ASSERT_TRUE(v);
  EXPECT_EQ(v->windows, s.lastStart() + 1);
  double sum[3] = {0, 0, 0};
  for (size_t t = 0; t < 3; ++t)
    for (float e : s.rollingError(t)) sum[t] += e;
  EXPECT_NEAR(v->modelMm, sum[0] / v->windows, 1e-6);
  EXPECT_NEAR(v->zeroVelocityMm, sum[1] / v->windows, 1e-6);
  EXPECT_NEAR(v->constantVelocityMm, sum[2] / v->windows, 1e-6);
  EXPECT_TRUE(v->losesToConstantVelocity());
  EXPECT_LT(v->constantVelocityMm, 0.75 * v->modelMm);
  EXPECT_NE(v->warning().find("no better than constant velocity"), std::string::npos)
      << v->warning();

  // A baseline judged as a model ties with itself, and a tie is no win.
  auto self = app::baselineVerdict(s, 1);
  ASSERT_TRUE(self);
  EXPECT_TRUE(self->losesToZeroVelocity());
}

}  // namespace
}  // namespace mocast::testing
