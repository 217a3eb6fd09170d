// `mocast predict --json` on a real CMU test clip, with zero velocity and with a GCN checkpoint:
// predicted_mm is [25][38][3]; ground_truth_mm equals the FK of the clip at 25 Hz (every second
// frame, root zeroed; tests/reference/fk_h36m.py); the model's forecast equals an independent
// PyTorch run of the same checkpoint (gcn_reference.py predict); mpjpe_mm equals the mean
// distance between the two arrays over all 38 joints.
#include <cmath>

#include <gtest/gtest.h>

#include "torch_test_util.h"

namespace mocast::model {
namespace {

using namespace mocast::testing;

const int kStart = 100;  // first observed frame (25 Hz)

std::string clipPath() {
  return sharedData() + "/cmu/test/basketball/basketball_1.txt";
}

nlohmann::json predictJson(const std::string& how) {
  auto r = runProcess(shellQuote(mocastBinary()) + " predict " + how + " --clip " +
                      shellQuote(clipPath()) + " --start " + std::to_string(kStart) + " --json");
  EXPECT_EQ(r.status, 0) << r.err;
  nlohmann::json j = nlohmann::json::parse(r.out, nullptr, false);
  EXPECT_FALSE(j.is_discarded()) << r.out.substr(0, 500);
  return j.is_discarded() ? nlohmann::json() : j;
}

// FK positions [frame][38][3] of frames kStart + 9 (last observed) .. kStart + 34 (last future).
const nlohmann::json& referenceFk() {
  static const nlohmann::json fk = [] {
    std::string frames;
    for (int f = kStart + 9; f < kStart + 35; ++f)
      frames += (frames.empty() ? "" : ",") + std::to_string(f);
    return runReferenceJson(
        "fk_h36m.py", shellQuote(clipPath()) + " --dataset cmu --frames " + frames)["positions_mm"];
  }();
  return fk;
}

double distance(const nlohmann::json& a, const nlohmann::json& b) {
  double dx = a[0].get<double>() - b[0].get<double>(), dy = a[1].get<double>() - b[1].get<double>(),
         dz = a[2].get<double>() - b[2].get<double>();
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

// Shape, frames, ground truth against the FK reference, and mpjpe_mm against the arrays.
void expectWellFormed(const nlohmann::json& j) {
  ASSERT_TRUE(j.contains("predicted_mm") && j.contains("ground_truth_mm") &&
              j.contains("mpjpe_mm"));
  const auto& pred = j["predicted_mm"];
  const auto& truth = j["ground_truth_mm"];
  ASSERT_EQ(pred.size(), 25u);
  ASSERT_EQ(truth.size(), 25u);
  ASSERT_EQ(j["mpjpe_mm"].size(), 25u);
  EXPECT_EQ(j["start"], kStart);
  EXPECT_EQ(j["input_n"], 10);
  EXPECT_EQ(j["joint_names"].size(), 38u);
  for (int t = 0; t < 25; ++t) {
    EXPECT_EQ(j["frames"][t], kStart + 10 + t);
    ASSERT_EQ(pred[t].size(), 38u);
    ASSERT_EQ(truth[t].size(), 38u);
    double sum = 0, worstTruth = 0;
    for (int k = 0; k < 38; ++k) {
      ASSERT_EQ(pred[t][k].size(), 3u);
      worstTruth = std::max(worstTruth, distance(truth[t][k], referenceFk()[t + 1][k]));
      sum += distance(pred[t][k], truth[t][k]);
    }
    EXPECT_LT(worstTruth, 5e-3) << "frame " << t;  // JSON rounds to 1e-3 mm
    EXPECT_NEAR(j["mpjpe_mm"][t].get<double>(), sum / 38, 2e-3) << "frame " << t;
  }
  EXPECT_NEAR(truth[0][0][0].get<double>(), 0.0, 1e-9);  // the root stays at the origin
}

TEST(PredictCommand, ZeroVelocityJson) {
  nlohmann::json j = predictJson("--zero-velocity");
  ASSERT_FALSE(j.is_null());
  expectWellFormed(j);
  const motion::JointSet& set = motion::cmu25();
  const auto& last = referenceFk()[0];  // last observed frame
  for (int t = 0; t < 25; ++t) {
    for (int k : set.used)
      EXPECT_LT(distance(j["predicted_mm"][t][k], last[k]), 5e-3) << t << " joint " << k;
    for (auto [ignored, twin] : set.twins)
      EXPECT_EQ(j["predicted_mm"][t][ignored], j["predicted_mm"][t][twin]) << ignored;
  }
  EXPECT_GT(j["mpjpe_mm"][24].get<double>(),
            j["mpjpe_mm"][0].get<double>());  // real motion drifts away
}

TEST(PredictCommand, GcnCheckpointJsonMatchesPyTorch) {
  // A checkpoint with the reference's LTD CMU weights (randomised, BN statistics from real data).
  const std::string caseDir = gcnFixtures() + "/cases/ltd-cmu-10-25";
  ModelSpec spec = specFromJson(nlohmann::json::parse(readText(caseDir + "/spec.json")));
  auto weights = readStateDict(caseDir + "/state_dict.pt");
  ASSERT_TRUE(weights.ok()) << weights.error().format();
  auto net = makeNet(spec);
  ASSERT_TRUE(applyStateDict(*net, *weights, caseDir).ok());
  CheckpointMeta meta;
  meta.name = "ltd-cmu-reference";
  meta.spec = spec;
  meta.dataset = meta.skeleton = "cmu";
  meta.skeletonJoints = 38;
  const std::string dir = scratchDir("predict-cli") + "/ltd";
  ASSERT_TRUE(saveCheckpoint(dir, *net, meta, false).ok());

  nlohmann::json j = predictJson("--checkpoint " + shellQuote(dir));
  ASSERT_FALSE(j.is_null());
  expectWellFormed(j);
  EXPECT_EQ(j["model"], "ltd-cmu-reference");
  nlohmann::json ref = runReferenceJson(
      "gcn_reference.py",
      "predict " + shellQuote(dir) + " " + shellQuote(clipPath()) + " " + std::to_string(kStart));
  ASSERT_FALSE(ref.is_null());
  double worst = 0, moved = 0;
  for (int t = 0; t < 25; ++t)
    for (int k = 0; k < 38; ++k) {
      worst = std::max(worst, distance(j["predicted_mm"][t][k], ref["predicted_mm"][t][k]));
      moved = std::max(moved, distance(j["predicted_mm"][t][k], referenceFk()[0][k]));
    }
  std::printf("[ measured ] predict --json vs PyTorch: max joint distance %.2g mm\n", worst);
  EXPECT_LT(worst, 1e-2);
  EXPECT_GT(moved, 1.0);  // the model does not just repeat the last frame
}

TEST(PredictCommand, StartOutsideTheClipIsAUsageError) {
  auto r = runProcess(shellQuote(mocastBinary()) + " predict --zero-velocity --clip " +
                      shellQuote(clipPath()) + " --start 100000 --json");
  expectCliError(r, "command-line", "outside the clip");
  EXPECT_TRUE(r.out.empty());
}

}  // namespace
}  // namespace mocast::model
