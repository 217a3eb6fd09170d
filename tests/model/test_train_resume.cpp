// `mocast train --resume DIR` without --config, through the built `mocast`: the run continues
// from the recorded config and state, and 2 + 2 epochs end exactly where 4 epochs straight do
// (the schedule, shuffling and dropout all resume); and "init_weights" starts a run from another
// checkpoint's weights, and "weight_average_decay" keeps, resumes and ships the weight average.
// Uses the tiny Bandai config.
#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#include <gtest/gtest.h>

#include "model_test_util.h"

namespace mocast::model {
namespace {

using namespace mocast::testing;

std::vector<nlohmann::json> epochLines(const std::string& out) {
  std::vector<nlohmann::json> epochs;
  std::istringstream lines(out);
  for (std::string line; std::getline(lines, line);)
    if (!line.empty()) epochs.push_back(nlohmann::json::parse(line));
  return epochs;
}

TEST(TrainResume, TwoPlusTwoEpochsEqualFourStraight) {
  const std::string config = sourceDir() + "/configs/train/bandai-ltd-h36m-22-tiny.json";
  const std::string dir = scratchDir("train-resume");
  const std::string mocast = shellQuote(mocastBinary());
  ProcessResult straight = runProcess(mocast + " train --config " + shellQuote(config) + " --out " +
                                      shellQuote(dir + "/straight") + " --epochs 4 --json");
  ASSERT_EQ(straight.status, 0) << straight.err;
  ProcessResult first = runProcess(mocast + " train --config " + shellQuote(config) + " --out " +
                                   shellQuote(dir + "/resumed") + " --epochs 2 --json");
  ASSERT_EQ(first.status, 0) << first.err;
  // From another folder, so that nothing resolves against the working directory by luck.
  ProcessResult second = runProcess("cd / && " + mocast + " train --resume " +
                                    shellQuote(dir + "/resumed") + " --epochs 4 --json");
  ASSERT_EQ(second.status, 0) << second.err;

  auto all = epochLines(straight.out), tail = epochLines(second.out);
  ASSERT_EQ(all.size(), 4u);
  ASSERT_EQ(tail.size(), 2u) << second.out;
  for (size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(tail[i]["epoch"], all[i + 2]["epoch"]);
    EXPECT_DOUBLE_EQ(tail[i]["lr"].get<double>(), all[i + 2]["lr"].get<double>());
    EXPECT_DOUBLE_EQ(tail[i]["train_loss_mm"].get<double>(),
                     all[i + 2]["train_loss_mm"].get<double>());
    EXPECT_DOUBLE_EQ(tail[i]["validation_mm"].get<double>(),
                     all[i + 2]["validation_mm"].get<double>());
  }
  nlohmann::json meta = nlohmann::json::parse(readText(dir + "/resumed/meta.json"));
  EXPECT_EQ(meta["training"]["epochs"], 4);
  EXPECT_EQ(meta["training"]["history"].size(), 4u);
  EXPECT_EQ(meta["training"]["config_dir"], sourceDir() + "/configs/train");
}

// With "weight_average_decay", 2 + 2 epochs again end where 4 straight do (the average and its
// step count resume), weights.pt is the average and not what training moved, and `mocast eval`
// of the folder reproduces the test errors of the last epoch: the average is what was scored.
TEST(TrainResume, TheWeightAverageResumesAndIsWhatTheCheckpointHolds) {
  const std::string tiny = sourceDir() + "/configs/train/bandai-ltd-h36m-22-tiny.json";
  const std::string config =
      bvhConfigVariant(tiny, "average", {{"weight_average_decay", 0.9}, {"threads", 1}});
  const std::string dir = scratchDir("train-average");
  const std::string mocast = shellQuote(mocastBinary());
  auto train = [&](const std::string& args) {
    return runProcess(mocast + " train " + args + " --json");
  };
  ProcessResult straight =
      train("--config " + shellQuote(config) + " --out " + shellQuote(dir + "/straight"));
  ASSERT_EQ(straight.status, 0) << straight.err;
  ProcessResult first = train("--config " + shellQuote(config) + " --out " +
                              shellQuote(dir + "/resumed") + " --epochs 2");
  ASSERT_EQ(first.status, 0) << first.err;
  ProcessResult second = train("--resume " + shellQuote(dir + "/resumed") + " --epochs 4");
  ASSERT_EQ(second.status, 0) << second.err;
  auto all = epochLines(straight.out), tail = epochLines(second.out);
  ASSERT_EQ(all.size(), 4u);
  ASSERT_EQ(tail.size(), 2u);
  EXPECT_DOUBLE_EQ(tail[1]["validation_mm"].get<double>(), all[3]["validation_mm"].get<double>());
  EXPECT_EQ(tail[1]["test_mpjpe_mm"], all[3]["test_mpjpe_mm"]);

  auto averaged = readTensors(dir + "/straight/weights.pt");
  auto live = readTensors(dir + "/straight/training_weights.pt");
  double apart = 0;
  for (const auto& [name, t] : averaged)
    for (size_t i = 0; i < t.values.size(); ++i)
      apart = std::max(apart, std::abs(t.values[i] - live[name].values[i]));
  EXPECT_GT(apart, 1e-3);

  ProcessResult eval = runProcess(mocast + " eval --checkpoint " + shellQuote(dir + "/straight") +
                                  " --data " + shellQuote(sharedData() + "/bvh") + " --json");
  ASSERT_EQ(eval.status, 0) << eval.err;
  const auto scored = nlohmann::json::parse(eval.out)["rows"][0]["mpjpe_mm"];
  const auto recorded = all[3]["test_mpjpe_mm"];
  ASSERT_EQ(scored.size(), recorded.size());
  for (size_t h = 0; h < scored.size(); ++h)
    EXPECT_NEAR(scored[h].get<double>(), recorded[h].get<double>(), 0.01) << "horizon " << h;
}

// "init_weights" starts a run from another checkpoint's weights: with a learning rate too small
// to move them, one epoch later the parameters are still that checkpoint's, where a run without
// it starts elsewhere. A checkpoint of another shape is refused before training.
TEST(TrainInit, InitWeightsStartFromTheNamedCheckpoint) {
  const std::string tiny = sourceDir() + "/configs/train/bandai-ltd-h36m-22-tiny.json";
  const std::string dir = scratchDir("train-init");
  const std::string mocast = shellQuote(mocastBinary());
  ProcessResult base = runProcess(mocast + " train --config " + shellQuote(tiny) + " --out " +
                                  shellQuote(dir + "/base") + " --epochs 1 --json");
  ASSERT_EQ(base.status, 0) << base.err;
  auto train = [&](const std::string& name, const nlohmann::json& change) {
    const std::string config = bvhConfigVariant(tiny, "init-" + name, change);
    return runProcess(mocast + " train --config " + shellQuote(config) + " --out " +
                      shellQuote(dir + "/" + name) + " --epochs 1 --json");
  };
  ProcessResult tuned = train("tuned", {{"init_weights", dir + "/base"}, {"lr", 1e-12}});
  ASSERT_EQ(tuned.status, 0) << tuned.err;
  ProcessResult fresh = train("fresh", {{"lr", 1e-12}, {"seed", 2}});
  ASSERT_EQ(fresh.status, 0) << fresh.err;

  auto from = readTensors(dir + "/base/weights.pt");
  auto kept = readTensors(dir + "/tuned/weights.pt"),
       other = readTensors(dir + "/fresh/weights.pt");
  double keptMax = 0.0, otherMax = 0.0;
  int compared = 0;
  for (const auto& [name, t] : from) {
    if (name.find("running") != std::string::npos || name.find("num_batches") != std::string::npos)
      continue;  // BatchNorm's statistics follow the data in any training pass
    ASSERT_EQ(kept[name].values.size(), t.values.size()) << name;
    for (size_t i = 0; i < t.values.size(); ++i) {
      keptMax = std::max(keptMax, std::abs(kept[name].values[i] - t.values[i]));
      otherMax = std::max(otherMax, std::abs(other[name].values[i] - t.values[i]));
    }
    ++compared;
  }
  EXPECT_GT(compared, 5);
  EXPECT_LT(keptMax, 1e-6);
  EXPECT_GT(otherMax, 1e-2);
  nlohmann::json meta = nlohmann::json::parse(readText(dir + "/tuned/meta.json"));
  EXPECT_EQ(meta["training"]["init_weights"], dir + "/base");

  ProcessResult wrong =
      train("wrong", {{"init_weights", sourceDir() + "/assets/checkpoints/ltd-h36m-3d-10-10"}});
  expectCliError(wrong, "weights.pt", "has shape");
}

// "frame_step": 5 trains a CMU model on every fifth frame of the files (24 Hz). meta.json says so,
// and `mocast eval` scores it on the test files at that step: horizons labelled at the frames'
// true spacing, no published rows beside them (they count LTD's frames), and zero-velocity made
// like it. One epoch over 64 windows, from the committed 60 Hz model's weights.
TEST(TrainFrameStep, ACmuModelOfEveryFifthFrameIsTrainedAndScoredAt24Hz) {
  nlohmann::json config =
      nlohmann::json::parse(readText(sourceDir() + "/configs/train/cmu-ltd-24hz-3d-10-25.json"));
  config.merge_patch({{"name", "tiny-24hz"},
                      {"epochs", 1},
                      {"max_train_windows", 64},
                      {"data_dir", sharedData() + "/cmu"},
                      {"init_weights", sourceDir() + "/assets/checkpoints/ltd-cmu-3d-10-25"}});
  const std::string dir = scratchDir("train-frame-step");
  writeText(dir + "/config.json", config.dump(1));
  const std::string mocast = shellQuote(mocastBinary());
  ProcessResult trained =
      runProcess(mocast + " train --config " + shellQuote(dir + "/config.json") + " --out " +
                 shellQuote(dir + "/ckpt") + " --json");
  ASSERT_EQ(trained.status, 0) << trained.err;
  nlohmann::json meta = nlohmann::json::parse(readText(dir + "/ckpt/meta.json"));
  EXPECT_EQ(meta["frame_step"], 5);
  EXPECT_DOUBLE_EQ(meta["fps"].get<double>(), 24.0);

  ProcessResult eval =
      runProcess(mocast + " eval --checkpoint " + shellQuote(dir + "/ckpt") + " --data " +
                 shellQuote(sharedData() + "/cmu") + " --zero-velocity --json");
  ASSERT_EQ(eval.status, 0) << eval.err;
  nlohmann::json table = nlohmann::json::parse(eval.out);
  EXPECT_EQ(table["horizons_ms"], nlohmann::json({83, 167, 333, 417, 583, 1042}));
  EXPECT_TRUE(table["published"].empty());
  EXPECT_NE(table["note"].get<std::string>().find("every 5th frame"), std::string::npos);
  std::set<std::string> models;
  for (const auto& row : table["rows"]) models.insert(row["model"].get<std::string>());
  EXPECT_EQ(models, (std::set<std::string>{"tiny-24hz", "zero-velocity"}));
  // A 60 Hz model beside it is refused: one test set cannot hold both steps.
  ProcessResult mixed =
      runProcess(mocast + " eval --checkpoint " + shellQuote(dir + "/ckpt") + " --checkpoint " +
                 shellQuote(sourceDir() + "/assets/checkpoints/ltd-cmu-3d-10-25") + " --data " +
                 shellQuote(sharedData() + "/cmu"));
  expectCliError(mixed, "ltd-cmu-3d-10-25", "every second frame");
}

}  // namespace
}  // namespace mocast::model
