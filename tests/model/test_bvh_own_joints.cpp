// Training on a BVH collection with its own joints (issue 6 §3, "joint_set": "collection"),
// through the built `mocast`: the tiny Bandai run (configs/train/bandai-ltd-own-tiny.json) lowers
// the validation error, meta.json carries the whole joint set, and the checkpoint — copied away
// from its run — predicts and renders a Bandai clip (finite positions for every joint), is scored
// by `mocast eval` on its test file, resumes, and refuses a cgspeed CMU clip and broken joint
// blocks clearly.
#include <cmath>
#include <filesystem>
#include <sstream>

#include <gtest/gtest.h>

#include "model_test_util.h"

namespace mocast::model {
namespace {

namespace fs = std::filesystem;
using namespace mocast::testing;

std::string ownConfig() {
  return sourceDir() + "/configs/train/bandai-ltd-own-tiny.json";
}

ProcessResult mocast(const std::string& args) {
  return runProcess(shellQuote(mocastBinary()) + " " + args);
}

ProcessResult train(const std::string& config, const std::string& out) {
  return mocast("train --config " + shellQuote(config) + " --out " + shellQuote(out) + " --json");
}

std::string bvh(const std::string& name) {
  return sharedData() + "/bvh/" + name;
}

// One tiny training run for the whole suite; the checkpoint is then copied to a folder of its own
// (meta.json and weights.pt only), which the tests use.
class OwnJoints : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    root_ = scratchDir("bvh-own-joints");
    run_ = new ProcessResult(train(ownConfig(), root_ + "/run"));
    if (run_->status != 0) return;
    checkpoint_ = root_ + "/copied";
    fs::create_directories(checkpoint_);
    for (const char* f : {"meta.json", "weights.pt"})
      fs::copy_file(root_ + "/run/" + f, checkpoint_ + "/" + f);
  }
  static void TearDownTestSuite() { delete run_; }
  void SetUp() override { ASSERT_EQ(run_->status, 0) << run_->err; }

  static ProcessResult* run_;
  static std::string root_, checkpoint_;
};
ProcessResult* OwnJoints::run_ = nullptr;
std::string OwnJoints::root_, OwnJoints::checkpoint_;

TEST_F(OwnJoints, TinyBandaiRunLowersValidationError) {
  std::vector<nlohmann::json> epochs;
  std::istringstream lines(run_->out);
  for (std::string line; std::getline(lines, line);)
    if (!line.empty()) epochs.push_back(nlohmann::json::parse(line));
  ASSERT_GE(epochs.size(), 3u) << run_->out;
  std::string history;
  for (const auto& e : epochs) history += " " + e["validation_mm"].dump();
  const double first = epochs.front()["validation_mm"], last = epochs.back()["validation_mm"];
  EXPECT_TRUE(std::isfinite(first) && std::isfinite(last)) << history;
  EXPECT_LT(last, first) << "validation MPJPE per epoch:" << history << "\n" << run_->err;
  EXPECT_NE(run_->err.find("the collection's own 26 joints below Hips (20 predicted)"),
            std::string::npos)
      << run_->err;
}

TEST_F(OwnJoints, MetaJsonCarriesTheJointSet) {
  nlohmann::json meta = nlohmann::json::parse(readText(checkpoint_ + "/meta.json"));
  EXPECT_EQ(meta["dataset"], "bvh");
  EXPECT_EQ(meta["joint_set"], "collection");
  EXPECT_EQ(meta["node_n"], 60);
  EXPECT_EQ(meta["skeleton"], nlohmann::json({{"format", "bvh"}, {"joints", 26}}));
  const nlohmann::json& j = meta["joints"];
  EXPECT_EQ(j["root"], "Hips");
  ASSERT_EQ(j["names"].size(), 26u);
  EXPECT_EQ(j["names"][0], "Hips");
  EXPECT_EQ(j["parents"].size(), 26u);
  EXPECT_EQ(j["parents"][0], -1);
  ASSERT_EQ(j["offsets_mm"].size(), 26u);
  EXPECT_EQ(j["used"].size(), 20u);
  EXPECT_EQ(j["twins"].size(), 5u);
  // The left shin in mm (the files are in cm).
  for (size_t k = 0; k < j["names"].size(); ++k)
    if (j["names"][k] == "LowerLeg_L") {
      const auto& o = j["offsets_mm"][k];
      double mm = std::sqrt(double(o[0]) * double(o[0]) + double(o[1]) * double(o[1]) +
                            double(o[2]) * double(o[2]));
      EXPECT_NEAR(mm, 390.8, 1.0);
    }
  EXPECT_EQ(meta["training"]["bvh"]["joint_set"], "collection");
  EXPECT_EQ(meta["training"]["bvh"]["test_files"], nlohmann::json({"bandai1_kick_normal_001.bvh"}));
}

TEST_F(OwnJoints, PredictsABandaiClipWithFinitePositionsForEveryJoint) {
  ProcessResult r = mocast("predict --checkpoint " + shellQuote(checkpoint_) + " --clip " +
                           shellQuote(bvh("bandai1_walk_normal_001.bvh")) + " --start 30 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  nlohmann::json p = nlohmann::json::parse(r.out);
  EXPECT_EQ(p["model"], "ltd-bandai-own-tiny");
  EXPECT_EQ(p["map"], "joints-by-name");
  EXPECT_EQ(p["model_fps"], 25.0);
  EXPECT_EQ(p["scored_joints"].size(), 20u);
  const size_t joints = p["joint_names"].size();
  EXPECT_EQ(joints, 27u);  // the clip's own joints, its floor root included
  // 10 model frames at 25 Hz are 12 frames of the 30 fps clip.
  ASSERT_EQ(p["predicted_mm"].size(), 12u);
  for (const auto& frame : p["predicted_mm"]) {
    ASSERT_EQ(frame.size(), joints);
    for (const auto& xyz : frame)
      for (const auto& v : xyz) EXPECT_TRUE(v.is_number() && std::isfinite(v.get<double>()));
  }
  for (const auto& e : p["mpjpe_mm"]) {
    EXPECT_TRUE(std::isfinite(e.get<double>()));
    EXPECT_LT(e.get<double>(), 500.0);  // a forecast of the body, not of another place
  }
  // The viewer's scene of the same session, drawn offscreen.
  const std::string png = scratchDir("bvh-own-joints-render") + "/kick.png";
  ProcessResult v = mocast("render --checkpoint " + shellQuote(checkpoint_) + " --clip " +
                           shellQuote(bvh("bandai1_kick_normal_001.bvh")) +
                           " --zero-velocity --start 100 --heat --out " + shellQuote(png));
  ASSERT_EQ(v.status, 0) << v.err;
  EXPECT_GT(fs::file_size(png), 1000u);
}

TEST_F(OwnJoints, ResumesWithTheSameJointSet) {
  const std::string dir = root_ + "/resumed";
  fs::copy(root_ + "/run", dir);
  ProcessResult r = mocast("train --resume " + shellQuote(dir) + " --epochs 5 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  nlohmann::json meta = nlohmann::json::parse(readText(dir + "/meta.json"));
  EXPECT_EQ(meta["training"]["epochs"], 5);
  EXPECT_EQ(meta["joints"], nlohmann::json::parse(readText(checkpoint_ + "/meta.json"))["joints"]);
}

TEST_F(OwnJoints, EvalScoresTheRecordedTestFile) {
  ProcessResult e = mocast("eval --checkpoint " + shellQuote(checkpoint_) + " --data " +
                           shellQuote(sharedData() + "/bvh") + " --zero-velocity --json");
  ASSERT_EQ(e.status, 0) << e.err;
  nlohmann::json table = nlohmann::json::parse(e.out);
  EXPECT_EQ(table["actions"], nlohmann::json({"bandai1_kick_normal_001"}));
  EXPECT_NE(table["note"].get<std::string>().find("all 26 skeleton joints"), std::string::npos);
  expectModelAndZeroVelocityAverages(table);
}

TEST_F(OwnJoints, ACgspeedClipIsRefusedWithTheMissingJointsNamed) {
  ProcessResult r =
      mocast("predict --checkpoint " + shellQuote(checkpoint_) + " --clip " +
             shellQuote(bvh("cmu_01_01_playground_forward_jumps.bvh")) + " --start 0");
  expectCliError(r, "cmu_01_01_playground_forward_jumps.bvh", "lacks");
  for (const char* joint : {"Chest", "Shoulder_L", "UpperLeg_R"})
    EXPECT_NE(r.err.find(joint), std::string::npos) << joint << " not named:\n" << r.err;
  // --map names a joint map, which such a model has no use for.
  expectCliError(
      mocast("predict --checkpoint " + shellQuote(checkpoint_) + " --clip " +
             shellQuote(bvh("bandai1_walk_normal_001.bvh")) + " --start 0 --map bandai-h36m-22"),
      "bandai1_walk", "own joints");
  // An exp-map clip gives another joint set.
  expectCliError(
      mocast("predict --checkpoint " + shellQuote(checkpoint_) + " --clip " +
             shellQuote(sharedData() + "/cmu/test/walking/walking_1.txt") + " --start 0"),
      "walking_1.txt", "collection");
}

TEST_F(OwnJoints, ABrokenJointsBlockIsExplained) {
  const std::string dir = scratchDir("bvh-own-joints-broken");
  fs::copy_file(checkpoint_ + "/weights.pt", dir + "/weights.pt");
  nlohmann::json meta = nlohmann::json::parse(readText(checkpoint_ + "/meta.json"));
  meta["joints"]["used"][0] = "Tail";
  writeText(dir + "/meta.json", meta.dump(2));
  expectCliError(mocast("predict --checkpoint " + shellQuote(dir) + " --clip " +
                        shellQuote(bvh("bandai1_walk_normal_001.bvh")) + " --start 0"),
                 "meta.json", "'joints.used' names 'Tail'");
}

std::string variant(const std::string& name, const nlohmann::json& change) {
  return bvhConfigVariant(ownConfig(), "own-" + name, change);
}

TEST(OwnJointsConfig, UserErrorsAreReportedWithAHint) {
  const std::string out = scratchDir("bvh-own-errors") + "/ckpt";
  expectCliError(train(variant("set", {{"joint_set", "bandai-27"}}), out), "config.json",
                 "h36m-22, cmu-25 or collection");
  expectCliError(train(variant("map", {{"joint_map", "bandai-h36m-22"}}), out), "config.json",
                 "'joint_map' is for the shipped joint sets");
  expectCliError(train(variant("absent", {{"train_files", {"no_such.bvh"}}}), out), "no_such.bvh",
                 "not in data_dir");
  expectCliError(
      train(variant("mixed",
                    {{"train_files",
                      {"bandai1_run_happy_001.bvh", "cmu_01_01_playground_forward_jumps.bvh"}}}),
            out),
      "cmu_01_01", "skeleton differs");
  // Validation files of another skeleton are bound by name, and refused by name.
  expectCliError(
      train(variant("other", {{"validation_files", {"cmu_131_01_mj_style_start_walk_stop.bvh"}}}),
            out),
      "cmu_131_01", "lacks");
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace mocast::model
