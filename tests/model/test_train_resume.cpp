// `mocast train --resume DIR` without --config, through the built `mocast`: the run continues
// from the recorded config and state, and 2 + 2 epochs end exactly where 4 epochs straight do
// (the schedule, shuffling and dropout all resume). Uses the tiny Bandai config.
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

}  // namespace
}  // namespace mocast::model
