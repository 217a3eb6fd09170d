// The graph convolution A·(X·W) on oneDNN against LibTorch's own ops in float64, on the
// committed Dense-GCN CMU checkpoint's weights and real CMU windows: the training op (forward
// and all three gradients) and the packed inference op in float32 and bfloat16, at several
// batch sizes, with Dense-GCN's row-strided inputs, and after its plans are reused.
#include <cstdio>

#include <gtest/gtest.h>
#include <torch/torch.h>

#include "model/gcn_ops.h"
#include "model/gcn_predictor.h"
#include "model/packed_graph_conv.h"
#include "model/precision.h"
#include "torch_test_util.h"

namespace mocast::model {
namespace {

using namespace mocast::testing;

struct Layer {
  torch::Tensor weight, att;
};

class GraphConvOnCommittedWeights : public ::testing::Test {
 protected:
  void SetUp() override {
    auto predictor = loadGcnPredictor(sourceDir() + "/assets/checkpoints/dense-cmu-3d-10-25");
    ASSERT_TRUE(predictor.ok()) << predictor.error().format();
    spec_ = (*predictor)->info().spec;
    for (const auto& p : (*predictor)->net().named_parameters()) params_[p.key()] = p.value();
    dct_ = DctBasis::make(spec_.seqLen(), spec_.dctN);
  }
  Layer layer(const std::string& name) {
    return {params_.at(name + ".weight").detach().clone(),
            params_.at(name + ".att").detach().clone()};
  }
  // Real input features: the DCT coefficients of `batch` CMU training windows [N, B, dct_n],
  // and the first layer's output on them, scaled to unit spread [N, B, 256].
  torch::Tensor coefficients(int batch, unsigned seed) {
    torch::Tensor windows = cmuTrainWindows(batch, spec_.seqLen(), seed);
    return toCoefficients(
        padObserved(windows.slice(1, 0, spec_.inputN), spec_.outputN, spec_.padding), dct_);
  }
  torch::Tensor hidden(int batch, unsigned seed) {
    torch::Tensor h = referenceFloat64(coefficients(batch, seed), layer("gc_in")).to(torch::kFloat);
    return (h / h.std()).contiguous();
  }
  static torch::Tensor referenceFloat64(const torch::Tensor& x, const Layer& l) {
    const int64_t n = x.size(0), b = x.size(1), fin = x.size(2), fout = l.weight.size(1);
    torch::Tensor support =
        x.to(torch::kDouble).reshape({n * b, fin}).mm(l.weight.to(torch::kDouble));
    return l.att.to(torch::kDouble).mm(support.view({n, b * fout})).view({n, b, fout});
  }
  static double relativeError(const torch::Tensor& got, const torch::Tensor& want) {
    return maxAbsDiff(got.to(torch::kDouble), want) / maxAbs(want);
  }

  ModelSpec spec_;
  std::map<std::string, torch::Tensor> params_;
  DctBasis dct_;
};

TEST_F(GraphConvOnCommittedWeights, TrainingForwardAndGradientsMatchLibTorchAutograd) {
  torch::manual_seed(5);
  for (const char* name : {"gc_in", "blocks.0.gc1"}) {
    Layer l = layer(name);
    torch::Tensor input = std::string(name) == "gc_in" ? coefficients(16, 3) : hidden(16, 3);
    auto x = input.clone().requires_grad_();
    auto w = l.weight.clone().requires_grad_();
    auto a = l.att.clone().requires_grad_();
    torch::Tensor y = graphConv(x, w, a);
    torch::Tensor upstream = torch::randn(y.sizes(), torch::TensorOptions().dtype(torch::kFloat));
    (y * upstream).sum().backward();

    auto x64 = input.to(torch::kDouble).requires_grad_();
    auto w64 = l.weight.to(torch::kDouble).requires_grad_();
    auto a64 = l.att.to(torch::kDouble).requires_grad_();
    torch::Tensor y64 = referenceFloat64(x64, {w64, a64});
    (y64 * upstream.to(torch::kDouble)).sum().backward();

    const double ey = relativeError(y, y64), ex = relativeError(x.grad(), x64.grad()),
                 ew = relativeError(w.grad(), w64.grad()), ea = relativeError(a.grad(), a64.grad());
    std::printf("[ measured ] %s, batch 16: relative error y %.1e, dX %.1e, dW %.1e, dA %.1e\n",
                name, ey, ex, ew, ea);
    EXPECT_LT(ey, 1e-5);
    EXPECT_LT(ex, 1e-5);
    EXPECT_LT(ew, 1e-5);
    EXPECT_LT(ea, 1e-5);
  }
}

TEST_F(GraphConvOnCommittedWeights, PackedFloat32MatchesFloat64AtEveryBatchAndRowStride) {
  torch::NoGradGuard guard;
  Layer l = layer("blocks.0.gc1");
  auto packed = PackedGraphConv::make(l.weight, l.att, Precision::Float32);
  if (!packed) GTEST_SKIP() << "oneDNN has no native float32 matmul on this CPU";
  for (int batch : {1, 7, 32}) {
    torch::Tensor x = hidden(batch, 10 + batch);
    EXPECT_LT(relativeError(packed->apply(x), referenceFloat64(x, l)), 1e-5) << "batch " << batch;
    // Dense-GCN reads a block's input as the first columns of a wider feature buffer.
    torch::Tensor wide = torch::zeros({x.size(0), batch, x.size(2) + 96});
    wide.narrow(2, 0, x.size(2)).copy_(x);
    torch::Tensor strided = wide.narrow(2, 0, x.size(2));
    EXPECT_EQ(strided.stride(1), x.size(2) + 96);
    EXPECT_LT(relativeError(packed->apply(strided), referenceFloat64(x, l)), 1e-5)
        << "batch " << batch << ", strided";
  }
  // A plan made earlier gives the same result again, bit for bit.
  torch::Tensor x = hidden(1, 11);
  EXPECT_TRUE(torch::equal(packed->apply(x), packed->apply(x.clone())));
}

TEST_F(GraphConvOnCommittedWeights, PackedBfloat16IsAsCloseAsLibTorchsBfloat16) {
  torch::NoGradGuard guard;
  Layer l = layer("blocks.0.gc1");
  auto packed = PackedGraphConv::make(l.weight, l.att, Precision::BFloat16);
  if (!packed) GTEST_SKIP() << "oneDNN has no native bfloat16 matmul on this CPU";
  for (int batch : {1, 32}) {
    torch::Tensor x = hidden(batch, 20 + batch);
    torch::Tensor want = referenceFloat64(x, l);
    torch::Tensor aten = graphConv(x, l.weight.to(torch::kBFloat16), l.att.to(torch::kBFloat16));
    const double ours = relativeError(packed->apply(x), want),
                 theirs = relativeError(aten.to(torch::kFloat), want);
    std::printf("[ measured ] bfloat16, batch %d: relative error oneDNN packed %.2e, ATen %.2e\n",
                batch, ours, theirs);
    EXPECT_GT(ours, 0.0);  // it does round: the bfloat16 primitives ran
    EXPECT_LT(ours, 1.5 * theirs + 1e-6);
  }
}

}  // namespace
}  // namespace mocast::model
