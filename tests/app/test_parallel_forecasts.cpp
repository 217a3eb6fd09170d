// The viewer's parallel forecasts: the committed H3.6M LearnTraj and Dense-GCN checkpoints and
// zero-velocity on a real S5 clip, computed by two threads with one core each (as the viewer does
// on two cores), score every window as one thread computing the tracks in turn does.
#include <cmath>
#include <cstdlib>
#include <mutex>
#include <set>
#include <thread>

#include <gtest/gtest.h>

#include "session/model_plugin.h"
#include "session/predictors.h"
#include "session/session.h"
#include "test_support.h"

namespace mocast::testing {
namespace {

void openWithModels(app::Session& s) {
  useBuiltModelPlugin();
  ASSERT_TRUE(s.openClip(sharedData() + "/h36m/S5/greeting_1.txt").ok());
  const std::string dir = envOr("MOCAST_HOME", sourceDir()) + "/assets/checkpoints/";
  for (const char* name : {"ltd-h36m-3d-10-10", "dense-h36m-3d-10-10"}) {
    auto model = app::openPredictor(dir + name, model::Dataset::H36m);
    ASSERT_TRUE(model.ok()) << model.error().format();
    ASSERT_TRUE(s.addTrack(std::move(*model), dir + name).ok());
  }
  auto zero =
      app::openPredictor(app::kZeroVelocity, model::Dataset::H36m, s.tracks()[0].predictor.get());
  ASSERT_TRUE(zero.ok());
  ASSERT_TRUE(s.addTrack(std::move(*zero), app::kZeroVelocity).ok());
}

TEST(ParallelForecasts, TwoOneCoreWorkersScoreWhatOneThreadScores) {
  app::Session inTurn, parallel;
  openWithModels(inTurn);
  openWithModels(parallel);
  if (HasFatalFailure()) return;
  inTurn.computeAll();

  model::ModelApi* api = app::loadedModelApi();
  ASSERT_NE(api, nullptr);
  std::mutex mutex;
  std::set<std::thread::id> workerThreads;
  app::ForecastWorkers workers;
  workers.count = 2;
  workers.onStart = [&] {
    api->useThreadsOnThisThread(1);
    std::lock_guard<std::mutex> lock(mutex);
    workerThreads.insert(std::this_thread::get_id());
  };
  int lastDone = 0, lastTotal = 0;
  parallel.computeAll(
      nullptr, [&](int done, int total) { lastDone = done, lastTotal = total; }, workers);

  EXPECT_EQ(workerThreads.size(), 2u);
  EXPECT_EQ(workerThreads.count(std::this_thread::get_id()), 0u);
  EXPECT_EQ(lastTotal, 3 * (parallel.lastStart() + 1));
  EXPECT_EQ(lastDone, lastTotal);
  for (size_t t = 0; t < 3; ++t) {
    std::vector<float> a = inTurn.rollingError(t), b = parallel.rollingError(t);
    ASSERT_EQ(a.size(), b.size());
    double worst = 0;
    for (size_t s = 0; s < a.size(); ++s) {
      ASSERT_TRUE(std::isfinite(b[s])) << "track " << t << " start " << s << " not computed";
      worst = std::max(worst, double(std::fabs(a[s] - b[s])));
    }
    // One core or two: the same products, summed in blocks that may differ (mm).
    EXPECT_LT(worst, 1e-3) << inTurn.tracks()[t].name;
  }
}

}  // namespace
}  // namespace mocast::testing
