// LibTorch modules for LearnTraj's GCN (LtdGcn) and Dense-GCN (DenseGcn). Parameter and buffer
// names equal PyTorch's state_dict keys, so weights move both ways:
//
//   LtdGcn (docs/models.md §1):   gc1.{weight,att,bias}  bn1.{weight,bias,running_mean,running_var,
//                            num_batches_tracked}  gcbs.{i}.gc1/bn1/gc2/bn2.*  gc7.*
//   DenseGcn (docs/models.md §2): gc_in.*  bn_in.*  blocks.{l}.gc1/bn1/gc2/bn2.*  gc_out.*
//
// Both take and return DCT coefficients in mocast's node-major layout [N, B, dct_n]; the global
// residual (+ input) is inside forward().
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include <torch/nn/module.h>
#include <torch/nn/modules/container/modulelist.h>

#include "model/gcn_ops.h"
#include "model/model_spec.h"
#include "model/packed_graph_conv.h"
#include "model/precision.h"

namespace mocast::model {

struct GraphConvolutionImpl : torch::nn::Module {
  GraphConvolutionImpl(int64_t in, int64_t out, int64_t nodes);
  torch::Tensor weight, att, bias;
  void resetParameters();
  // A·(X·W), without the bias (which the following BN, or the output layer, adds). Prepared
  // inference runs the GEMMs on oneDNN's packed copies (float32 out), or where oneDNN has no
  // native matmul for the precision, through ATen on plain copies (bfloat16 out in bfloat16).
  torch::Tensor product(const torch::Tensor& x) const;
  // Makes (on) or drops the copies of weight and att that inference in `precision` (resolved)
  // uses. They are not parameters: the state dict and training never see them.
  void prepareForInference(bool on, Precision precision);

 private:
  torch::Tensor weightBf16_, attBf16_;
  std::shared_ptr<PackedGraphConv> packed_;
};
TORCH_MODULE(GraphConvolution);

// BatchNorm1d over the flattened N·F vector, one channel per (node, feature).
struct BatchNormFlatImpl : torch::nn::Module {
  explicit BatchNormFlatImpl(int64_t channels);
  torch::Tensor weight, bias, running_mean, running_var, num_batches_tracked;
  // Eval-mode BN + the conv bias folded into one scale and shift per channel (gcn_ops.h), made
  // by GcnNet::prepareForInference; undefined otherwise. Not parameters.
  torch::Tensor foldedScale, foldedShift;
};
TORCH_MODULE(BatchNormFlat);

// Graph conv → BN (+ conv bias) → activation → dropout, through the fused op. Prepared
// inference may write the result into `into` (see foldedBatchNormAct); otherwise it is copied
// there.
torch::Tensor convBnAct(const GraphConvolution& gc, BatchNormFlat& bn, const torch::Tensor& x,
                        BnActSettings settings, std::uint64_t seed, const torch::Tensor& into = {});

// Per-step dropout seeds: each layer of each training step gets its own.
struct DropoutSeeds {
  std::uint64_t step = 0;
  std::uint64_t next() { return step = step * 6364136223846793005ull + 1442695040888963407ull; }
};

class GcnNet : public torch::nn::Module {
 public:
  virtual torch::Tensor forward(const torch::Tensor& dctNodeMajor) = 0;
  // Takes what inference reuses on every call from the current weights: each BN folded with its
  // conv bias, and the graph convolutions' weights packed for oneDNN in the precision's dtype
  // (precision.h; Auto is resolved here). Call it again after the weights change; train(true)
  // drops it all, so training and its validation passes always see the live parameters.
  void prepareForInference(Precision precision);
  Precision inferencePrecision() const { return precision_; }
  void train(bool on = true) override;
  DropoutSeeds seeds;

 protected:
  // Folds (true) or drops (false) every BN of the net with the bias of the conv before it.
  virtual void foldBatchNorms(bool on) = 0;

 private:
  // Makes (true) or drops (false) the graph convolutions' copies for precision_ and the BN folds.
  void applyPreparation(bool on);
  Precision precision_ = Precision::Float32;
};

// Makes (on) or drops bn's folded scale and shift from its running statistics and gc's bias.
void foldConvBatchNorm(const GraphConvolution& gc, BatchNormFlat& bn, bool on);

struct GcBlockImpl : torch::nn::Module {
  GcBlockImpl(int64_t features, int64_t nodes);
  GraphConvolution gc1{nullptr}, gc2{nullptr};
  BatchNormFlat bn1{nullptr}, bn2{nullptr};
};
TORCH_MODULE(GcBlock);

class LtdGcn : public GcnNet {
 public:
  explicit LtdGcn(const ModelSpec& spec);
  torch::Tensor forward(const torch::Tensor& x) override;

 protected:
  void foldBatchNorms(bool on) override;

 private:
  ModelSpec spec_;
  GraphConvolution gc1_{nullptr}, gc7_{nullptr};
  BatchNormFlat bn1_{nullptr};
  torch::nn::ModuleList gcbs_;
};

struct DenseBlockImpl : torch::nn::Module {
  DenseBlockImpl(int64_t in, int64_t mid, int64_t out, int64_t nodes);
  GraphConvolution gc1{nullptr}, gc2{nullptr};
  BatchNormFlat bn1{nullptr}, bn2{nullptr};
};
TORCH_MODULE(DenseBlock);

class DenseGcn : public GcnNet {
 public:
  explicit DenseGcn(const ModelSpec& spec);
  torch::Tensor forward(const torch::Tensor& x) override;

 protected:
  void foldBatchNorms(bool on) override;

 private:
  // Inference (eval mode, no autograd) without the growing concatenations (see the .cpp).
  torch::Tensor forwardInference(const torch::Tensor& x, const BnActSettings& st);

  ModelSpec spec_;
  GraphConvolution gcIn_{nullptr}, gcOut_{nullptr};
  BatchNormFlat bnIn_{nullptr};
  torch::nn::ModuleList blocks_;
};

std::shared_ptr<GcnNet> makeNet(const ModelSpec& spec);

}  // namespace mocast::model
