// siMLPe's network for inference (docs/models.md §12.2) in plain C++: SimlpeNet keeps the weights
// packed for one call of the network on one window (50 observed frames in metres → the next 10).
// No LibTorch: the work is small, fixed-size matrix products that a register-blocked kernel does
// faster than a library call at batch 1 (docs/models.md §12.6).
#pragma once

#include <cstddef>
#include <memory>

#include "model/simlpe_weights.h"

namespace mocast::model {

// 64-byte aligned floats: rows of the packed panels start on cache lines.
class AlignedFloats {
 public:
  explicit AlignedFloats(size_t count = 0);
  float* data() { return data_.get(); }
  const float* data() const { return data_.get(); }
  size_t size() const { return size_; }

 private:
  struct Free {
    void operator()(float* p) const;
  };
  std::unique_ptr<float[], Free> data_;
  size_t size_ = 0;
};

class SimlpeNet {
 public:
  SimlpeNet(const SimlpeWeights& weights, int stepN);
  int frames() const { return frames_; }
  int features() const { return features_; }
  int stepN() const { return stepN_; }

  // Buffers one call works in; one per thread.
  struct Scratch {
    AlignedFloats a, b, c;
  };
  Scratch makeScratch() const;
  // window: frames × features (metres, row stride features); out: the first `rows` (≤ stepN)
  // predicted frames, rows × features.
  void step(const float* window, float* out, int rows, Scratch& scratch) const;

 private:
  int frames_, features_, stepN_, lanes_;  // lanes_: features rounded up to whole vectors
  int blocks_;
  AlignedFloats fcInT_, fcInBias_;  // [F][lanes], [lanes]
  AlignedFloats dct_;               // [T][T]
  AlignedFloats temporal_;          // per block [T][T]
  AlignedFloats alpha_, beta_;      // per block [lanes]
  AlignedFloats idct_;              // [stepN][T]: the first rows of Dᵀ
  AlignedFloats fcOutT_, outBias_;  // [F][lanes], [stepN][lanes]
  AlignedFloats mask_;              // [lanes]: 1 for a feature, 0 for padding
};

}  // namespace mocast::model
