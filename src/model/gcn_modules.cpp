// LtdGcn and DenseGcn (see gcn_modules.h).
#include "model/gcn_modules.h"

#include <cmath>

#include <torch/torch.h>

namespace mocast::model {

GraphConvolutionImpl::GraphConvolutionImpl(int64_t in, int64_t out, int64_t nodes) {
  weight = register_parameter("weight", torch::empty({in, out}));
  att = register_parameter("att", torch::empty({nodes, nodes}));
  bias = register_parameter("bias", torch::empty({out}));
  resetParameters();
}

void GraphConvolutionImpl::resetParameters() {
  // LTD: every tensor from U(-1/sqrt(out), 1/sqrt(out)), the adjacency included.
  torch::NoGradGuard guard;
  double stdv = 1.0 / std::sqrt(double(weight.size(1)));
  weight.uniform_(-stdv, stdv);
  att.uniform_(-stdv, stdv);
  bias.uniform_(-stdv, stdv);
}

torch::Tensor GraphConvolutionImpl::product(const torch::Tensor& x) const {
  if (!is_training() && !torch::GradMode::is_enabled()) {
    if (packed_) return packed_->apply(x);
    if (weightBf16_.defined()) return graphConv(x, weightBf16_, attBf16_);
  }
  return graphConv(x, weight, att);
}

void GraphConvolutionImpl::prepareForInference(bool on, Precision precision) {
  torch::NoGradGuard guard;
  packed_ = on ? PackedGraphConv::make(weight, att, precision) : nullptr;
  const bool atenBf16 = on && !packed_ && precision == Precision::BFloat16;
  weightBf16_ = atenBf16 ? weight.detach().to(torch::kBFloat16).contiguous() : torch::Tensor();
  attBf16_ = atenBf16 ? att.detach().to(torch::kBFloat16).contiguous() : torch::Tensor();
}

void GcnNet::prepareForInference(Precision precision) {
  precision_ = resolvePrecision(precision);
  applyPreparation(true);
}

void GcnNet::train(bool on) {
  torch::nn::Module::train(on);
  if (!on) return;
  precision_ = Precision::Float32;
  applyPreparation(false);
}

void GcnNet::applyPreparation(bool on) {
  for (const auto& m : modules(/*include_self=*/false))
    if (auto* gc = m->as<GraphConvolutionImpl>()) gc->prepareForInference(on, precision_);
  foldBatchNorms(on);
}

BatchNormFlatImpl::BatchNormFlatImpl(int64_t channels) {
  weight = register_parameter("weight", torch::ones({channels}));
  bias = register_parameter("bias", torch::zeros({channels}));
  running_mean = register_buffer("running_mean", torch::zeros({channels}));
  running_var = register_buffer("running_var", torch::ones({channels}));
  num_batches_tracked = register_buffer("num_batches_tracked", torch::zeros({}, torch::kLong));
}

void foldConvBatchNorm(const GraphConvolution& gc, BatchNormFlat& bn, bool on) {
  if (!on) {
    bn->foldedScale = bn->foldedShift = torch::Tensor();
    return;
  }
  foldBatchNorm(gc->bias, bn->weight, bn->bias, bn->running_mean, bn->running_var,
                BnActSettings{}.eps, bn->foldedScale, bn->foldedShift);
}

torch::Tensor convBnAct(const GraphConvolution& gc, BatchNormFlat& bn, const torch::Tensor& x,
                        BnActSettings settings, std::uint64_t seed, const torch::Tensor& into) {
  if (bn->foldedScale.defined() && !settings.training && !torch::GradMode::is_enabled())
    return foldedBatchNormAct(gc->product(x), bn->foldedScale, bn->foldedShift, settings.activation,
                              settings.slope, settings.bfloat16Output, into);
  settings.seed = seed;
  torch::Tensor y =
      batchNormActDropout(gc->product(x), gc->bias, bn->weight, bn->bias, bn->running_mean,
                          bn->running_var, bn->num_batches_tracked, settings);
  return into.defined() ? into.copy_(y) : y;
}

GcBlockImpl::GcBlockImpl(int64_t features, int64_t nodes) {
  gc1 = register_module("gc1", GraphConvolution(features, features, nodes));
  bn1 = register_module("bn1", BatchNormFlat(nodes * features));
  gc2 = register_module("gc2", GraphConvolution(features, features, nodes));
  bn2 = register_module("bn2", BatchNormFlat(nodes * features));
}

LtdGcn::LtdGcn(const ModelSpec& spec) : spec_(spec) {
  const int64_t n = spec.nodeCount, h = spec.hidden;
  gc1_ = register_module("gc1", GraphConvolution(spec.dctN, h, n));
  bn1_ = register_module("bn1", BatchNormFlat(n * h));
  gcbs_ = register_module("gcbs", torch::nn::ModuleList());
  for (int i = 0; i < spec.numStage; ++i) gcbs_->push_back(GcBlock(h, n));
  gc7_ = register_module("gc7", GraphConvolution(h, spec.dctN, n));
}

namespace {

// Both architectures' blocks are gc1 → bn1 → gc2 → bn2.
template <typename Block>
void foldBlocks(const torch::nn::ModuleList& blocks, bool on) {
  for (const auto& m : *blocks) {
    auto* block = m->as<Block>();
    foldConvBatchNorm(block->gc1, block->bn1, on);
    foldConvBatchNorm(block->gc2, block->bn2, on);
  }
}

}  // namespace

void LtdGcn::foldBatchNorms(bool on) {
  foldConvBatchNorm(gc1_, bn1_, on);
  foldBlocks<GcBlockImpl>(gcbs_, on);
}

torch::Tensor LtdGcn::forward(const torch::Tensor& x) {
  BnActSettings st;
  st.activation = Activation::Tanh;
  st.dropout = is_training() ? spec_.dropout : 0.0;
  st.training = is_training();
  torch::Tensor y = convBnAct(gc1_, bn1_, x, st, seeds.next());
  // A block's inner features feed only its second GEMM; the residual stream stays float32.
  BnActSettings inner = st;
  inner.bfloat16Output = inferencePrecision() == Precision::BFloat16;  // never while training
  for (const auto& m : *gcbs_) {
    auto* block = m->as<GcBlockImpl>();
    torch::Tensor z = convBnAct(block->gc1, block->bn1, y, inner, seeds.next());
    z = convBnAct(block->gc2, block->bn2, z, st, seeds.next());
    y = z + y;
  }
  return gc7_->product(y) + gc7_->bias + x;
}

DenseBlockImpl::DenseBlockImpl(int64_t in, int64_t mid, int64_t out, int64_t nodes) {
  gc1 = register_module("gc1", GraphConvolution(in, mid, nodes));
  bn1 = register_module("bn1", BatchNormFlat(nodes * mid));
  gc2 = register_module("gc2", GraphConvolution(mid, out, nodes));
  bn2 = register_module("bn2", BatchNormFlat(nodes * out));
}

DenseGcn::DenseGcn(const ModelSpec& spec) : spec_(spec) {
  const int64_t n = spec.nodeCount;
  gcIn_ = register_module("gc_in", GraphConvolution(spec.dctN, spec.hidden, n));
  bnIn_ = register_module("bn_in", BatchNormFlat(n * spec.hidden));
  blocks_ = register_module("blocks", torch::nn::ModuleList());
  int64_t width = spec.hidden;
  for (int l = 0; l < spec.numStage; ++l) {
    int64_t mid = spec.firstLayer == DenseFirstLayer::Keep ? width : spec.growth;
    blocks_->push_back(DenseBlock(width, mid, spec.growth, n));
    width += spec.growth;
  }
  gcOut_ = register_module("gc_out", GraphConvolution(width, spec.dctN, n));
}

void DenseGcn::foldBatchNorms(bool on) {
  foldConvBatchNorm(gcIn_, bnIn_, on);
  foldBlocks<DenseBlockImpl>(blocks_, on);
}

torch::Tensor DenseGcn::forward(const torch::Tensor& x) {
  BnActSettings st;
  st.activation = Activation::LeakyRelu;
  st.slope = spec_.leakySlope;
  st.dropout = is_training() ? spec_.dropout : 0.0;
  st.training = is_training();
  if (!is_training() && !torch::GradMode::is_enabled()) return forwardInference(x, st);
  std::vector<torch::Tensor> features{convBnAct(gcIn_, bnIn_, x, st, seeds.next())};
  for (const auto& m : *blocks_) {
    auto* block = m->as<DenseBlockImpl>();
    torch::Tensor in = features.size() == 1 ? features[0] : torch::cat(features, 2);
    torch::Tensor z = convBnAct(block->gc1, block->bn1, in, st, seeds.next());
    features.push_back(convBnAct(block->gc2, block->bn2, z, st, seeds.next()));
  }
  return gcOut_->product(torch::cat(features, 2)) + gcOut_->bias + x;
}

// Every block's input is the concatenation of all features so far, so concatenating anew each
// block copies O(blocks²) features. Here each block writes its features once into one
// [N, B, total] tensor, and the next graph convolution reads its first `width` features in place:
// a row-strided matrix, which BLAS takes as it is. Autograd cannot use this (later writes would
// change tensors saved for the backward pass), so training concatenates.
torch::Tensor DenseGcn::forwardInference(const torch::Tensor& x, const BnActSettings& st) {
  const int64_t n = x.size(0), b = x.size(1);
  const int64_t total = spec_.hidden + int64_t(spec_.numStage) * spec_.growth;
  // In bfloat16 the features only ever feed GEMMs, so they are stored rounded already.
  const bool bf16 = inferencePrecision() == Precision::BFloat16;
  torch::Tensor features =
      torch::empty({n, b, total}, x.options().dtype(bf16 ? torch::kBFloat16 : torch::kFloat32));
  BnActSettings out = st;
  out.bfloat16Output = bf16;
  convBnAct(gcIn_, bnIn_, x, out, seeds.next(), features.narrow(2, 0, spec_.hidden));
  int64_t width = spec_.hidden;
  for (const auto& m : *blocks_) {
    auto* block = m->as<DenseBlockImpl>();
    torch::Tensor z =
        convBnAct(block->gc1, block->bn1, features.narrow(2, 0, width), out, seeds.next());
    convBnAct(block->gc2, block->bn2, z, out, seeds.next(),
              features.narrow(2, width, spec_.growth));
    width += spec_.growth;
  }
  return gcOut_->product(features) + gcOut_->bias + x;
}

std::shared_ptr<GcnNet> makeNet(const ModelSpec& spec) {
  if (spec.arch == Arch::Dense) return std::make_shared<DenseGcn>(spec);
  return std::make_shared<LtdGcn>(spec);
}

}  // namespace mocast::model
