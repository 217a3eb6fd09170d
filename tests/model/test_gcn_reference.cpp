// LtdGcn and DenseGcn against an independent PyTorch implementation of docs/models.md
// (tests/reference/gcn_reference.py: standard [B, N, F] layout, nn.BatchNorm1d(N·F)), on real
// windows: learnable parameter counts; the eval-mode forward; the whole GcnPredictor (padding,
// DCT, net, IDCT) against LTD's get_dct_matrix pipeline; and training mode with dropout 0 (batch
// statistics, running-statistic updates, gradients of LTD's loss). Cases: LTD H3.6M 10→10, LTD
// CMU 10→25, Dense-GCN bottleneck (the default) and keep.
#include <cstdio>
#include <set>

#include <gtest/gtest.h>

#include "torch_test_util.h"

namespace mocast::model {
namespace {

using namespace mocast::testing;

struct ReferenceCase {
  std::string dir;
  nlohmann::json json;
  ModelSpec spec;
  StateDict weights;
  std::map<std::string, TensorData> expected;
};

ReferenceCase loadCase(const std::string& name) {
  ReferenceCase c;
  c.dir = gcnFixtures() + "/cases/" + name;
  c.json = nlohmann::json::parse(readText(c.dir + "/spec.json"), nullptr, false);
  EXPECT_FALSE(c.json.is_discarded()) << c.dir;
  if (c.json.is_discarded()) return c;
  c.spec = specFromJson(c.json);
  auto w = readStateDict(c.dir + "/state_dict.pt");
  EXPECT_TRUE(w.ok()) << (w.ok() ? "" : w.error().format());
  if (w.ok()) c.weights = std::move(*w);
  c.expected = readTensors(c.dir + "/expected.pt");
  return c;
}

std::shared_ptr<GcnNet> loadedNet(const ReferenceCase& c) {
  auto net = makeNet(c.spec);
  Status s = applyStateDict(*net, c.weights, c.dir + "/state_dict.pt");
  EXPECT_TRUE(s.ok()) << (s.ok() ? "" : s.error().format());
  return net;
}

TEST(GcnParameterCounts, EqualPyTorchNumelAndTheArithmetic) {
  nlohmann::json counts =
      nlohmann::json::parse(readText(gcnFixtures() + "/counts.json"), nullptr, false);
  ASSERT_FALSE(counts.is_discarded());
  ASSERT_GE(counts.size(), 10u);
  for (const auto& [name, entry] : counts.items()) {
    ModelSpec spec = specFromJson(entry);
    long long pytorch = entry["learnable"];
    EXPECT_EQ(parameterCount(spec), pytorch) << name;
    if (pytorch > 20'000'000)
      continue;  // the full-width keep reading: arithmetic only (51 M floats)
    auto net = makeNet(spec);
    EXPECT_EQ(numelOfParameters(*net), pytorch) << name;
  }
  // docs/models.md §1.6 (derived by hand in test_model_spec.cpp).
  EXPECT_EQ(counts["ltd-h36m-dct15"]["learnable"], 2545015);
  EXPECT_EQ(counts["ltd-h36m-dct30"]["learnable"], 2552710);
  EXPECT_EQ(counts["ltd-cmu-dct30"]["learnable"], 2700904);
}

class GcnAgainstPyTorch : public ::testing::TestWithParam<std::string> {};

TEST_P(GcnAgainstPyTorch, StateDictNamesAndCountMatch) {
  ReferenceCase c = loadCase(GetParam());
  auto net = makeNet(c.spec);
  std::set<std::string> mine, theirs;
  for (const auto& p : net->named_parameters()) mine.insert(p.key());
  for (const auto& b : net->named_buffers()) mine.insert(b.key());
  for (const auto& t : c.weights.tensors) theirs.insert(t.name);
  EXPECT_EQ(mine, theirs);
  EXPECT_EQ(c.weights.layout, "dict");
  EXPECT_EQ(numelOfParameters(*net), (long long)(c.expected.at("param_count").values.at(0)));
  EXPECT_EQ(parameterCount(c.spec), (long long)(c.expected.at("param_count").values.at(0)));
}

TEST_P(GcnAgainstPyTorch, EvalForwardMatches) {
  ReferenceCase c = loadCase(GetParam());
  auto net = loadedNet(c);
  net->eval();
  torch::NoGradGuard guard;
  torch::Tensor x = tensorNamed(c.expected, "input_dct");  // [B, N, dct] of real windows
  torch::Tensor ref = tensorNamed(c.expected, "output_eval");
  torch::Tensor out = batchMajor(net->forward(nodeMajor(x)));
  ASSERT_EQ(out.sizes(), ref.sizes());
  // The output is input + residual, and the input's DCT coefficients of real windows reach
  // several thousand mm, where one float32 ulp is 2.4e-4 to 4.9e-4: an absolute 1e-5 is below
  // the outputs' own resolution. So: 1e-5 of the residual's scale (what the net computes) plus
  // two ulps of the output's scale (the final + x rounding, in either implementation).
  double residualScale = std::max(1.0, maxAbs(ref - x)), outputScale = maxAbs(ref);
  double diff = maxAbsDiff(out, ref);
  std::printf(
      "[ measured ] %s eval forward: max |mocast - PyTorch| = %.3g = %.2f ulp of the output scale "
      "%.0f "
      "(residual scale %.3g)\n",
      GetParam().c_str(), diff, diff / float32Ulp(outputScale), outputScale, residualScale);
  EXPECT_LE(diff, 1e-5 * residualScale + 2 * float32Ulp(outputScale));
}

TEST_P(GcnAgainstPyTorch, PredictorPipelineMatchesLtdDct) {
  ReferenceCase c = loadCase(GetParam());
  GcnPredictor predictor(loadedNet(c), predictorInfo(c.spec, GetParam()));
  torch::Tensor observed = tensorNamed(c.expected, "observed").contiguous();  // [B, inN, N] mm
  torch::Tensor ref = tensorNamed(c.expected, "future_eval");                 // [B, outN, N] mm
  const int batch = int(observed.size(0));
  torch::Tensor future = torch::empty({batch, c.spec.outputN, c.spec.nodeCount});
  predictor.predictNodes(observed.data_ptr<float>(), batch, future.data_ptr<float>());
  double diff = maxAbsDiff(future, ref);
  std::printf(
      "[ measured ] %s predictNodes: max |mocast - PyTorch| = %.3g mm (positions up to %.0f mm)\n",
      GetParam().c_str(), diff, maxAbs(ref));
  EXPECT_LT(diff, 1e-3);  // mm: float32 DCT round trips of ~1000 mm trajectories
  // Not trivially equal to the observation: the net moves the future away from the last frame.
  torch::Tensor last = observed.select(1, c.spec.inputN - 1).unsqueeze(1);
  EXPECT_GT(maxAbs(ref - last), 1.0);
}

// --precision bfloat16 against PyTorch's own mixed precision (torch.autocast on the CPU with
// bfloat16): both are compared with the float32 reference, and mocast's error may not be more than
// 1.5 times autocast's (plus 0.02 mm). It must be nonzero: the bfloat16 path really ran.
TEST_P(GcnAgainstPyTorch, BfloatPredictorIsAsCloseAsPyTorchAutocast) {
  ReferenceCase c = loadCase(GetParam());
  PredictorInfo info = predictorInfo(c.spec, GetParam());
  info.precision = Precision::BFloat16;
  GcnPredictor predictor(loadedNet(c), info);
  EXPECT_EQ(predictor.info().precision, Precision::BFloat16);
  torch::Tensor observed = tensorNamed(c.expected, "observed").contiguous();
  torch::Tensor ref = tensorNamed(c.expected, "future_eval");
  torch::Tensor autocast = tensorNamed(c.expected, "future_bf16");
  const int batch = int(observed.size(0));
  torch::Tensor future = torch::empty({batch, c.spec.outputN, c.spec.nodeCount});
  predictor.predictNodes(observed.data_ptr<float>(), batch, future.data_ptr<float>());
  const double ours = maxAbsDiff(future, ref), theirs = maxAbsDiff(autocast, ref);
  const double oursMean = (future - ref).abs().mean().item<double>(),
               theirsMean = (autocast - ref).abs().mean().item<double>();
  std::printf(
      "[ measured ] %s bfloat16 vs float32 reference: mocast max %.3f mean %.4f mm, PyTorch "
      "autocast max %.3f mean %.4f mm\n",
      GetParam().c_str(), ours, oursMean, theirs, theirsMean);
  EXPECT_GT(ours, 0.0);
  EXPECT_LE(ours, 1.5 * theirs + 0.02);
  EXPECT_LE(oursMean, 1.5 * theirsMean + 0.002);
}

// What inference prepares (folded BNs, bfloat16 weight copies) is dropped by train(true), so a
// training step and its validation pass see the live parameters in float32 again.
TEST_P(GcnAgainstPyTorch, TrainingDropsTheInferencePreparation) {
  ReferenceCase c = loadCase(GetParam());
  auto net = loadedNet(c);
  net->eval();
  net->prepareForInference(Precision::BFloat16);
  EXPECT_EQ(net->inferencePrecision(), Precision::BFloat16);
  torch::NoGradGuard guard;
  torch::Tensor x = nodeMajor(tensorNamed(c.expected, "input_dct"));
  torch::Tensor prepared = net->forward(x);
  net->train();
  net->eval();
  EXPECT_EQ(net->inferencePrecision(), Precision::Float32);
  torch::Tensor plain = net->forward(x);
  auto fresh = loadedNet(c);
  fresh->eval();
  EXPECT_EQ(maxAbsDiff(plain, fresh->forward(x)), 0.0);
  EXPECT_GT(maxAbsDiff(prepared, plain), 0.0);
}

TEST_P(GcnAgainstPyTorch, TrainModeForwardStatisticsAndGradientsMatch) {
  ReferenceCase c = loadCase(GetParam());
  c.spec.dropout = 0.0;
  auto net = loadedNet(c);
  net->train();
  const DctBasis dct = DctBasis::make(c.spec.seqLen(), c.spec.dctN);
  torch::Tensor x = tensorNamed(c.expected, "input_dct");
  torch::Tensor truth = tensorNamed(c.expected, "truth");
  torch::Tensor out = net->forward(nodeMajor(x));
  torch::Tensor ref = tensorNamed(c.expected, "output_train");
  double forwardDiff = maxAbsDiff(batchMajor(out.detach()), ref);
  EXPECT_LE(forwardDiff, 1e-5 * std::max(1.0, maxAbs(ref - x)) + 2 * float32Ulp(maxAbs(ref)));
  auto traj = toTrajectories(out, dct);
  auto loss = (traj - truth).reshape({truth.size(0), truth.size(1), -1, 3}).norm(2, 3).mean();
  double refLoss = c.expected.at("loss_train").values.at(0);
  EXPECT_NEAR(loss.item<double>(), refLoss, 1e-5 * refLoss);
  loss.backward();

  std::map<std::string, torch::Tensor> params;
  for (const auto& p : net->named_parameters()) params[p.key()] = p.value();
  double worstRelative = 0;
  for (const auto& name : c.json["grad_names"]) {
    torch::Tensor g = params.at(name.get<std::string>()).grad();
    ASSERT_TRUE(g.defined()) << name;
    torch::Tensor refGrad = tensorNamed(c.expected, "grad." + name.get<std::string>());
    double rel = maxAbsDiff(g, refGrad) / maxAbs(refGrad);
    worstRelative = std::max(worstRelative, rel);
    EXPECT_LT(rel, 1e-4) << name << " (max |grad| " << maxAbs(refGrad) << ")";
  }
  std::map<std::string, torch::Tensor> buffers;
  for (const auto& b : net->named_buffers()) buffers[b.key()] = b.value();
  double worstStat = 0;
  for (const auto& bn : c.json["bn_names"])
    for (const char* k : {"running_mean", "running_var"}) {
      std::string key = bn.get<std::string>() + "." + k;
      torch::Tensor ref = tensorNamed(c.expected, "after_train." + key);
      double rel = maxAbsDiff(buffers.at(key), ref) / std::max(1.0, maxAbs(ref));
      worstStat = std::max(worstStat, rel);
      EXPECT_LT(rel, 1e-5) << key;
    }
  for (const auto& bn : c.json["bn_names"])
    EXPECT_EQ(buffers.at(bn.get<std::string>() + ".num_batches_tracked").item<long>(),
              (long)c.expected.at("after_train." + bn.get<std::string>() + ".num_batches_tracked")
                  .values.at(0));
  std::printf(
      "[ measured ] %s train mode: forward diff %.3g, loss %.6f vs %.6f, worst gradient rel. diff "
      "%.3g, "
      "running stats rel. diff %.3g\n",
      GetParam().c_str(), forwardDiff, loss.item<double>(), refLoss, worstRelative, worstStat);
}

INSTANTIATE_TEST_SUITE_P(Cases, GcnAgainstPyTorch,
                         ::testing::Values("ltd-h36m-10-10", "ltd-cmu-10-25",
                                           "dense-bottleneck-h36m-10-10", "dense-keep-cmu-10-25"),
                         [](const auto& info) {
                           std::string n = info.param;
                           for (char& ch : n)
                             if (ch == '-') ch = '_';
                           return n;
                         });

}  // namespace
}  // namespace mocast::model
