// What a model is, independent of its weights: the architecture and its hyper-parameters, the
// window it sees (input_n observed + output_n future frames, dct_n coefficients) and the joint
// set it predicts. Stored in each checkpoint's meta.json and checked on load.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "base/enum_names.h"

namespace mocast::model {

// The GCNs, then the baselines (built in: no weights).
enum class Arch { Ltd, Dense, ZeroVelocity, ConstantVelocity };
inline constexpr EnumNames<Arch, 4> kArchNames{
    {"ltd", "dense", "zero-velocity", "constant-velocity"}};
static_assert(kArchNames.size() == std::size_t(Arch::ConstantVelocity) + 1, "a name per Arch");
inline bool isBaseline(Arch a) {
  return a == Arch::ZeroVelocity || a == Arch::ConstantVelocity;
}
inline std::string_view archName(Arch a) {
  return kArchNames[a];
}

// The architectures a checkpoint can hold (a config trains, import-pytorch reads): not
// zero-velocity, which has no weights.
inline std::optional<Arch> parseTrainableArch(std::string_view name) {
  std::optional<Arch> a = kArchNames.parse(name);
  return a && isBaseline(*a) ? std::nullopt : a;
}

enum class DenseFirstLayer { Keep, Bottleneck };
inline constexpr EnumNames<DenseFirstLayer, 2> kDenseFirstLayerNames{{"keep", "bottleneck"}};
static_assert(kDenseFirstLayerNames.size() == std::size_t(DenseFirstLayer::Bottleneck) + 1,
              "a name per DenseFirstLayer");

struct ModelSpec {
  Arch arch = Arch::Ltd;
  std::string jointSet = "h36m-22";
  int nodeCount = 66;  // 3 × used joints
  int inputN = 10;
  int outputN = 10;
  int dctN = 15;
  int hidden = 256;   // LTD hidden width, and Dense-GCN's C0
  int numStage = 12;  // GC blocks
  double dropout = 0.5;
  // Dense-GCN only (docs/models.md §2)
  DenseFirstLayer firstLayer = DenseFirstLayer::Bottleneck;
  int growth = 128;
  double leakySlope = 0.01;

  int seqLen() const { return inputN + outputN; }
};

// Named presets: h36m-3d-10-10, h36m-3d-10-25, cmu-3d-10-25 (LTD's settings, docs/models.md §1.5).
bool applyPreset(const std::string& preset, ModelSpec& spec, std::string* dataset = nullptr);

// Learnable parameter count, by arithmetic over the shapes (docs/models.md §1.6).
long long parameterCount(const ModelSpec& spec);

}  // namespace mocast::model
