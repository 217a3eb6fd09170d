// Models of different input lengths in one session (docs/models.md §12.5): the committed
// LearnTraj (10 observed frames), Dense-GCN (10) and siMLPe (50) checkpoints on a real S5 clip and
// on a BVH clip through its joint map. Every model predicts from the same frame; each GCN's
// forecast equals the one it makes alone in a session at the same prediction start; adding or
// removing the longer-observing model keeps the prediction start where it was.
#include <cstdlib>
#include <string>

#include <gtest/gtest.h>

#include "session/predictors.h"
#include "session/session.h"
#include "test_support.h"

namespace mocast::testing {
namespace {

std::string checkpoint(const std::string& name) {
  return envOr("MOCAST_HOME", sourceDir()) + "/assets/checkpoints/" + name;
}

void add(app::Session& s, const std::string& name) {
  auto model = app::openPredictor(checkpoint(name), app::datasetHint(s.clip().format));
  ASSERT_TRUE(model.ok()) << model.error().format();
  ASSERT_TRUE(s.addTrack(std::move(*model), checkpoint(name)).ok());
}

// The forecast of track `t` of `s` at prediction start `p`.
std::shared_ptr<const app::Forecast> at(app::Session& s, size_t t, int p) {
  s.setPredictionStart(p);
  EXPECT_EQ(s.predictionStart(), p);
  return s.forecast(t, s.windowStart());
}

void expectSameForecasts(const std::string& clip, int predictionStart, int longInput) {
  useBuiltModelPlugin();
  app::Session mixed;
  ASSERT_TRUE(mixed.openClip(clip).ok());
  add(mixed, "ltd-h36m-3d-10-10");
  const int shortInput = mixed.inputN();
  mixed.setPredictionStart(predictionStart);
  add(mixed, "dense-h36m-3d-10-10");
  add(mixed, "simlpe-h36m-3d-50-25");
  EXPECT_EQ(mixed.inputN(), longInput);
  EXPECT_EQ(mixed.predictionStart(), predictionStart) << "adding siMLPe moved the start";
  for (size_t t = 0; t < 3; ++t) {
    SCOPED_TRACE(mixed.tracks()[t].name);
    auto f = at(mixed, t, predictionStart);
    ASSERT_NE(f, nullptr);
    EXPECT_EQ(f->predicted.frameIndex.front(), predictionStart);
  }
  for (size_t t = 0; t < 2; ++t) {
    const std::string name = t == 0 ? "ltd-h36m-3d-10-10" : "dense-h36m-3d-10-10";
    SCOPED_TRACE(name);
    app::Session alone;
    ASSERT_TRUE(alone.openClip(clip).ok());
    add(alone, name);
    EXPECT_EQ(alone.inputN(), shortInput);
    auto mine = at(mixed, t, predictionStart), theirs = at(alone, 0, predictionStart);
    ASSERT_NE(mine, nullptr);
    ASSERT_NE(theirs, nullptr);
    EXPECT_EQ(mine->predicted.frameIndex, theirs->predicted.frameIndex);
    EXPECT_EQ(mine->predicted.xyz, theirs->predicted.xyz);
    EXPECT_EQ(mine->mpjpe, theirs->mpjpe);
  }
  // siMLPe gone, the window shrinks back around the same prediction start.
  mixed.removeTrack(2);
  EXPECT_EQ(mixed.inputN(), shortInput);
  EXPECT_EQ(mixed.predictionStart(), predictionStart);
}

TEST(MixedInputLengths, H36mClipPredictsFromOneFrame) {
  expectSameForecasts(sharedData() + "/h36m/S5/walking_1.txt", 400, 50);
}

// 30 fps BVH: siMLPe's 50 frames at 25 Hz span 49 steps of 1.2 clip frames, so 60 clip frames.
TEST(MixedInputLengths, MappedBvhClipPredictsFromOneFrame) {
  expectSameForecasts(sharedData() + "/bvh/bandai1_walk_normal_001.bvh", 120, 60);
}

}  // namespace
}  // namespace mocast::testing
