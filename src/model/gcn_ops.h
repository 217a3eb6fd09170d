// The two operations every GCN layer is made of, written for mocast's node-major layout
// [N nodes, B batch, F features], in which both matrix products of a graph convolution are
// single GEMMs with no copies (models.md §1.2: y = A·(X·W) + b):
//  - graphConv: A·(X·W), through torch autograd;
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
};

// x: [N, B, Fin], weight: [Fin, Fout], att: [N, N] → [N, B, Fout] (no bias).
torch::Tensor graphConv(const torch::Tensor& x, const torch::Tensor& weight,
                        const torch::Tensor& att);

// x: [N, B, F] (a graphConv output), bias: [F] (the graph conv's bias), gamma/beta/running*: [N·F].
// In training, running statistics are updated in place and `batchesTracked` is incremented.
torch::Tensor batchNormActDropout(const torch::Tensor& x, const torch::Tensor& bias,
                                  const torch::Tensor& gamma, const torch::Tensor& beta,
                                  torch::Tensor& runningMean, torch::Tensor& runningVar,
                                  torch::Tensor& batchesTracked, const BnActSettings& settings);

}  // namespace mocast::model
