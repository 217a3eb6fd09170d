// The two operations every GCN layer is made of, written for mocast's node-major layout
// [N nodes, B batch, F features], in which both matrix products of a graph convolution are
// single GEMMs with no copies (docs/models.md §1.2: y = A·(X·W) + b):
//  - graphConv: A·(X·W), a custom autograd function whose float32 GEMMs run in oneDNN;
//  - batchNormActDropout: BN over the N·F channels + bias + tanh or LeakyReLU + dropout, fused
//    into one custom autograd function (two passes forward, two backward). The dropout mask is a
//    counter-based hash of (seed, element), so it needs no storage and is the same for any
//    thread count.
#pragma once

#include <cstdint>

#include <torch/types.h>

namespace mocast::model {

enum class Activation { Tanh, LeakyRelu };

struct BnActSettings {
  Activation activation = Activation::Tanh;
  double slope = 0.01;    // LeakyReLU negative slope
  double dropout = 0.0;   // drop probability (training only)
  double momentum = 0.1;  // running statistics, as PyTorch's BatchNorm1d
  double eps = 1e-5;
  bool training = false;
  std::uint64_t seed = 0;  // dropout mask seed (training only)
  // Inference in bfloat16 only: the output feeds nothing but GEMMs, so it may be bfloat16.
  bool bfloat16Output = false;
};

// x: [N, B, Fin], weight: [Fin, Fout], att: [N, N] → [N, B, Fout] (no bias), in the weights'
// dtype. With bfloat16 copies of weight and att (inference), x is rounded to bfloat16 and both
// GEMMs accumulate in float32.
torch::Tensor graphConv(const torch::Tensor& x, const torch::Tensor& weight,
                        const torch::Tensor& att);

// x: [N, B, F] (a graphConv output), bias: [F] (the graph conv's bias), gamma/beta/running*: [N·F].
// In training, running statistics are updated in place and `batchesTracked` is incremented.
torch::Tensor batchNormActDropout(const torch::Tensor& x, const torch::Tensor& bias,
                                  const torch::Tensor& gamma, const torch::Tensor& beta,
                                  torch::Tensor& runningMean, torch::Tensor& runningVar,
                                  torch::Tensor& batchesTracked, const BnActSettings& settings);

// Eval-mode BN with the conv bias folded into one scale and shift per (node, feature) channel:
// scale = gamma / sqrt(running_var + eps), shift = beta + (bias - running_mean) · scale, both
// [N·F].
void foldBatchNorm(const torch::Tensor& bias, const torch::Tensor& gamma, const torch::Tensor& beta,
                   const torch::Tensor& runningMean, const torch::Tensor& runningVar, double eps,
                   torch::Tensor& scale, torch::Tensor& shift);

// Inference only: activation(x · scale + shift) per channel, x: [N, B, F] float32 or bfloat16
// (arithmetic in float32); the result is float32, or bfloat16 where only GEMMs read it. It is
// written into `into` where that is given: an [N, B, F] view of that dtype whose rows may be
// strided (a slice of Dense-GCN's feature buffer).
torch::Tensor foldedBatchNormAct(const torch::Tensor& x, const torch::Tensor& scale,
                                 const torch::Tensor& shift, Activation activation, double slope,
                                 bool bfloat16Output, const torch::Tensor& into = {});

}  // namespace mocast::model
