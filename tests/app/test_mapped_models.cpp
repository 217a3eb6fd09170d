// A mapped cgspeed CMU BVH clip with the CMU checkpoints in $MOCAST_HOME/assets/checkpoints, loaded
// through the model plugin into a Session as the viewer does: over 50 windows spread over the clip
// each model's mean error beats zero-velocity's on the same windows. The committed checkpoints
// must be there: a missing one fails ($MOCAST_TEST_CHECKPOINTS overrides the folder); the joint
// maps come from the source tree.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <mutex>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "model/averaged_predictor.h"
#include "session/clip_benchmark.h"
#include "session/model_picker.h"
#include "session/predictors.h"
#include "session/session.h"
#include "test_support.h"

namespace mocast::testing {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> cmuCheckpoints() {
  std::vector<std::string> out;
  // ctest sets MOCAST_HOME to this tree; MOCAST_TEST_CHECKPOINTS points elsewhere (another tree's).
  fs::path dir =
      envOr("MOCAST_TEST_CHECKPOINTS", envOr("MOCAST_HOME", sourceDir()) + "/assets/checkpoints");
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    std::ifstream meta(e.path() / "meta.json");
    nlohmann::json j = nlohmann::json::parse(meta, nullptr, false);
    if (!j.is_discarded() && j.value("joint_set", "") == "cmu-25") out.push_back(e.path().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

// Mean error over the windows at the model steps LTD reports (2, 4, 8, 10, 14, 25: the "80 ...
// 1000 ms" of the CMU tables), for the note beside the exp-map test-set numbers.
std::string stepErrors(app::Session& s, size_t track, const std::vector<int>& starts) {
  std::string out;
  double r = s.mapped()->clipFps() / s.mapped()->modelFps();
  for (int k : {2, 4, 8, 10, 14, 25}) {
    int d = int(std::lround(k * r)) - 1;
    if (d >= s.outputN()) break;
    double sum = 0.0;
    for (int start : starts) sum += s.forecast(track, start)->mpjpe[size_t(d)] / starts.size();
    char buf[48];
    std::snprintf(buf, sizeof buf, "%sstep %d: %.1f", out.empty() ? "" : ", ", k, sum);
    out += buf;
  }
  return out;
}

// Mean over the windows of each window's mean MPJPE over its horizon.
double meanError(app::Session& s, size_t track, const std::vector<int>& starts) {
  double sum = 0.0;
  for (int start : starts) {
    auto f = s.forecast(track, start);
    EXPECT_TRUE(f);
    double w = 0.0;
    for (float e : f->mpjpe) w += e / f->mpjpe.size();
    sum += w / starts.size();
  }
  return sum;
}

TEST(MappedModels, CmuCheckpointsBeatZeroVelocityOnACgspeedBvhClip) {
  std::vector<std::string> checkpoints = cmuCheckpoints();
  ASSERT_GE(checkpoints.size(), 2u)
      << "expected the committed LearnTraj and Dense-GCN cmu-25 checkpoints (and any other) under "
         "$MOCAST_HOME/assets/checkpoints (MOCAST_HOME="
      << envOr("MOCAST_HOME", sourceDir()) << ")";
  useBuiltModelPlugin();
  // The maps of this tree, whatever MOCAST_HOME holds the checkpoints.
  setenv("MOCAST_JOINTMAPS", (sourceDir() + "/configs/jointmaps").c_str(), 0);
  const std::string clip = sharedData() + "/bvh/cmu_01_01_playground_forward_jumps.bvh";
  for (const std::string& checkpoint : checkpoints) {
    app::Session s;
    ASSERT_TRUE(s.openClip(clip).ok());
    auto model = app::openPredictor(checkpoint, model::Dataset::Cmu);
    ASSERT_TRUE(model.ok()) << model.error().format();
    auto zero = app::openPredictor(app::kZeroVelocity, model::Dataset::Cmu, model->get());
    ASSERT_TRUE(zero.ok());
    std::string name = (*model)->info().name;
    ASSERT_TRUE(s.addTrack(std::move(*model), checkpoint).ok());
    ASSERT_TRUE(s.addTrack(std::move(*zero), app::kZeroVelocity).ok());
    ASSERT_TRUE(s.mapped());
    EXPECT_EQ(s.mapped()->binding().map.name, "cgspeed-cmu-25");
    std::vector<int> starts;
    for (int k = 0; k < 50; ++k) starts.push_back(k * s.lastStart() / 49);
    double ours = meanError(s, 0, starts), still = meanError(s, 1, starts);
    std::printf(
        "%s on %s through %s at %g Hz: %.1f mm, zero-velocity %.1f mm (50 windows, %d clip frames "
        "shown)\n",
        name.c_str(), fs::path(clip).filename().c_str(), s.mapped()->binding().map.name.c_str(),
        s.mapped()->modelFps(), ours, still, s.outputN());
    std::printf("  %s per model step (mm): %s\n  zero-velocity: %s\n", name.c_str(),
                stepErrors(s, 0, starts).c_str(), stepErrors(s, 1, starts).c_str());
    RecordProperty(name + "_mm", std::to_string(ours));
    RecordProperty("zero_velocity_mm", std::to_string(still));
    EXPECT_LT(ours, still) << name;
  }
}

}  // namespace
}  // namespace mocast::testing

namespace mocast::testing {
namespace {

std::vector<std::string> committed() {
  fs::path dir =
      envOr("MOCAST_TEST_CHECKPOINTS", envOr("MOCAST_HOME", sourceDir()) + "/assets/checkpoints");
  std::vector<std::string> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (fs::exists(e.path() / "meta.json")) out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  return out;
}

// The picker on a 25 Hz, two 30 Hz and a 120 Hz clip: the model it picks is the one whose error on
// the clip's past, over its own horizon, is furthest below the better baseline's over the same
// horizon (each candidate scored separately here), the reason says so (and says when even that
// model loses to a baseline there), and a clip with too little past falls back to the model whose
// training rate is nearest the clip's. The pick may average that model with the next best.
TEST(ModelPicker, PicksTheModelThatForecastTheClipsPastBest) {
  for (const char* name : {"cmu_02_03_run_jog_daz165.bvh", "bandai1_walk_normal_001.bvh",
                           "cmu_131_01_mj_style_start_walk_stop.bvh",
                           "bandai-dataset-1/dataset-1_guide_sad_001.bvh"}) {
    SCOPED_TRACE(name);
    const std::string clip = sharedData() + "/bvh/" + name;
    const int before = 150;
    auto choice = app::pickModel(clip, committed(), before);
    ASSERT_TRUE(choice.ok()) << choice.error().format();
    app::ClipBenchmarkOptions past;
    past.endFrame = before;
    past.minWindows = 10;
    // Each candidate alone: over its own horizon, beside the baselines over the same horizon.
    std::string best;
    double bestRatio = 1e30, bestMm = 0.0, bestBaseline = 0.0;
    for (const std::string& candidate : committed()) {
      auto score = app::scoreClip(clip, {candidate}, past);
      ASSERT_TRUE(score.ok()) << score.error().format();
      const app::ClipModelScore& m = score->models.front();
      if (!m.skipped.empty()) continue;
      ASSERT_TRUE(score->models.size() >= 3 && score->models[1].baseline);
      double baseline = 1e30;
      for (const app::ClipModelScore& b : score->models)
        if (b.baseline) baseline = std::min(baseline, b.meanMm);
      if (m.meanMm / baseline < bestRatio)
        best = candidate, bestRatio = m.meanMm / baseline, bestMm = m.meanMm,
        bestBaseline = baseline;
    }
    ASSERT_FALSE(best.empty());
    // The pick leads with that model; where it averages it with runners-up (docs/viewer.md §3.9),
    // the average did better than it alone on the same past, and the reason says so.
    const std::vector<std::string> members = model::averagedParts(choice->checkpoint);
    EXPECT_EQ(members.front(), best);
    EXPECT_LE(members.size(), 3u);
    if (members.size() > 1) {
      auto together = app::scoreClip(clip, {choice->checkpoint}, past);
      ASSERT_TRUE(together.ok()) << together.error().format();
      EXPECT_LT(together->models.front().meanMm, bestMm);  // same windows, same horizon
      EXPECT_NE(choice->why.find("averaged with"), std::string::npos) << choice->why;
    }
    EXPECT_NE(choice->why.find("before frame 150"), std::string::npos) << choice->why;
    char mm[32];
    std::snprintf(mm, sizeof mm, "forecast %.1f mm", bestMm);
    EXPECT_NE(choice->why.find(mm), std::string::npos) << choice->why;
    // A pick that loses to a baseline on the past says so (the slow Bandai guide clip does).
    EXPECT_EQ(choice->why.find("trust its forecasts less") != std::string::npos,
              bestMm >= bestBaseline)
        << choice->why;
  }
  // 12 frames of past at 30 Hz are too few windows: by rate, 25 Hz (H3.6M) is nearest 30 Hz.
  auto early = app::pickModel(sharedData() + "/bvh/bandai1_walk_normal_001.bvh", committed(), 12);
  ASSERT_TRUE(early.ok()) << early.error().format();
  EXPECT_NE(early->name.find("h36m"), std::string::npos) << early->name;
  EXPECT_NE(early->why.find("nearest"), std::string::npos) << early->why;
}

// siMLPe observes 50 frames at 25 Hz (2 s): on 150 frames of a 120 Hz clip (1.25 s) it cannot be
// scored, so it is left out with the reason while the 10-frame models are scored.
TEST(ClipBenchmark, LeavesOutAModelThatObservesMoreThanTheClipHolds) {
  app::ClipBenchmarkOptions past;
  past.endFrame = 150;
  past.minWindows = 10;
  auto score = app::scoreClip(sharedData() + "/bvh/cmu_131_01_mj_style_start_walk_stop.bvh",
                              committed(), past);
  ASSERT_TRUE(score.ok()) << score.error().format();
  int skipped = 0, scored = 0;
  for (const app::ClipModelScore& m : score->models) {
    const bool simlpe = m.source.find("simlpe") != std::string::npos;
    if (!m.baseline) EXPECT_EQ(simlpe, !m.skipped.empty()) << m.source << ": " << m.skipped;
    if (simlpe) {
      EXPECT_TRUE(std::isnan(m.meanMm));
      EXPECT_NE(m.skipped.find("frames of the clip"), std::string::npos) << m.skipped;
    }
    (m.skipped.empty() ? scored : skipped) += 1;
    if (m.skipped.empty()) EXPECT_TRUE(std::isfinite(m.meanMm)) << m.source;
  }
  EXPECT_GE(skipped, 1);  // siMLPe and the baselines beside it
  EXPECT_GE(scored, 6);   // four GCNs and their baselines
}

// A checkpoint whose meta.json says it trained on a clip of a BVH collection is not scored on
// that clip (its error there would flatter it), and is scored as before on the collection's
// other clips.
TEST(ClipBenchmark, LeavesOutAModelOnTheClipsItWasTrainedOn) {
  const std::string original =
      envOr("MOCAST_HOME", sourceDir()) + "/assets/checkpoints/ltd-h36m-3d-10-10";
  const std::string copy = scratchDir("trained-on") + "/ltd-h36m-3d-10-10";
  fs::remove_all(copy);
  fs::copy(original, copy);
  nlohmann::json meta = nlohmann::json::parse(std::ifstream(copy + "/meta.json"));
  const std::string folder = sharedData() + "/bvh/bandai-dataset-1";
  meta["training"]["bvh"] = {{"folder", folder},
                             {"train_files", {"dataset-1_bow_old_001.bvh"}},
                             {"validation_files", {"dataset-1_bow_sad_001.bvh"}}};
  std::ofstream(copy + "/meta.json") << meta.dump(1);
  app::ClipBenchmarkOptions options;
  options.minWindows = 5;
  for (const char* name : {"dataset-1_bow_old_001.bvh", "dataset-1_bow_sad_001.bvh"}) {
    auto seen = app::scoreClip(folder + "/" + name, std::vector<std::string>{copy}, options);
    ASSERT_TRUE(seen.ok()) << seen.error().format();
    ASSERT_FALSE(seen->models.empty());
    EXPECT_TRUE(std::isnan(seen->models[0].meanMm)) << name;
    EXPECT_NE(seen->models[0].skipped.find(" on this clip"), std::string::npos)
        << name << ": " << seen->models[0].skipped;
    EXPECT_TRUE(seen->models.back().baseline && seen->models.back().skipped.empty()) << name;
    // With no other candidate there is nothing to pick, which is said, not a crash.
    auto pick = app::pickModel(folder + "/" + name, {copy}, -1, options);
    ASSERT_FALSE(pick.ok()) << name;
    EXPECT_NE(pick.error().what.find("left out"), std::string::npos) << pick.error().what;
  }
  const std::string unseen = folder + "/dataset-1_bow_proud_001.bvh";
  auto mine = app::scoreClip(unseen, std::vector<std::string>{copy}, options);
  auto theirs = app::scoreClip(unseen, std::vector<std::string>{original}, options);
  ASSERT_TRUE(mine.ok() && theirs.ok());
  EXPECT_TRUE(mine->models[0].skipped.empty()) << mine->models[0].skipped;
  EXPECT_DOUBLE_EQ(mine->models[0].meanMm, theirs->models[0].meanMm);
}

// The viewer adds a baseline named on its command line at once, while the checkpoints beside it
// still load; the first checkpoint then gives the baseline its joint set and window, and the clip
// is mapped for it (before, the baseline bound the clip to cmu-25 and the h36m-22 model was
// refused). Its forecasts are then those of a baseline added after the model.
TEST(MappedSession, ABaselineNamedFirstTakesTheJointSetOfTheFirstCheckpoint) {
  useBuiltModelPlugin();
  setenv("MOCAST_JOINTMAPS", (sourceDir() + "/configs/jointmaps").c_str(), 0);
  const std::string checkpoint =
      envOr("MOCAST_HOME", sourceDir()) + "/assets/checkpoints/ltd-h36m-3d-10-10";
  const std::string clip = sharedData() + "/bvh/bandai-dataset-1/dataset-1_walk_old_001.bvh";
  app::Session first, after;
  ASSERT_TRUE(first.openClip(clip).ok() && after.openClip(clip).ok());
  auto zero = app::openPredictor(app::kZeroVelocity, app::datasetHint(first.clip().format));
  ASSERT_TRUE(zero.ok());
  ASSERT_TRUE(first.addTrack(std::move(*zero), app::kZeroVelocity).ok());
  ASSERT_EQ(first.mapped()->jointSet().name, "cmu-25");
  auto model = app::openPredictor(checkpoint, model::Dataset::H36m);
  ASSERT_TRUE(model.ok()) << model.error().format();
  app::SharedModel shared{checkpoint, std::move(*model), std::make_shared<std::mutex>()};
  Status added = first.addTrack(shared);
  ASSERT_TRUE(added.ok()) << added.error().format();
  EXPECT_EQ(first.mapped()->jointSet().name, "h36m-22");
  EXPECT_EQ(first.tracks()[0].predictor->info().jointSet.name, "h36m-22");

  ASSERT_TRUE(after.addTrack(shared).ok());
  auto like = app::openPredictor(app::kZeroVelocity, model::Dataset::Cmu, shared.predictor.get());
  ASSERT_TRUE(like.ok() && after.addTrack(std::move(*like), app::kZeroVelocity).ok());
  ASSERT_EQ(first.inputN(), after.inputN());
  ASSERT_EQ(first.outputN(), after.outputN());
  for (int start : {0, first.lastStart() / 2, first.lastStart()}) {
    auto mine = first.forecast(0, start), theirs = after.forecast(1, start);
    ASSERT_TRUE(mine && theirs);
    ASSERT_EQ(mine->predicted.xyz.size(), theirs->predicted.xyz.size());
    for (size_t i = 0; i < mine->predicted.xyz.size(); ++i)
      ASSERT_FLOAT_EQ(mine->predicted.xyz[i], theirs->predicted.xyz[i]) << start << " " << i;
  }

  // On a CMU text clip the h36m-22 checkpoint is refused, and the baseline stays as it was.
  app::Session dataset;
  ASSERT_TRUE(dataset.openClip(sharedData() + "/cmu/test/walking/walking_1.txt").ok());
  auto cmuZero = app::openPredictor(app::kZeroVelocity, model::Dataset::Cmu);
  ASSERT_TRUE(cmuZero.ok() && dataset.addTrack(std::move(*cmuZero), app::kZeroVelocity).ok());
  ASSERT_FALSE(dataset.addTrack(shared).ok());
  ASSERT_EQ(dataset.tracks().size(), 1u);
  EXPECT_EQ(dataset.tracks()[0].predictor->info().jointSet.name, "cmu-25");
  EXPECT_TRUE(dataset.forecast(0, 0));
}

}  // namespace
}  // namespace mocast::testing
