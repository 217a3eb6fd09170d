// Weights move both ways: a checkpoint written by saveCheckpoint loads in PyTorch with torch.load
// under PyTorch's own state_dict names and gives the same output there (float32 and float16), and
// float16 packing (`mocast pack-checkpoint --half`) changes the eval MPJPE on the real CMU test
// set by less than 0.05 mm for briefly trained models of both architectures. bfloat16 inference
// (--precision bfloat16, the viewer's default on CPUs with AVX512_BF16; the reported tables are
// float32) moves the committed CMU checkpoints' averages by less than 0.1 mm (0.044 and 0.059 mm
// measured, on averages of 12-103 mm).
#include <cmath>
#include <cstdio>
#include <set>

#include <gtest/gtest.h>

#include "model/evaluate.h"
#include "model/protocol.h"
#include "torch_test_util.h"

namespace mocast::model {
namespace {

using namespace mocast::testing;
namespace fs = std::filesystem;

CheckpointMeta metaFor(const ModelSpec& spec, const std::string& name) {
  CheckpointMeta m;
  m.name = name;
  m.spec = spec;
  m.dataset = spec.jointSet == "cmu-25" ? "cmu" : "h36m";
  m.skeleton = m.dataset;
  m.skeletonJoints = motion::findJointSet(spec.jointSet)->skeletonJoints;
  return m;
}

TEST(CheckpointRoundTrip, SavedWeightsLoadInPyTorchWithTheSameOutput) {
  const std::string root = scratchDir("checkpoint-roundtrip");
  struct Saved {
    std::string caseName, dir;
    bool half;
    torch::Tensor mine, x;
    std::set<std::string> pytorchNames;
  };
  std::vector<Saved> saved;
  std::string args;
  for (const std::string caseName : {"ltd-cmu-10-25", "dense-bottleneck-h36m-10-10"})
    for (bool half : {false, true}) {
      const std::string caseDir = gcnFixtures() + "/cases/" + caseName;
      ModelSpec spec = specFromJson(nlohmann::json::parse(readText(caseDir + "/spec.json")));
      auto weights = readStateDict(caseDir + "/state_dict.pt");
      ASSERT_TRUE(weights.ok()) << weights.error().format();
      auto net = makeNet(spec);
      ASSERT_TRUE(applyStateDict(*net, *weights, caseDir).ok());
      Saved s{caseName, root + "/" + caseName + (half ? "-half" : ""), half, {}, {}, {}};
      for (const auto& t : weights->tensors) s.pytorchNames.insert(t.name);
      Status st = saveCheckpoint(s.dir, *net, metaFor(spec, caseName), half);
      ASSERT_TRUE(st.ok()) << st.error().format();
      auto expected = readTensors(caseDir + "/expected.pt");
      s.x = tensorNamed(expected, "input_dct");
      // What mocast computes from its own saved file (the float16 one included).
      auto loaded = loadGcnPredictor(s.dir);
      ASSERT_TRUE(loaded.ok()) << loaded.error().format();
      torch::NoGradGuard guard;
      s.mine = batchMajor((*loaded)->net().forward(nodeMajor(s.x)));
      args += " " + shellQuote(s.dir) + " " + shellQuote(caseDir + "/expected.pt") + " " +
              shellQuote(s.dir + "/pytorch-output.pt");
      saved.push_back(std::move(s));
    }
  nlohmann::json report = runReferenceJson("gcn_reference.py", "run-checkpoint" + args);
  ASSERT_FALSE(report.is_null());
  for (const Saved& s : saved) {
    SCOPED_TRACE(s.dir);
    const auto& r = report[s.dir];
    std::set<std::string> keys(r["keys"].begin(), r["keys"].end());
    EXPECT_EQ(keys, s.pytorchNames);  // PyTorch's names, nothing more, nothing less
    EXPECT_EQ(r["dtypes"],
              nlohmann::json(s.half ? std::vector<std::string>{"torch.float16", "torch.int64"}
                                    : std::vector<std::string>{"torch.float32", "torch.int64"}));
    torch::Tensor theirs = tensorNamed(readTensors(s.dir + "/pytorch-output.pt"), "output");
    // As in test_gcn_reference.cpp: 1e-5 of the residual's scale + 2 float32 ulps of the output.
    double scale = std::max(1.0, maxAbs(theirs - s.x)), diff = maxAbsDiff(s.mine, theirs);
    std::printf(
        "[ measured ] %s%s: mocast vs torch.load of mocast's file: max diff %.3g = %.2f ulp\n",
        s.caseName.c_str(), s.half ? " (float16)" : "", diff, diff / float32Ulp(maxAbs(theirs)));
    EXPECT_LE(diff, 1e-5 * scale + 2 * float32Ulp(maxAbs(theirs)));
  }
}

// A short real training run: Adam steps on real CMU training windows (at 4x LTD's learning
// rate, so that the weights move well away from their initialisation in a few steps), then
// training-mode forwards (no gradient) so that the BatchNorm running statistics are the data's,
// as in a trained model.
void trainBriefly(GcnNet& net, const ModelSpec& spec, int steps, int calibrationForwards) {
  const DctBasis dct = DctBasis::make(spec.seqLen(), spec.dctN);
  torch::optim::Adam adam(net.parameters(), torch::optim::AdamOptions(2e-3));
  net.train();
  for (int k = 0; k < steps; ++k) {
    auto loss = ltdLoss(net, spec, dct, cmuTrainWindows(16, spec.seqLen(), 100 + unsigned(k)));
    adam.zero_grad();
    loss.backward();
    adam.step();
  }
  torch::NoGradGuard guard;
  for (int k = 0; k < calibrationForwards; ++k)
    ltdLoss(net, spec, dct, cmuTrainWindows(32, spec.seqLen(), 900 + unsigned(k)));
  net.eval();
}

TEST(CheckpointRoundTrip, HalfPackingKeepsCmuTestMpjpeWithin0p05mm) {
  const std::string root = scratchDir("half-packing");
  auto testSet = buildTestSet(Dataset::Cmu, sharedData() + "/cmu", Protocol::Ltd8, 10, 25);
  ASSERT_TRUE(testSet.ok()) << testSet.error().format();
  for (Arch arch : {Arch::Ltd, Arch::Dense}) {
    ModelSpec spec;
    spec.arch = arch;
    ASSERT_TRUE(applyPreset("cmu-3d-10-25", spec));
    torch::manual_seed(5);
    auto net = makeNet(spec);
    trainBriefly(*net, spec, 8, 24);
    const std::string full = root + "/" + std::string(archName(arch)), half = full + "-half";
    ASSERT_TRUE(
        saveCheckpoint(full, *net, metaFor(spec, std::string(archName(arch)) + "-cmu-brief"), false)
            .ok());
    auto packed = runProcess(shellQuote(mocastBinary()) + " pack-checkpoint " + shellQuote(full) +
                             " --out " + shellQuote(half) + " --half");
    ASSERT_EQ(packed.status, 0) << packed.err;
    auto meta = readMeta(half);
    ASSERT_TRUE(meta.ok()) << meta.error().format();
    EXPECT_EQ(meta->weightsDtype, "float16");
    EXPECT_EQ(meta->parameters, parameterCount(spec));
    EXPECT_LT(fs::file_size(half + "/weights.pt") * 1.8, fs::file_size(full + "/weights.pt"));

    auto a = loadGcnPredictor(full), b = loadGcnPredictor(half);
    ASSERT_TRUE(a.ok() && b.ok());
    auto ea = windowErrors(**a, *testSet), eb = windowErrors(**b, *testSet);
    EvalTable ta = evaluate({a->get()}, *testSet), tb = evaluate({b->get()}, *testSet);
    double worstCell = 0, worstWindow = 0;
    for (size_t r = 0; r < ta.rows.size(); ++r)
      for (size_t h = 0; h < ta.rows[r].mpjpe.size(); ++h)
        worstCell = std::max(worstCell, std::abs(*ta.rows[r].mpjpe[h] - *tb.rows[r].mpjpe[h]));
    for (size_t w = 0; w < ea.size(); ++w)
      for (size_t t = 0; t < ea[w].size(); ++t)
        worstWindow = std::max(worstWindow, double(std::abs(ea[w][t] - eb[w][t])));
    std::printf(
        "[ measured ] %s CMU test, float16 vs float32: average MPJPE %.3f vs %.3f mm at 80 ms, "
        "%.3f vs %.3f "
        "at 1000 ms; max change %.4f mm per table cell, %.4f mm per window\n",
        std::string(archName(arch)).c_str(), *tb.rows.back().mpjpe.front(),
        *ta.rows.back().mpjpe.front(), *tb.rows.back().mpjpe.back(), *ta.rows.back().mpjpe.back(),
        worstCell, worstWindow);
    EXPECT_LT(worstCell, 0.05);
    EXPECT_GT(worstWindow, 0.0);  // the packing really changed the weights
  }
}

TEST(CheckpointRoundTrip, BfloatInferenceKeepsCommittedCmuCheckpointsWithin0p1mm) {
  auto testSet = buildTestSet(Dataset::Cmu, sharedData() + "/cmu", Protocol::Ltd8, 10, 25);
  ASSERT_TRUE(testSet.ok()) << testSet.error().format();
  for (const char* name :
       {"ltd-cmu-3d-10-25", "dense-cmu-3d-10-25", "extra/dense-cmu-3d-10-25-g192"}) {
    const std::string dir = sourceDir() + "/assets/checkpoints/" + name;
    auto a = loadGcnPredictor(dir, Precision::Float32),
         b = loadGcnPredictor(dir, Precision::BFloat16);
    ASSERT_TRUE(a.ok()) << a.error().format();
    ASSERT_TRUE(b.ok()) << b.error().format();
    EXPECT_EQ((*b)->info().precision, Precision::BFloat16);
    EvalTable ta = evaluate({a->get()}, *testSet), tb = evaluate({b->get()}, *testSet);
    double worstAverage = 0, worstCell = 0;
    for (size_t r = 0; r < ta.rows.size(); ++r)
      for (size_t h = 0; h < ta.rows[r].mpjpe.size(); ++h) {
        double d = std::abs(*ta.rows[r].mpjpe[h] - *tb.rows[r].mpjpe[h]);
        worstCell = std::max(worstCell, d);
        if (ta.rows[r].action == "average") worstAverage = std::max(worstAverage, d);
      }
    std::printf(
        "[ measured ] %s CMU test, bfloat16 vs float32: average MPJPE %.3f vs %.3f mm at 80 ms; "
        "max change %.4f mm per average, %.4f mm per action\n",
        name, *tb.rows.back().mpjpe.front(), *ta.rows.back().mpjpe.front(), worstAverage,
        worstCell);
    EXPECT_LT(worstAverage, 0.1);
    EXPECT_LT(worstCell, 0.5);
    EXPECT_GT(worstCell, 0.0);  // bfloat16 really ran
  }
}

// The finished CMU LTD run's bn1.running_var reached 3e5, past float16's 65504: packed naively it
// became infinite and the checkpoint was refused as diverged. Such tensors stay float32.
TEST(CheckpointRoundTrip, HalfPackingKeepsValuesBeyondFloat16Range) {
  const std::string root = scratchDir("half-range");
  ModelSpec spec;
  spec.arch = Arch::Ltd;
  ASSERT_TRUE(applyPreset("cmu-3d-10-25", spec));
  torch::manual_seed(7);
  auto net = makeNet(spec);
  {
    torch::NoGradGuard guard;
    for (auto& b : net->named_buffers())
      if (b.key() == "bn1.running_var") b.value().uniform_(1e5, 4e5);
  }
  net->eval();
  const std::string full = root + "/ltd", half = full + "-half";
  ASSERT_TRUE(saveCheckpoint(full, *net, metaFor(spec, "ltd-big-variance"), false).ok());
  auto packed = runProcess(shellQuote(mocastBinary()) + " pack-checkpoint " + shellQuote(full) +
                           " --out " + shellQuote(half) + " --half");
  ASSERT_EQ(packed.status, 0) << packed.err;
  auto a = loadGcnPredictor(full), b = loadGcnPredictor(half);
  ASSERT_TRUE(a.ok()) << a.error().format();
  ASSERT_TRUE(b.ok()) << "the packed checkpoint must load: " << b.error().format();
  // Still about half the size: only the out-of-range tensor kept float32.
  EXPECT_LT(fs::file_size(half + "/weights.pt") * 1.8, fs::file_size(full + "/weights.pt"));
  std::vector<float> in(size_t(spec.inputN) * spec.nodeCount),
      outA(size_t(spec.outputN) * spec.nodeCount), outB(outA.size());
  for (size_t i = 0; i < in.size(); ++i) in[i] = float(100.0 * std::sin(0.37 * double(i)));
  (*a)->predictNodes(in.data(), 1, outA.data());
  (*b)->predictNodes(in.data(), 1, outB.data());
  double worst = 0;
  for (size_t i = 0; i < outA.size(); ++i) {
    ASSERT_TRUE(std::isfinite(outB[i]));
    worst = std::max(worst, double(std::abs(outA[i] - outB[i])));
  }
  EXPECT_LT(worst, 1.0) << "mm";
}

}  // namespace
}  // namespace mocast::model
