// A graph convolution's two GEMMs, A·(X·W), for inference, run by oneDNN matmul primitives
// directly. W is reordered once into the layout the primitive prefers, and the primitives are
// made once per input shape. ATen's bfloat16 mm does both on every call and allocates its
// buffers each time (most of a batch-1 forward); its float32 mm goes to OpenBLAS, whose Debian
// build has no AVX-512 kernels (bench model, the latency rows).
#pragma once

#include <cstdint>
#include <memory>
#include <mutex>
#include <vector>

#include <torch/types.h>

#include "model/precision.h"

namespace mocast::model {

class PackedGraphConv {
 public:
  // weight: [Fin, Fout], att: [N, N] (copied in the precision's dtype; Auto must be resolved).
  // Null where oneDNN has only reference loops for it on this CPU (bfloat16 before AVX-512):
  // the caller keeps ATen's path then.
  static std::shared_ptr<PackedGraphConv> make(const torch::Tensor& weight,
                                               const torch::Tensor& att, Precision precision);
  ~PackedGraphConv();

  // x: [N, B, Fin], float32 or bfloat16 (converted to the precision's dtype); rows may be
  // strided (x.stride(1) >= Fin, as a narrowed Dense-GCN feature buffer is) → A·(X·W):
  // [N, B, Fout] float32. In bfloat16 the products are bfloat16 and the sums float32, and X·W
  // is rounded to bfloat16 before A multiplies it.
  torch::Tensor apply(const torch::Tensor& x) const;

  struct Plan;  // the primitives for one input shape and thread count (.cpp)

 private:
  PackedGraphConv() = default;
  std::shared_ptr<const Plan> planFor(std::int64_t batch, std::int64_t rowStride) const;

  // The caller's weight (sharing its storage: a new plan may want it packed anew) and a copy of
  // att in the precision's dtype, plain row-major.
  torch::Tensor weightSource_, att_;
  torch::ScalarType dtype_ = torch::kFloat32;
  std::int64_t nodes_ = 0, in_ = 0, out_ = 0;
  mutable std::mutex mutex_;
  mutable std::vector<std::shared_ptr<const Plan>> plans_;  // the most recently made last
};

}  // namespace mocast::model
