// `mocast train --resume DIR` without --config, through the built `mocast`: the run continues
// from the recorded config and state, and 2 + 2 epochs end exactly where 4 epochs straight do
// (the schedule, shuffling and dropout all resume); and "init_weights" starts a run from another
// checkpoint's weights. Uses the tiny Bandai config.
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

}  // namespace
}  // namespace mocast::model
