// The pick's blend with the baselines (model/blended_predictor.h, session/blend_fit.h) on a real S5
// clip with the committed LearnTraj checkpoint: on the windows it was fit on, the blended forecast
// is at least as close to the clip, frame by frame, as the model alone and as either baseline,
// and no point of a fine grid over the weights' triangle does better (a brute-force search on the
// forecasts themselves, independent of the fitter's normal equations).
#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "model/blended_predictor.h"
#include "session/blend_fit.h"
#include "session/predictors.h"
#include "session/session.h"
#include "test_support.h"

namespace mocast::testing {
namespace {

std::string checkpoint(const std::string& name) {
  return envOr("MOCAST_HOME", sourceDir()) + "/assets/checkpoints/" + name;
}

// The tracks of the test session, in this order.
enum Track { kModel, kZero, kConstant, kBlended, kTracks };

// Every window's forecast of one future frame by each track, and the clip there, flattened.
struct FrameValues {
  std::array<std::vector<double>, kTracks> forecast;
  std::vector<double> truth;
};

double squaredError(const std::vector<double>& a, const std::vector<double>& b) {
  double sum = 0.0;
  for (size_t i = 0; i < a.size(); ++i) sum += (a[i] - b[i]) * (a[i] - b[i]);
  return sum;
}

// min over a, c ≥ 0, a + c ≤ 1 (steps of 1/100) of |z + a (m − z) + c (v − z) − truth|².
double gridMinimum(const FrameValues& f) {
  const auto &m = f.forecast[kModel], &z = f.forecast[kZero], &v = f.forecast[kConstant];
  double best = 1e300;
  for (int i = 0; i <= 100; ++i)
    for (int k = 0; i + k <= 100; ++k) {
      const double a = i / 100.0, c = k / 100.0;
      double sum = 0.0;
      for (size_t n = 0; n < z.size(); ++n) {
        const double e = z[n] + a * (m[n] - z[n]) + c * (v[n] - z[n]) - f.truth[n];
        sum += e * e;
      }
      best = std::min(best, sum);
    }
  return best;
}

void expectValidWeights(const model::BlendWeights& w) {
  ASSERT_EQ(w.model.size(), 10u);
  ASSERT_EQ(w.constantVelocity.size(), 10u);
  for (size_t t = 0; t < 10; ++t) {
    EXPECT_GE(w.model[t], 0.0f);
    EXPECT_GE(w.constantVelocity[t], 0.0f);
    EXPECT_LE(w.model[t] + w.constantVelocity[t], 1.0f + 1e-6f);
  }
}

// Appends to `frames` every window of `past` (the clip as past.load reads it, windows ending
// before past.endFrame) as forecast by each track, the blend by `weights` among them.
void collectWindows(const std::string& clip, const std::string& model,
                    const model::BlendWeights& weights, const app::ClipBenchmarkOptions& past,
                    std::vector<FrameValues>& frames) {
  app::Session s;
  ASSERT_TRUE(s.openClip(clip, past.load).ok());
  auto open = [&](const std::string& name, const model::Predictor* like) {
    auto p = app::openPredictor(name, model::Dataset::H36m, like);
    EXPECT_TRUE(p.ok()) << p.error().format();
    return std::move(*p);
  };
  std::unique_ptr<model::Predictor> gcn = open(model, nullptr);
  ASSERT_TRUE(s.addTrack(open(app::kZeroVelocity, gcn.get()), app::kZeroVelocity).ok());
  ASSERT_TRUE(s.addTrack(open(app::kConstantVelocity, gcn.get()), app::kConstantVelocity).ok());
  ASSERT_TRUE(s.addTrack(std::move(gcn), model).ok());
  ASSERT_TRUE(s.addTrack(model::makeBlended(open(model, nullptr), weights), "blended").ok());
  const std::array<size_t, kTracks> trackOf = {2, 0, 1, 3};  // session order: zero, constant, ...
  const int end = past.endFrame >= 0 ? past.endFrame : s.frameCount();
  frames.resize(10);
  for (int p = s.inputN(); p + s.outputN() <= end; ++p)
    for (int k = 0; k < kTracks; ++k) {
      auto f = s.forecast(trackOf[size_t(k)], p - s.inputN());
      ASSERT_TRUE(f);
      ASSERT_EQ(f->predicted.frames, 10);
      for (int d = 0; d < 10; ++d)
        for (int j = 0; j < s.truth().joints; ++j)
          for (int a = 0; a < 3; ++a) {
            frames[size_t(d)].forecast[size_t(k)].push_back(f->predicted.at(d, j)[a]);
            if (k == 0)
              frames[size_t(d)].truth.push_back(
                  s.truth().at(f->predicted.frameIndex[size_t(d)], j)[a]);
          }
    }
}

void expectBlendAtLeastAsClose(const std::vector<FrameValues>& frames) {
  for (int d = 0; d < 10; ++d) {
    SCOPED_TRACE("future frame " + std::to_string(d));
    const FrameValues& f = frames[size_t(d)];
    std::array<double, kTracks> sse;
    for (int k = 0; k < kTracks; ++k) sse[size_t(k)] = squaredError(f.forecast[size_t(k)], f.truth);
    const double tolerance = 1e-5 * sse[kModel];  // float forecasts against a double fit
    EXPECT_LE(sse[kBlended], sse[kModel] + tolerance);
    EXPECT_LE(sse[kBlended], sse[kZero] + tolerance);
    EXPECT_LE(sse[kBlended], sse[kConstant] + tolerance);
    EXPECT_LE(sse[kBlended], gridMinimum(f) + tolerance);
  }
}

TEST(BaselineBlend, OnThePastItWasFitOnTheBlendIsAtLeastAsCloseAsTheModelOrEitherBaseline) {
  useBuiltModelPlugin();
  const std::string clip = sharedData() + "/h36m/S5/walking_1.txt";
  const std::string model = checkpoint("ltd-h36m-3d-10-10");
  app::ClipBenchmarkOptions past;
  past.endFrame = 150;  // 131 windows at 25 Hz: every one is fit on (the fitter takes up to 200)
  auto weights = app::fitBlend(clip, model, past);
  ASSERT_TRUE(weights.ok()) << weights.error().format();
  expectValidWeights(*weights);
  std::vector<FrameValues> frames;
  collectWindows(clip, model, *weights, past, frames);
  expectBlendAtLeastAsClose(frames);
}

// Fit on two pasts (the picker's: the past and the same past played backwards, docs/viewer.md
// §3.10), the blend is the best on their windows pooled, and differs from either past's own.
TEST(BaselineBlend, FitOnThePastAndOnItPlayedBackwardsTheBlendIsBestOnBothTogether) {
  useBuiltModelPlugin();
  const std::string clip = sharedData() + "/h36m/S5/walking_1.txt";
  const std::string model = checkpoint("ltd-h36m-3d-10-10");
  app::ClipBenchmarkOptions past;
  past.endFrame = 150;
  app::ClipBenchmarkOptions backwards = past;
  backwards.load.reversedFirstFrames = 2 * past.endFrame;  // every second row of the file is seen
  backwards.endFrame = -1;
  auto weights = app::fitBlend(clip, model, {past, backwards});
  ASSERT_TRUE(weights.ok()) << weights.error().format();
  expectValidWeights(*weights);
  auto forwardOnly = app::fitBlend(clip, model, past);
  auto backwardOnly = app::fitBlend(clip, model, backwards);
  ASSERT_TRUE(forwardOnly.ok() && backwardOnly.ok());
  EXPECT_NE(weights->model, forwardOnly->model);
  EXPECT_NE(weights->model, backwardOnly->model);
  std::vector<FrameValues> frames;
  collectWindows(clip, model, *weights, past, frames);
  collectWindows(clip, model, *weights, backwards, frames);
  expectBlendAtLeastAsClose(frames);
}

// A baseline is not blended with itself; a clip too short for one window of the past says so.
TEST(BaselineBlend, RefusesABaselineAndAPastWithNoWindow) {
  useBuiltModelPlugin();
  const std::string clip = sharedData() + "/h36m/S5/walking_1.txt";
  app::ClipBenchmarkOptions past;
  auto baseline = app::fitBlend(clip, app::kZeroVelocity, past);
  ASSERT_FALSE(baseline.ok());
  EXPECT_NE(baseline.error().what.find("baseline"), std::string::npos) << baseline.error().what;
  past.endFrame = 15;  // 10 observed + 10 predicted frames do not fit
  auto none = app::fitBlend(clip, checkpoint("ltd-h36m-3d-10-10"), past);
  ASSERT_FALSE(none.ok());
  EXPECT_NE(none.error().what.find("too short"), std::string::npos) << none.error().what;
  EXPECT_NE(none.error().hint.find("--no-blend"), std::string::npos) << none.error().hint;
}

}  // namespace
}  // namespace mocast::testing
