// Graph convolution and the fused BN + activation + dropout (see gcn_ops.h).
//
// [SECTION] fast elementwise helpers (vectorisable tanh, dropout hash)
// [SECTION] forward and backward kernels, one node at a time
// [SECTION] autograd glue
#include "model/gcn_ops.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

#include <ATen/Parallel.h>
#include <oneapi/dnnl/dnnl.h>
#include <torch/autograd.h>

namespace mocast::model {

// [SECTION] fast elementwise helpers ------------------------------------------------------------

namespace {

// exp for |x| <= 20 by 2^k · p(r): a branch-free form the compiler vectorises. The degree-7
// Taylor polynomial on |r| <= ln2/2 is accurate to about 1e-8 relative.
inline float fastExp(float x) {
  const float kLog2e = 1.44269504088896341f;
  const float kLn2Hi = 0.693145751953125f, kLn2Lo = 1.42860682030941723212e-6f;
  // Round to nearest by the 1.5·2^23 trick: plain float arithmetic, so it vectorises.
  const float kRound = 12582912.0f;
  float k = (x * kLog2e + kRound) - kRound;
  float r = x - k * kLn2Hi;
  r = r - k * kLn2Lo;
  float p = 1.0f / 5040.0f;
  p = p * r + 1.0f / 720.0f;
  p = p * r + 1.0f / 120.0f;
  p = p * r + 1.0f / 24.0f;
  p = p * r + 1.0f / 6.0f;
  p = p * r + 0.5f;
  p = p * r + 1.0f;
  p = p * r + 1.0f;
  std::int32_t bits = (std::int32_t(k) + 127) << 23;
  float scale;
  std::memcpy(&scale, &bits, 4);
  return p * scale;
}

inline float fastTanh(float x) {
  float c = std::fmin(std::fmax(x, -9.0f), 9.0f);
  // Near zero, e^2x - 1 cancels; the odd series is exact to float there.
  float c2 = c * c;
  float small = c * (1.0f + c2 * (-1.0f / 3.0f + c2 * (2.0f / 15.0f + c2 * (-17.0f / 315.0f))));
  float e = fastExp(2.0f * c);
  float large = (e - 1.0f) / (e + 1.0f);
  return std::fabs(c) < 0.0625f ? small : large;
}

inline float activate(float z, Activation act, float slope) {
  return act == Activation::Tanh ? fastTanh(z) : (z > 0.0f ? z : z * slope);
}

// A 32-bit integer hash (murmur3 finaliser) of an element index under a seed: keep when below
// the threshold. 32-bit multiplies keep it vectorisable.
inline bool keepElement(std::uint32_t index, std::uint32_t seed, std::uint32_t threshold) {
  std::uint32_t h = index * 0x9E3779B1u ^ seed;
  h ^= h >> 16;
  h *= 0x85EBCA6Bu;
  h ^= h >> 13;
  h *= 0xC2B2AE35u;
  h ^= h >> 16;
  return h < threshold;
}

struct Shape {
  std::int64_t n, b, f;
};

// [SECTION] forward and backward kernels --------------------------------------------------------

struct DropoutMask {
  bool active = false;
  std::uint32_t seed = 0, threshold = 0;
  float scale = 1.0f;  // 1 / (1 - p)
  static DropoutMask make(double p, std::uint64_t seed) {
    DropoutMask m;
    if (p <= 0.0) return m;
    m.active = true;
    m.seed = std::uint32_t(seed ^ (seed >> 32));
    double keep = 1.0 - p;
    m.threshold = std::uint32_t(std::min(4294967295.0, std::floor(keep * 4294967296.0)));
    m.scale = float(1.0 / keep);
    return m;
  }
};

void forwardTrainNode(const float* x, float* y, Shape s, std::int64_t n, const float* gamma,
                      const float* beta, const float* bias, float* runningMean, float* runningVar,
                      float* meanOut, float* invstdOut, const BnActSettings& st,
                      const DropoutMask& mask) {
  const std::int64_t F = s.f, B = s.b;
  std::vector<float> mean(F, 0.0f), var(F, 0.0f), scale(F), shift(F);
  const float* base = x + n * B * F;
  for (std::int64_t b = 0; b < B; ++b) {
    const float* row = base + b * F;
    for (std::int64_t f = 0; f < F; ++f) mean[f] += row[f];
  }
  for (std::int64_t f = 0; f < F; ++f) mean[f] /= float(B);
  for (std::int64_t b = 0; b < B; ++b) {
    const float* row = base + b * F;
    for (std::int64_t f = 0; f < F; ++f) {
      float d = row[f] - mean[f];
      var[f] += d * d;
    }
  }
  const float m = float(st.momentum);
  for (std::int64_t f = 0; f < F; ++f) {
    std::int64_t c = n * F + f;
    float biased = var[f] / float(B);
    float invstd = 1.0f / std::sqrt(biased + float(st.eps));
    meanOut[c] = mean[f];
    invstdOut[c] = invstd;
    runningMean[c] = (1.0f - m) * runningMean[c] + m * (mean[f] + bias[f]);
    runningVar[c] = (1.0f - m) * runningVar[c] + m * (B > 1 ? var[f] / float(B - 1) : biased);
    scale[f] = gamma[c] * invstd;
    shift[f] = beta[c] - mean[f] * scale[f];
  }
  const float slope = float(st.slope);
  for (std::int64_t b = 0; b < B; ++b) {
    const float* row = base + b * F;
    float* out = y + (n * B + b) * F;
    std::uint32_t first = std::uint32_t((n * B + b) * F);
    if (st.activation == Activation::Tanh) {
      for (std::int64_t f = 0; f < F; ++f) out[f] = fastTanh(row[f] * scale[f] + shift[f]);
    } else {
      for (std::int64_t f = 0; f < F; ++f) {
        float z = row[f] * scale[f] + shift[f];
        out[f] = z > 0.0f ? z : z * slope;
      }
    }
    if (mask.active)
      for (std::int64_t f = 0; f < F; ++f)
        out[f] = keepElement(first + std::uint32_t(f), mask.seed, mask.threshold)
                     ? out[f] * mask.scale
                     : 0.0f;
  }
}

// The per-element pass is templated on the activation and on dropout, and its pointers are
// restrict-qualified, so that it vectorises across features: with a runtime branch and
// possibly aliased accumulators it ran scalar (bench model, the training rows).
template <Activation act, bool masked>
void backwardNodeAs(const float* __restrict x, const float* __restrict y,
                    const float* __restrict gy, float* __restrict gx, Shape s, std::int64_t n,
                    const float* __restrict gamma, const float* __restrict mean,
                    const float* __restrict invstd, float* __restrict gGamma,
                    float* __restrict gBeta, float slope, const DropoutMask& mask) {
  const std::int64_t F = s.f, B = s.b;
  std::vector<float> sumGBuffer(F, 0.0f), sumGXBuffer(F, 0.0f), kBuffer(F);
  float* __restrict sumG = sumGBuffer.data();
  float* __restrict sumGX = sumGXBuffer.data();
  float* __restrict k = kBuffer.data();
  const float* __restrict mu = mean + n * F;
  const float* __restrict is = invstd + n * F;
  const float unscale = masked ? 1.0f / mask.scale : 1.0f;
  for (std::int64_t b = 0; b < B; ++b) {
    const std::int64_t o = (n * B + b) * F;
    const std::uint32_t first = std::uint32_t(o);
    for (std::int64_t f = 0; f < F; ++f) {
      float a = y[o + f] * unscale;  // activation output where kept
      float d = act == Activation::Tanh ? 1.0f - a * a : (a > 0.0f ? 1.0f : slope);
      float g = gy[o + f] * d;
      if (masked)
        g = keepElement(first + std::uint32_t(f), mask.seed, mask.threshold) ? g * mask.scale
                                                                             : 0.0f;
      float xhat = (x[o + f] - mu[f]) * is[f];
      gx[o + f] = g;
      sumG[f] += g;
      sumGX[f] += g * xhat;
    }
  }
  for (std::int64_t f = 0; f < F; ++f) {
    gGamma[n * F + f] = sumGX[f];
    gBeta[n * F + f] = sumG[f];
    k[f] = gamma[n * F + f] * is[f] / float(B);
  }
  for (std::int64_t b = 0; b < B; ++b) {
    const std::int64_t o = (n * B + b) * F;
    for (std::int64_t f = 0; f < F; ++f) {
      float xhat = (x[o + f] - mu[f]) * is[f];
      gx[o + f] = k[f] * (float(B) * gx[o + f] - sumG[f] - xhat * sumGX[f]);
    }
  }
}

void backwardNode(const float* x, const float* y, const float* gy, float* gx, Shape s,
                  std::int64_t n, const float* gamma, const float* mean, const float* invstd,
                  float* gGamma, float* gBeta, const BnActSettings& st, const DropoutMask& mask) {
  const float slope = float(st.slope);
  const bool tanh = st.activation == Activation::Tanh;
  if (tanh && mask.active)
    backwardNodeAs<Activation::Tanh, true>(x, y, gy, gx, s, n, gamma, mean, invstd, gGamma, gBeta,
                                           slope, mask);
  else if (tanh)
    backwardNodeAs<Activation::Tanh, false>(x, y, gy, gx, s, n, gamma, mean, invstd, gGamma, gBeta,
                                            slope, mask);
  else if (mask.active)
    backwardNodeAs<Activation::LeakyRelu, true>(x, y, gy, gx, s, n, gamma, mean, invstd, gGamma,
                                                gBeta, slope, mask);
  else
    backwardNodeAs<Activation::LeakyRelu, false>(x, y, gy, gx, s, n, gamma, mean, invstd, gGamma,
                                                 gBeta, slope, mask);
}

// [SECTION] autograd glue -----------------------------------------------------------------------

// Row-major C = op(A)·op(B) in float32 through oneDNN's JIT GEMM, which has AVX-512 kernels where
// Debian's OpenBLAS runs its Haswell ones (faster on a training step's GEMMs: bench model, the
// training rows), except dA = dY·Sᵀ (a long, thin reduction), where OpenBLAS is faster and
// ATen's mm stays.
void sgemm(bool transA, bool transB, std::int64_t m, std::int64_t n, std::int64_t k, const float* a,
           std::int64_t lda, const float* b, std::int64_t ldb, float* c, std::int64_t ldc) {
  dnnl_status_t status = dnnl_sgemm(transA ? 'T' : 'N', transB ? 'T' : 'N', m, n, k, 1.0f, a, lda,
                                    b, ldb, 0.0f, c, ldc);
  TORCH_CHECK(status == dnnl_success, "dnnl_sgemm failed with status ", int(status));
}

// y = A·(X·W) in float32 with both GEMMs and three of the four backward GEMMs in sgemm.
// x: [N, B, Fin], weight: [Fin, Fout], att: [N, N], all contiguous.
class GraphConvFunction : public torch::autograd::Function<GraphConvFunction> {
 public:
  static torch::Tensor forward(torch::autograd::AutogradContext* ctx, torch::Tensor x,
                               torch::Tensor weight, torch::Tensor att) {
    const std::int64_t n = x.size(0), b = x.size(1), fin = x.size(2), fout = weight.size(1);
    auto support = torch::empty({n, b, fout}, x.options());
    auto y = torch::empty({n, b, fout}, x.options());
    sgemm(false, false, n * b, fout, fin, x.data_ptr<float>(), fin, weight.data_ptr<float>(), fout,
          support.data_ptr<float>(), fout);
    sgemm(false, false, n, b * fout, n, att.data_ptr<float>(), n, support.data_ptr<float>(),
          b * fout, y.data_ptr<float>(), b * fout);
    ctx->save_for_backward({x, weight, att, support});
    return y;
  }

  static torch::autograd::variable_list backward(torch::autograd::AutogradContext* ctx,
                                                 torch::autograd::variable_list grads) {
    auto saved = ctx->get_saved_variables();
    torch::Tensor x = saved[0], weight = saved[1], att = saved[2], support = saved[3];
    torch::Tensor gy = grads[0].contiguous();
    const std::int64_t n = x.size(0), b = x.size(1), fin = x.size(2), fout = weight.size(1);
    torch::Tensor gx, gWeight, gAtt;
    if (ctx->needs_input_grad(2)) gAtt = gy.view({n, b * fout}).mm(support.view({n, b * fout}).t());
    auto gSupport = torch::empty({n, b, fout}, x.options());
    sgemm(true, false, n, b * fout, n, att.data_ptr<float>(), n, gy.data_ptr<float>(), b * fout,
          gSupport.data_ptr<float>(), b * fout);
    if (ctx->needs_input_grad(1)) {
      gWeight = torch::empty({fin, fout}, x.options());
      sgemm(true, false, fin, fout, n * b, x.data_ptr<float>(), fin, gSupport.data_ptr<float>(),
            fout, gWeight.data_ptr<float>(), fout);
    }
    if (ctx->needs_input_grad(0)) {
      gx = torch::empty({n, b, fin}, x.options());
      sgemm(false, true, n * b, fin, fout, gSupport.data_ptr<float>(), fout,
            weight.data_ptr<float>(), fout, gx.data_ptr<float>(), fin);
    }
    return {gx, gWeight, gAtt};
  }
};

class BnActFunction : public torch::autograd::Function<BnActFunction> {
 public:
  static torch::Tensor forward(torch::autograd::AutogradContext* ctx, torch::Tensor x,
                               torch::Tensor gamma, torch::Tensor beta, torch::Tensor bias,
                               torch::Tensor runningMean, torch::Tensor runningVar,
                               std::int64_t activation, double slope, double dropout,
                               double momentum, double eps, std::int64_t seed) {
    BnActSettings st;
    st.activation = Activation(activation);
    st.slope = slope, st.dropout = dropout, st.momentum = momentum, st.eps = eps;
    st.training = true;
    Shape s{x.size(0), x.size(1), x.size(2)};
    auto y = torch::empty_like(x);
    auto mean = torch::empty({s.n * s.f}, x.options());
    auto invstd = torch::empty({s.n * s.f}, x.options());
    DropoutMask mask = DropoutMask::make(dropout, std::uint64_t(seed));
    const float *px = x.data_ptr<float>(), *pg = gamma.data_ptr<float>(),
                *pb = beta.data_ptr<float>(), *pbias = bias.data_ptr<float>();
    float *py = y.data_ptr<float>(), *prm = runningMean.data_ptr<float>(),
          *prv = runningVar.data_ptr<float>(), *pm = mean.data_ptr<float>(),
          *pi = invstd.data_ptr<float>();
    at::parallel_for(0, s.n, 1, [&](std::int64_t lo, std::int64_t hi) {
      for (std::int64_t n = lo; n < hi; ++n)
        forwardTrainNode(px, py, s, n, pg, pb, pbias, prm, prv, pm, pi, st, mask);
    });
    ctx->save_for_backward({x, y, mean, invstd, gamma});
    ctx->saved_data["activation"] = activation;
    ctx->saved_data["slope"] = slope;
    ctx->saved_data["dropout"] = dropout;
    ctx->saved_data["seed"] = seed;
    return y;
  }

  static torch::autograd::variable_list backward(torch::autograd::AutogradContext* ctx,
                                                 torch::autograd::variable_list grads) {
    auto saved = ctx->get_saved_variables();
    torch::Tensor x = saved[0], y = saved[1], mean = saved[2], invstd = saved[3], gamma = saved[4];
    BnActSettings st;
    st.activation = Activation(ctx->saved_data["activation"].toInt());
    st.slope = ctx->saved_data["slope"].toDouble();
    DropoutMask mask = DropoutMask::make(ctx->saved_data["dropout"].toDouble(),
                                         std::uint64_t(ctx->saved_data["seed"].toInt()));
    torch::Tensor gy = grads[0].contiguous();
    Shape s{x.size(0), x.size(1), x.size(2)};
    auto gx = torch::empty_like(x);
    auto gGamma = torch::empty_like(gamma);
    auto gBeta = torch::empty_like(gamma);
    const float *px = x.data_ptr<float>(), *py = y.data_ptr<float>(), *pgy = gy.data_ptr<float>(),
                *pg = gamma.data_ptr<float>(), *pm = mean.data_ptr<float>(),
                *pi = invstd.data_ptr<float>();
    float *pgx = gx.data_ptr<float>(), *pgg = gGamma.data_ptr<float>(),
          *pgb = gBeta.data_ptr<float>();
    at::parallel_for(0, s.n, 1, [&](std::int64_t lo, std::int64_t hi) {
      for (std::int64_t n = lo; n < hi; ++n)
        backwardNode(px, py, pgy, pgx, s, n, pg, pm, pi, pgg, pgb, st, mask);
    });
    // The conv bias cancels in training-mode BN, so its gradient is exactly zero: leave it
    // undefined.
    return {gx,
            gGamma,
            gBeta,
            torch::Tensor(),
            torch::Tensor(),
            torch::Tensor(),
            torch::Tensor(),
            torch::Tensor(),
            torch::Tensor(),
            torch::Tensor(),
            torch::Tensor(),
            torch::Tensor()};
  }
};

}  // namespace

torch::Tensor graphConv(const torch::Tensor& x, const torch::Tensor& weight,
                        const torch::Tensor& att) {
  if (x.scalar_type() == torch::kFloat32 && weight.scalar_type() == torch::kFloat32)
    return GraphConvFunction::apply(x.contiguous(), weight.contiguous(), att.contiguous());
  // ATen's path, for inference on bfloat16 copies where oneDNN has no native bfloat16 matmul
  // (packed_graph_conv.h): x is rounded to bfloat16 too.
  const std::int64_t n = x.size(0), b = x.size(1), fin = x.size(2), fout = weight.size(1);
  torch::Tensor support = x.to(weight.scalar_type()).reshape({n * b, fin}).mm(weight);
  return att.mm(support.view({n, b * fout})).view({n, b, fout});
}

torch::Tensor batchNormActDropout(const torch::Tensor& xIn, const torch::Tensor& bias,
                                  const torch::Tensor& gamma, const torch::Tensor& beta,
                                  torch::Tensor& runningMean, torch::Tensor& runningVar,
                                  torch::Tensor& batchesTracked, const BnActSettings& st) {
  torch::Tensor x = xIn.contiguous();
  if (st.training) {
    {
      torch::NoGradGuard guard;
      batchesTracked.add_(1);
    }
    return BnActFunction::apply(x, gamma, beta, bias, runningMean, runningVar,
                                std::int64_t(st.activation), st.slope, st.dropout, st.momentum,
                                st.eps, std::int64_t(st.seed & 0x7FFFFFFFFFFFFFFFull));
  }
  // Eval mode without a prepared fold (a validation pass, a test): fold now, for this call.
  torch::NoGradGuard guard;
  torch::Tensor scale, shift;
  foldBatchNorm(bias, gamma, beta, runningMean, runningVar, st.eps, scale, shift);
  return foldedBatchNormAct(x, scale, shift, st.activation, st.slope, false);
}

void foldBatchNorm(const torch::Tensor& bias, const torch::Tensor& gamma, const torch::Tensor& beta,
                   const torch::Tensor& runningMean, const torch::Tensor& runningVar, double eps,
                   torch::Tensor& scale, torch::Tensor& shift) {
  torch::NoGradGuard guard;
  const std::int64_t features = bias.size(0), nodes = gamma.size(0) / features;
  scale = gamma.detach() / (runningVar.detach() + float(eps)).sqrt();
  shift = beta.detach() + (bias.detach().repeat({nodes}) - runningMean.detach()) * scale;
  scale = scale.contiguous();
  shift = shift.contiguous();
}

namespace {

// bfloat16 is the top half of a float32: widening is a shift, and narrowing rounds to nearest
// even (the values here are finite). Plain integer arithmetic, so the loops vectorise.
inline float widen(std::uint16_t h) {
  std::uint32_t bits = std::uint32_t(h) << 16;
  float v;
  std::memcpy(&v, &bits, 4);
  return v;
}
inline float widen(float v) {
  return v;
}

inline void narrowTo(float v, float& out) {
  out = v;
}
inline void narrowTo(float v, std::uint16_t& out) {
  std::uint32_t bits;
  std::memcpy(&bits, &v, 4);
  out = std::uint16_t((bits + 0x7FFFu + ((bits >> 16) & 1u)) >> 16);
}

template <typename In, typename Out, Activation act>
void foldedRows(const In* x, Out* y, std::int64_t yRowStride, const float* scale,
                const float* shift, std::int64_t B, std::int64_t F, std::int64_t lo,
                std::int64_t hi, float slope) {
  for (std::int64_t r = lo; r < hi; ++r) {
    const In* row = x + r * F;
    const float* sc = scale + (r / B) * F;
    const float* sh = shift + (r / B) * F;
    Out* out = y + r * yRowStride;
    for (std::int64_t f = 0; f < F; ++f)
      narrowTo(activate(widen(row[f]) * sc[f] + sh[f], act, slope), out[f]);
  }
}

// Elements per thread's chunk: a batch-1 layer (~17k elements, a few µs) stays on one thread,
// where waking a second one costs more than it saves (measured at batch 1 with 2 threads).
constexpr std::int64_t kFoldedGrainElements = 1 << 18;

template <typename In, typename Out>
void foldedKernel(const torch::Tensor& x, torch::Tensor& y, const torch::Tensor& scale,
                  const torch::Tensor& shift, Activation activation, float slope) {
  const std::int64_t N = x.size(0), B = x.size(1), F = x.size(2);
  const In* px = static_cast<const In*>(x.data_ptr());
  Out* py = static_cast<Out*>(y.data_ptr());
  const std::int64_t yRowStride = y.stride(1);
  const float *ps = scale.data_ptr<float>(), *pt = shift.data_ptr<float>();
  at::parallel_for(0, N * B, std::max<std::int64_t>(1, kFoldedGrainElements / F),
                   [&](std::int64_t lo, std::int64_t hi) {
                     if (activation == Activation::Tanh)
                       foldedRows<In, Out, Activation::Tanh>(px, py, yRowStride, ps, pt, B, F, lo,
                                                             hi, slope);
                     else
                       foldedRows<In, Out, Activation::LeakyRelu>(px, py, yRowStride, ps, pt, B, F,
                                                                  lo, hi, slope);
                   });
}

}  // namespace

torch::Tensor foldedBatchNormAct(const torch::Tensor& xIn, const torch::Tensor& scale,
                                 const torch::Tensor& shift, Activation activation, double slope,
                                 bool bfloat16Output, const torch::Tensor& into) {
  torch::Tensor x = xIn.contiguous();
  const bool bf16In = x.scalar_type() == torch::kBFloat16;
  const auto outType = bfloat16Output ? torch::kBFloat16 : torch::kFloat32;
  torch::Tensor y = into.defined() ? into : torch::empty(x.sizes(), x.options().dtype(outType));
  TORCH_CHECK(y.sizes() == x.sizes() && y.scalar_type() == outType && y.stride(2) == 1 &&
                  y.stride(0) == y.size(1) * y.stride(1),
              "foldedBatchNormAct: the destination must be [N, B, F] rows of the output dtype");
  const float leak = float(slope);
  if (bf16In && bfloat16Output)
    foldedKernel<std::uint16_t, std::uint16_t>(x, y, scale, shift, activation, leak);
  else if (bf16In)
    foldedKernel<std::uint16_t, float>(x, y, scale, shift, activation, leak);
  else if (bfloat16Output)
    foldedKernel<float, std::uint16_t>(x, y, scale, shift, activation, leak);
  else
    foldedKernel<float, float>(x, y, scale, shift, activation, leak);
  return y;
}

}  // namespace mocast::model
