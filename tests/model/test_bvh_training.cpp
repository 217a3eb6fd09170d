// Training on a BVH collection (issue 6 §3), through the built `mocast`: a tiny run on the Bandai
// clips (configs/train/bandai-ltd-h36m-22-tiny.json) lowers the validation error from the first
// epoch to the last, records the collection in meta.json, and `mocast eval` scores the checkpoint
// on the test file. A test of the path, not of accuracy; then the user errors of such configs.
#include <cmath>
#include <sstream>

#include <gtest/gtest.h>

#include "model_test_util.h"

namespace mocast::model {
namespace {

using namespace mocast::testing;

std::string tinyConfig() {
  return sourceDir() + "/configs/train/bandai-ltd-h36m-22-tiny.json";
}

ProcessResult train(const std::string& config, const std::string& out) {
  return runProcess(shellQuote(mocastBinary()) + " train --config " + shellQuote(config) +
                    " --out " + shellQuote(out) + " --json");
}

TEST(BvhTraining, TinyBandaiRunLowersValidationErrorAndEvaluates) {
  const std::string out = scratchDir("bvh-train-tiny") + "/ckpt";
  ProcessResult r = train(tinyConfig(), out);
  ASSERT_EQ(r.status, 0) << r.err;
  std::vector<nlohmann::json> epochs;
  std::istringstream lines(r.out);
  for (std::string line; std::getline(lines, line);)
    if (!line.empty()) epochs.push_back(nlohmann::json::parse(line));
  ASSERT_GE(epochs.size(), 3u) << r.out;
  const double first = epochs.front()["validation_mm"], last = epochs.back()["validation_mm"];
  EXPECT_TRUE(std::isfinite(first) && std::isfinite(last));
  EXPECT_LT(last, first) << "validation MPJPE did not fall over " << epochs.size() << " epochs\n"
                         << r.err;

  nlohmann::json meta = nlohmann::json::parse(readText(out + "/meta.json"));
  EXPECT_EQ(meta["dataset"], "bvh");
  EXPECT_EQ(meta["joint_set"], "h36m-22");
  const auto& bvh = meta["training"]["bvh"];
  EXPECT_EQ(bvh["joint_map"], "bandai-h36m-22");
  EXPECT_EQ(bvh["test_files"], nlohmann::json({"bandai1_kick_normal_001.bvh"}));
  EXPECT_EQ(bvh["train_files"].size(), 3u);
  EXPECT_NE(bvh["folder"].get<std::string>().find("bvh"), std::string::npos);

  // The checkpoint loads and is scored on the recorded test file (8 windows, as for CMU).
  auto evalWithZeroVelocity = [&](const std::string& format) {
    return runProcess(shellQuote(mocastBinary()) + " eval --checkpoint " + shellQuote(out) +
                      " --data " + shellQuote(sharedData() + "/bvh") + " --zero-velocity" + format);
  };
  ProcessResult e = evalWithZeroVelocity(" --json");
  ASSERT_EQ(e.status, 0) << e.err;
  nlohmann::json table = nlohmann::json::parse(e.out);
  EXPECT_EQ(table["dataset"], "bvh");
  EXPECT_EQ(table["actions"], nlohmann::json({"bandai1_kick_normal_001"}));
  expectModelAndZeroVelocityAverages(table);

  // The text table keeps its columns in line when a user names a model at length.
  nlohmann::json renamed = meta;
  renamed["name"] = "bandai-ltd-h36m-22-tiny-retrained-with-a-much-longer-descriptive-name";
  writeText(out + "/meta.json", renamed.dump(2));
  ProcessResult text = evalWithZeroVelocity("");
  ASSERT_EQ(text.status, 0) << text.err;
  EXPECT_NE(text.out.find(renamed["name"].get<std::string>()), std::string::npos) << text.out;
  std::istringstream textLines(text.out);
  size_t headerWidth = 0;
  int rows = 0;
  for (std::string line; std::getline(textLines, line);) {
    if (line.rfind("action ", 0) == 0)
      headerWidth = line.size();
    else if (headerWidth > 0 && !line.empty()) {
      EXPECT_EQ(line.size(), headerWidth) << "row out of line with the header:\n" << text.out;
      ++rows;
    }
  }
  // The action and the average, each for the model and zero-velocity.
  EXPECT_EQ(rows, 4) << text.out;
}

std::string variant(const std::string& name, const nlohmann::json& change) {
  return bvhConfigVariant(tinyConfig(), "" + name, change);
}

TEST(BvhTraining, UserErrorsAreReportedWithAHint) {
  const std::string out = scratchDir("bvh-train-errors") + "/ckpt";
  expectCliError(train(variant("folder", {{"data_dir", "/nonexistent/bvh"}}), out),
                 "/nonexistent/bvh", "folder");
  expectCliError(train(variant("absent", {{"train_files", {"no_such.bvh"}}}), out), "no_such.bvh",
                 "not in data_dir");
  expectCliError(
      train(variant("mixed",
                    {{"train_files",
                      {"bandai1_run_happy_001.bvh", "cmu_01_01_playground_forward_jumps.bvh"}}}),
            out),
      "cmu_01_01", "skeleton differs");
  expectCliError(train(variant("map", {{"joint_map", "cgspeed-h36m-22"}}), out), "bandai1_",
                 "no joint map covers");
  expectCliError(train(variant("overlap", {{"test_files", {"bandai1_run_happy_001.bvh"}}}), out),
                 "config.json", "also a training file");
  expectCliError(train(variant("step", {{"frame_step", 5}}), out), "config.json",
                 "BVH clips are resampled");
}

}  // namespace
}  // namespace mocast::model
