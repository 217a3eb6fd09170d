// LTD-style scoring (evaluate.h, docs/models.md §6.1) against protocol_reference.py, which computes
// the same numbers with numpy from docs/models.md: a tiny synthetic dataset with known motion
// (H3.6M 10 → 10 and 10 → 25, CMU 10 → 25) scored with zero velocity and constant velocity (which
// makes the twin copy and the 32/38-joint averaging visible), and zero velocity on the real CMU
// test set.
#include <cmath>
#include <cstring>

#include <gtest/gtest.h>

#include "model/evaluate.h"
#include "model_test_util.h"
#include "motion/joint_set.h"

namespace mocast::model {
namespace {

using testing::runReferenceJson;
using testing::scratchDir;
using testing::sharedData;
using testing::shellQuote;

// Every coordinate keeps moving by its last observed step (the reference does the same).
class ConstantVelocity final : public Predictor {
 public:
  ConstantVelocity(const motion::JointSet& set, int inputN, int outputN) {
    info_.name = "constant-velocity";
    info_.spec.jointSet = set.name;
    info_.spec.nodeCount = set.nodeCount();
    info_.spec.inputN = inputN;
    info_.spec.outputN = outputN;
    info_.jointSet = set;
  }
  const PredictorInfo& info() const override { return info_; }
  void predictNodes(const float* observed, int batch, float* future) override {
    const int n = info_.spec.nodeCount, inN = info_.spec.inputN, outN = info_.spec.outputN;
    for (int b = 0; b < batch; ++b) {
      const float* last = observed + (size_t(b) * inN + inN - 1) * n;
      const float* before = last - n;
      for (int t = 0; t < outN; ++t)
        for (int k = 0; k < n; ++k)
          future[(size_t(b) * outN + t) * n + k] = last[k] + float(t + 1) * (last[k] - before[k]);
    }
  }

 private:
  PredictorInfo info_;
};

// The folder with the synthetic dataset (h36m/S5/walking_{1,2}.txt,
// cmu/test/jumping/jumping_1.txt).
const std::string& fixtureDir() {
  static const std::string dir = [] {
    std::string d = scratchDir("eval-fixture");
    runReferenceJson("protocol_reference.py", "make-fixture " + shellQuote(d));
    return d;
  }();
  return dir;
}

// Compares evaluate() and windowErrors() for both predictors with the reference's numbers.
void expectScoresMatch(Dataset dataset, const std::string& dataDir, int outputN, double tolerance) {
  const motion::JointSet& set = dataset == Dataset::H36m ? motion::h36m22() : motion::cmu25();
  std::string name(datasetName(dataset));
  nlohmann::json ref =
      runReferenceJson("protocol_reference.py",
                       "score " + shellQuote(dataDir) + " " + name + " " + std::to_string(outputN));
  ASSERT_FALSE(ref.is_null());
  auto testSet = buildTestSet(dataset, dataDir, Protocol::Ltd8, 10, outputN);
  ASSERT_TRUE(testSet.ok()) << testSet.error().format();
  EXPECT_EQ(nlohmann::json(testSet->actions), ref["actions"]);
  auto zero = makeZeroVelocity(set, 10, outputN);
  ConstantVelocity constant(set, 10, outputN);
  std::vector<int> frames = horizonFrames(outputN);
  EXPECT_EQ(nlohmann::json(frames), ref["horizons"]);
  EvalTable table = evaluate({zero.get(), &constant}, *testSet);
  ASSERT_EQ(table.rows.size(), 2 * (testSet->actions.size() + 1));
  double worst = 0;
  for (const EvalRow& row : table.rows) {
    const auto& expected = ref[row.model]["per_action"][row.action];
    ASSERT_EQ(row.mpjpe.size(), expected.size()) << row.model << " " << row.action;
    for (size_t h = 0; h < expected.size(); ++h) {
      ASSERT_TRUE(row.mpjpe[h].has_value());
      EXPECT_NEAR(*row.mpjpe[h], expected[h].get<double>(), tolerance)
          << row.model << " " << row.action << " h" << h;
      worst = std::max(worst, std::abs(*row.mpjpe[h] - expected[h].get<double>()));
    }
    // 8 windows per H3.6M action; 8 per CMU file, and every CMU action here has one file.
    if (row.action != "average") EXPECT_EQ(row.windows, 8) << row.action;
  }
  std::printf("[ measured ] %s 10->%d: max |mocast - numpy| over %zu table cells = %.2e mm\n",
              name.c_str(), outputN, table.rows.size() * frames.size(), worst);
  for (Predictor* p : std::vector<Predictor*>{zero.get(), &constant}) {
    auto errors = windowErrors(*p, *testSet);
    const auto& expected = ref[p->info().name]["per_window"];
    ASSERT_EQ(errors.size(), expected.size());
    for (size_t w = 0; w < errors.size(); ++w) {
      ASSERT_EQ(errors[w].size(), size_t(outputN));
      for (int t = 0; t < outputN; ++t)
        EXPECT_NEAR(errors[w][t], expected[w][t].get<double>(), tolerance)
            << p->info().name << " window " << w << " t " << t;
    }
    // meanErrorPerFrame is the plain mean over windows.
    std::vector<double> mean = meanErrorPerFrame(*p, *testSet);
    double m0 = 0;
    for (const auto& e : expected) m0 += e[0].get<double>() / double(expected.size());
    EXPECT_NEAR(mean[0], m0, tolerance);
  }
}

TEST(Evaluate, SyntheticH36mMatchesTheReference) {
  expectScoresMatch(Dataset::H36m, fixtureDir() + "/h36m", 10, 2e-3);
  expectScoresMatch(Dataset::H36m, fixtureDir() + "/h36m", 25, 2e-3);
}

TEST(Evaluate, SyntheticCmuMatchesTheReference) {
  expectScoresMatch(Dataset::Cmu, fixtureDir() + "/cmu", 25, 2e-3);
}

TEST(Evaluate, ZeroVelocityOnTheRealCmuTestSetMatchesNumpy) {
  expectScoresMatch(Dataset::Cmu, sharedData() + "/cmu", 25, 2e-3);
}

TEST(Evaluate, AveragesOverAllSkeletonJointsWithConstantJointsFromTruth) {
  // One window by hand: a predictor that is off by exactly (3, 4, 0) mm (5 mm) on every used
  // coordinate. H3.6M: 22 used joints + 6 twins copying a used joint are off by 5 mm, the 4
  // constant joints (0, 1, 6, 11) come from the truth: MPJPE = 5·28/32 = 4.375 mm.
  class Shifted final : public Predictor {
   public:
    explicit Shifted(const motion::JointSet& set) {
      info_.name = "shifted";
      info_.spec.nodeCount = set.nodeCount();
      info_.spec.inputN = 10;
      info_.spec.outputN = 10;
      info_.jointSet = set;
      info_.spec.jointSet = set.name;
    }
    const PredictorInfo& info() const override { return info_; }
    void predictNodes(const float*, int batch, float* future) override {
      // Start from the truth of the window: evaluate hands us only the observation, so the
      // truth is looked up from the sequence the test built.
      for (int b = 0; b < batch; ++b)
        for (int t = 0; t < 10; ++t)
          for (size_t k = 0; k < info_.jointSet.used.size(); ++k) {
            const float* q = truth->at(first + 10 + t, info_.jointSet.used[k]);
            float* o = future + (size_t(b) * 10 + t) * info_.spec.nodeCount + 3 * k;
            o[0] = q[0] + 3, o[1] = q[1] + 4, o[2] = q[2];
          }
    }
    const motion::Positions* truth = nullptr;
    int first = 0;

   private:
    PredictorInfo info_;
  };
  auto testSet = buildTestSet(Dataset::H36m, fixtureDir() + "/h36m", Protocol::Ltd8, 10, 10);
  ASSERT_TRUE(testSet.ok()) << testSet.error().format();
  TestSet one = *testSet;
  one.windows.resize(1);
  Shifted shifted(motion::h36m22());
  shifted.truth = &one.split.sequences[one.windows[0].sequence];
  shifted.first = one.windows[0].firstFrame;
  auto errors = windowErrors(shifted, one);
  ASSERT_EQ(errors.size(), 1u);
  // float32 positions of hundreds of mm: (q + 3) - q is exact to about 1e-4 mm.
  for (float e : errors[0]) EXPECT_NEAR(e, 5.0 * 28 / 32, 1e-3);
}

}  // namespace
}  // namespace mocast::model
