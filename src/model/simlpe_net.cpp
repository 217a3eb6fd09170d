// siMLPe's packed inference (see simlpe_net.h). A window lives as T rows (time) of the F
// features, padded to whole vectors, so that every stage is one shape of product: rows of a small
// scalar matrix times a panel of vector rows, with the layer norm over the features of a row done
// while its sums are still in registers (docs/models.md §12.6).
#include "model/simlpe_net.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdlib>
#include <cstring>

#include "model/dct.h"

namespace mocast::model {

namespace {

constexpr int kLanes = 16;
constexpr int kMaxVectors = 8;  // features ≤ 128
using v16 = float __attribute__((vector_size(64)));
using v8 = float __attribute__((vector_size(32)));
using v4 = float __attribute__((vector_size(16)));

float sumOf(v16 v) {
  v8 a = __builtin_shufflevector(v, v, 0, 1, 2, 3, 4, 5, 6, 7) +
         __builtin_shufflevector(v, v, 8, 9, 10, 11, 12, 13, 14, 15);
  v4 b = __builtin_shufflevector(a, a, 0, 1, 2, 3) + __builtin_shufflevector(a, a, 4, 5, 6, 7);
  return (b[0] + b[2]) + (b[1] + b[3]);
}

// Rows in registers at a time: R·NV sums plus NV panel vectors fit the 32 vector registers.
constexpr int rowsPerGroup(int nv) {
  return std::max(1, std::min(6, 30 / nv - 1));
}

// C[r] = bias[r] + Σ_k A[r][k] · B[k] for R rows; B and C rows are NV vectors.
template <int R, int NV>
void productRows(const float* a, int lda, int k, const v16* b, v16* c, const v16* bias,
                 int biasStride) {
  v16 acc[R][NV];
  for (int r = 0; r < R; ++r)
    for (int v = 0; v < NV; ++v) acc[r][v] = bias ? bias[r * biasStride + v] : v16{};
  for (int i = 0; i < k; ++i) {
    const v16* row = b + i * NV;
    for (int r = 0; r < R; ++r) {
      const float s = a[r * lda + i];
      for (int v = 0; v < NV; ++v) acc[r][v] += s * row[v];
    }
  }
  for (int r = 0; r < R; ++r)
    for (int v = 0; v < NV; ++v) c[r * NV + v] = acc[r][v];
}

// One block for R time rows t': out[t'] = H[t'] + LN(Σ_t W[t'][t] · H[t]), the layer norm over
// the features of the row. The block's temporal bias is left out: it adds the same value to every
// feature of a row, which the norm's mean takes away again (docs/models.md §12.6).
template <int R, int NV>
void blockRows(const float* w, int frames, const v16* h, const v16* hRows, v16* out,
               const v16* alpha, const v16* beta, v16 lastMask, float invFeatures) {
  v16 acc[R][NV];
  for (int r = 0; r < R; ++r)
    for (int v = 0; v < NV; ++v) acc[r][v] = v16{};
  for (int t = 0; t < frames; ++t) {
    const v16* row = h + t * NV;
    for (int r = 0; r < R; ++r) {
      const float s = w[r * frames + t];
      for (int v = 0; v < NV; ++v) acc[r][v] += s * row[v];
    }
  }
  for (int r = 0; r < R; ++r) {
    v16 sum = acc[r][0];
    for (int v = 1; v < NV; ++v) sum += acc[r][v];
    const float mean = sumOf(sum) * invFeatures;
    v16 d[NV];
    for (int v = 0; v < NV; ++v) d[v] = acc[r][v] - mean;
    d[NV - 1] *= lastMask;  // padding lanes hold 0 - mean
    v16 squares = d[0] * d[0];
    for (int v = 1; v < NV; ++v) squares += d[v] * d[v];
    const float scale = 1.0f / std::sqrt(sumOf(squares) * invFeatures + 1e-5f);
    for (int v = 0; v < NV; ++v)
      out[r * NV + v] = hRows[r * NV + v] + d[v] * (alpha[v] * scale) + beta[v];
  }
}

struct Kernels {
  void (*product)(const float* a, int lda, int rows, int k, const v16* b, v16* c, const v16* bias,
                  int biasStride);
  void (*block)(const float* w, int frames, const v16* h, v16* out, const v16* alpha,
                const v16* beta, v16 lastMask, float invFeatures);
};

template <int NV>
void productAll(const float* a, int lda, int rows, int k, const v16* b, v16* c, const v16* bias,
                int biasStride) {
  constexpr int R = rowsPerGroup(NV);
  int r = 0;
  for (; r + R <= rows; r += R)
    productRows<R, NV>(a + r * lda, lda, k, b, c + r * NV, bias ? bias + r * biasStride : nullptr,
                       biasStride);
  for (; r < rows; ++r)
    productRows<1, NV>(a + r * lda, lda, k, b, c + r * NV, bias ? bias + r * biasStride : nullptr,
                       biasStride);
}

template <int NV>
void blockAll(const float* w, int frames, const v16* h, v16* out, const v16* alpha, const v16* beta,
              v16 lastMask, float invFeatures) {
  constexpr int R = rowsPerGroup(NV);
  int r = 0;
  for (; r + R <= frames; r += R)
    blockRows<R, NV>(w + r * frames, frames, h, h + r * NV, out + r * NV, alpha, beta, lastMask,
                     invFeatures);
  for (; r < frames; ++r)
    blockRows<1, NV>(w + r * frames, frames, h, h + r * NV, out + r * NV, alpha, beta, lastMask,
                     invFeatures);
}

template <int NV>
constexpr Kernels kernelsFor() {
  return {&productAll<NV>, &blockAll<NV>};
}

Kernels kernels(int vectors) {
  static constexpr Kernels table[kMaxVectors] = {kernelsFor<1>(), kernelsFor<2>(), kernelsFor<3>(),
                                                 kernelsFor<4>(), kernelsFor<5>(), kernelsFor<6>(),
                                                 kernelsFor<7>(), kernelsFor<8>()};
  assert(vectors >= 1 && vectors <= kMaxVectors);
  return table[vectors - 1];
}

const v16* panel(const AlignedFloats& f) {
  return reinterpret_cast<const v16*>(f.data());
}
v16* panel(AlignedFloats& f) {
  return reinterpret_cast<v16*>(f.data());
}

// Wᵀ of a [F, F] linear layer as F rows of `lanes` (zero-padded): row g holds W[·][g].
AlignedFloats transposedPanel(const std::vector<float>& weight, int features, int lanes) {
  AlignedFloats p(size_t(features) * lanes);
  for (int g = 0; g < features; ++g)
    for (int f = 0; f < features; ++f)
      p.data()[size_t(g) * lanes + f] = weight[size_t(f) * features + g];
  return p;
}

// `count` rows of `width` values, each padded to `lanes`.
AlignedFloats paddedRows(const float* values, int count, int width, int lanes) {
  AlignedFloats p(size_t(count) * lanes);
  for (int r = 0; r < count; ++r)
    std::memcpy(p.data() + size_t(r) * lanes, values + size_t(r) * width, sizeof(float) * width);
  return p;
}

}  // namespace

AlignedFloats::AlignedFloats(size_t count) : size_(count) {
  const size_t bytes = std::max<size_t>(64, (count * sizeof(float) + 63) / 64 * 64);
  data_.reset(static_cast<float*>(std::aligned_alloc(64, bytes)));
  std::memset(data_.get(), 0, bytes);
}

void AlignedFloats::Free::operator()(float* p) const {
  std::free(p);
}

SimlpeNet::SimlpeNet(const SimlpeWeights& w, int stepN)
    : frames_(w.frames),
      features_(w.features),
      stepN_(stepN),
      lanes_((w.features + kLanes - 1) / kLanes * kLanes),
      blocks_(w.blocks) {
  const int t = frames_, f = features_;
  assert(lanes_ / kLanes <= kMaxVectors && stepN_ <= frames_);
  fcInT_ = transposedPanel(w.fcInWeight, f, lanes_);
  fcInBias_ = paddedRows(w.fcInBias.data(), 1, f, lanes_);
  fcOutT_ = transposedPanel(w.fcOutWeight, f, lanes_);
  alpha_ = paddedRows(w.alpha.data(), blocks_, f, lanes_);
  beta_ = paddedRows(w.beta.data(), blocks_, f, lanes_);
  temporal_ = AlignedFloats(w.temporalWeight.size());
  std::copy(w.temporalWeight.begin(), w.temporalWeight.end(), temporal_.data());
  const std::vector<double> d = dctMatrix(t);
  dct_ = AlignedFloats(size_t(t) * t);
  for (size_t i = 0; i < d.size(); ++i) dct_.data()[i] = float(d[i]);
  // Out: Dᵀ[0:stepN] · (H · W_outᵀ + b_out) = (Dᵀ[0:stepN] · H) · W_outᵀ + rowsum(Dᵀ) ⊗ b_out,
  // which takes the IDCT of 50 rows down to the stepN rows kept before fc_out.
  idct_ = AlignedFloats(size_t(stepN_) * t);
  outBias_ = AlignedFloats(size_t(stepN_) * lanes_);
  for (int r = 0; r < stepN_; ++r) {
    double rowSum = 0;
    for (int i = 0; i < t; ++i) {
      idct_.data()[size_t(r) * t + i] = float(d[size_t(i) * t + r]);
      rowSum += d[size_t(i) * t + r];
    }
    for (int k = 0; k < f; ++k)
      outBias_.data()[size_t(r) * lanes_ + k] = float(rowSum * w.fcOutBias[size_t(k)]);
  }
  mask_ = AlignedFloats(lanes_);
  for (int k = 0; k < f; ++k) mask_.data()[k] = 1.0f;
}

SimlpeNet::Scratch SimlpeNet::makeScratch() const {
  const size_t n = size_t(frames_) * lanes_;
  return {AlignedFloats(n), AlignedFloats(n), AlignedFloats(n)};
}

void SimlpeNet::step(const float* window, float* out, int rows, Scratch& s) const {
  const int t = frames_, f = features_, nv = lanes_ / kLanes;
  const Kernels k = kernels(nv);
  v16 *u = panel(s.a), *h = panel(s.b), *next = panel(s.c);
  // DCT, then fc_in: H = (D · X) · W_inᵀ + b_in. In this order, as the authors compute it: the
  // high-frequency rows of D · X are small, and the layer norms scale each row up to unit size,
  // so they must come from X itself, not from X · W_inᵀ with its rounding in every frame.
  float* x = s.c.data();
  for (int r = 0; r < t; ++r)
    std::memcpy(x + size_t(r) * lanes_, window + size_t(r) * f, sizeof(float) * f);
  k.product(dct_.data(), t, t, t, panel(s.c), u, nullptr, 0);
  k.product(reinterpret_cast<const float*>(u), lanes_, t, f, panel(fcInT_), h, panel(fcInBias_), 0);
  const v16 lastMask = panel(mask_)[nv - 1];
  const float invFeatures = 1.0f / float(f);
  for (int b = 0; b < blocks_; ++b) {
    k.block(temporal_.data() + size_t(b) * t * t, t, h, next, panel(alpha_) + b * nv,
            panel(beta_) + b * nv, lastMask, invFeatures);
    std::swap(h, next);
  }
  k.product(idct_.data(), t, rows, t, h, u, nullptr, 0);
  k.product(reinterpret_cast<const float*>(u), lanes_, rows, f, panel(fcOutT_), next,
            panel(outBias_), nv);
  // The residual to the last observed frame.
  const float* last = window + size_t(t - 1) * f;
  const float* o = reinterpret_cast<const float*>(next);
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < f; ++c) out[size_t(r) * f + c] = o[size_t(r) * lanes_ + c] + last[c];
}

}  // namespace mocast::model
