// What a model is, independent of its weights: the architecture and its hyper-parameters, the
// window it sees (input_n observed + output_n future frames, dct_n coefficients) and the joint
// set it predicts. Stored in each checkpoint's meta.json and checked on load.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>

#include "base/enum_names.h"

namespace mocast::model {

// The trained families (GCNs and siMLPe), then the baselines (built in: no weights).
enum class Arch { Ltd, Dense, Simlpe, ZeroVelocity, ConstantVelocity };
inline constexpr EnumNames<Arch, 5> kArchNames{
    {"ltd", "dense", "simlpe", "zero-velocity", "constant-velocity"}};
static_assert(kArchNames.size() == std::size_t(Arch::ConstantVelocity) + 1, "a name per Arch");
inline bool isBaseline(Arch a) {
  return a == Arch::ZeroVelocity || a == Arch::ConstantVelocity;
}
inline std::string_view archName(Arch a) {
  return kArchNames[a];
}

// The architectures a checkpoint can hold (import-pytorch reads; ltd and dense also train): not
// the baselines, which have no weights.
inline std::optional<Arch> parseTrainableArch(std::string_view name) {
  std::optional<Arch> a = kArchNames.parse(name);
  return a && isBaseline(*a) ? std::nullopt : a;
}
// "ltd, dense or simlpe": the architectures of a checkpoint, for messages.
inline constexpr const char* kCheckpointArchChoices = "ltd, dense or simlpe";

enum class DenseFirstLayer { Keep, Bottleneck };
inline constexpr EnumNames<DenseFirstLayer, 2> kDenseFirstLayerNames{{"keep", "bottleneck"}};
static_assert(kDenseFirstLayerNames.size() == std::size_t(DenseFirstLayer::Bottleneck) + 1,
              "a name per DenseFirstLayer");

// How a GCN extends its observed frames over the horizon before the DCT (docs/models.md §3.2):
// the network's output is a correction of this extension. LearnTrajDep repeats the last frame
// (a zero-velocity start); constant velocity carries the last observed step on, so a model of
// slow, smooth motion starts from that baseline instead of from standing still; damped velocity
// carries it on halving at every frame, so the start moves and the extension comes to rest within
// two steps of the last frame, and a model of motion that turns keeps LearnTrajDep's long horizon.
enum class ObservedPadding { LastFrame, ConstantVelocity, DampedVelocity };
inline constexpr EnumNames<ObservedPadding, 3> kObservedPaddingNames{
    {"last-frame", "constant-velocity", "damped-velocity"}};
static_assert(kObservedPaddingNames.size() == std::size_t(ObservedPadding::DampedVelocity) + 1,
              "a name per ObservedPadding");

// How many last observed steps padded frame inputN − 1 + k lies past the last frame, k ≥ 1:
// 0 (last frame), k (constant velocity), or 1 + 1/2 + … + 1/2^(k−1) (damped velocity).
double paddingSteps(ObservedPadding padding, int k);
// "their last frame held", "their last step carried on", ... (mocast info).
const char* describePadding(ObservedPadding padding);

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
  // siMLPe only (docs/models.md §12): frames per network call, rolled to outputN.
  int stepN = 10;
  ObservedPadding padding = ObservedPadding::LastFrame;  // LTD and Dense-GCN

  int seqLen() const { return inputN + outputN; }
};

// A named window and joint set (docs/models.md §1.5, §12): the one table of presets.
struct Preset {
  std::string_view name, dataset, jointSet;
  int nodeCount, inputN, outputN, dctN;
};
inline constexpr std::array<Preset, 4> kPresets{{
    {"h36m-3d-10-10", "h36m", "h36m-22", 66, 10, 10, 15},
    {"h36m-3d-10-25", "h36m", "h36m-22", 66, 10, 25, 30},
    {"cmu-3d-10-25", "cmu", "cmu-25", 75, 10, 25, 30},
    {"h36m-3d-50-25", "h36m", "h36m-22", 66, 50, 25, 50},  // siMLPe's window
}};
// "a, b, c or d": the preset names, for messages and --help.
std::string presetChoices();
// The preset an architecture is imported with when none is named ("" where it must be named).
std::string_view defaultPreset(Arch arch);

// Sets the preset's window and joint set (the dataset's name into `dataset`); false if unknown.
bool applyPreset(const std::string& preset, ModelSpec& spec, std::string* dataset = nullptr);
// The fixed shape of an architecture whose hyper-parameters follow from its window: siMLPe's
// width is the node count, 48 blocks, no dropout, 10 frames per call (docs/models.md §12.2).
void applyArchDefaults(ModelSpec& spec);

// Learnable parameter count, by arithmetic over the shapes (docs/models.md §1.6).
long long parameterCount(const ModelSpec& spec);

}  // namespace mocast::model
