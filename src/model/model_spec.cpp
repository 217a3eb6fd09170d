// Model presets and parameter arithmetic (see model_spec.h).
#include "model/model_spec.h"

#include <cmath>

namespace mocast::model {

std::string presetChoices() {
  std::string out;
  for (size_t i = 0; i < kPresets.size(); ++i)
    out += std::string(i == 0                     ? ""
                       : i + 1 == kPresets.size() ? " or "
                                                  : ", ") +
           std::string(kPresets[i].name);
  return out;
}

std::string_view defaultPreset(Arch arch) {
  return arch == Arch::Simlpe ? "h36m-3d-50-25" : "";
}

bool applyPreset(const std::string& preset, ModelSpec& spec, std::string* dataset) {
  for (const Preset& p : kPresets) {
    if (p.name != preset) continue;
    spec.jointSet = std::string(p.jointSet), spec.nodeCount = p.nodeCount;
    spec.inputN = p.inputN, spec.outputN = p.outputN, spec.dctN = p.dctN;
    if (dataset) *dataset = std::string(p.dataset);
    return true;
  }
  return false;
}

double paddingSteps(ObservedPadding padding, int k) {
  switch (padding) {
    case ObservedPadding::LastFrame:
      return 0.0;
    case ObservedPadding::ConstantVelocity:
      return double(k);
    case ObservedPadding::DampedVelocity:
      return 2.0 * (1.0 - std::pow(0.5, k));  // 1 + 1/2 + ... + 1/2^(k-1)
  }
  return 0.0;
}

const char* describePadding(ObservedPadding padding) {
  switch (padding) {
    case ObservedPadding::LastFrame:
      return "their last frame held";
    case ObservedPadding::ConstantVelocity:
      return "their last step carried on";
    case ObservedPadding::DampedVelocity:
      return "their last step carried on, halving every frame";
  }
  return "";
}

void applyArchDefaults(ModelSpec& spec) {
  if (spec.arch != Arch::Simlpe) return;
  spec.hidden = spec.nodeCount;
  spec.numStage = 48;
  spec.dropout = 0.0;
  spec.stepN = 10;
  spec.dctN = spec.inputN;  // the DCT covers the observed frames only
}

namespace {
long long graphConv(long long in, long long out, long long n) {
  return in * out + n * n + out;
}
long long batchNorm(long long n, long long width) {
  return 2 * n * width;
}
}  // namespace

long long parameterCount(const ModelSpec& s) {
  const long long n = s.nodeCount;
  if (s.arch == Arch::Ltd) {
    long long total = graphConv(s.dctN, s.hidden, n) + batchNorm(n, s.hidden);
    total += s.numStage * (2 * graphConv(s.hidden, s.hidden, n) + 2 * batchNorm(n, s.hidden));
    return total + graphConv(s.hidden, s.dctN, n);
  }
  if (s.arch == Arch::Dense) {
    long long total = graphConv(s.dctN, s.hidden, n) + batchNorm(n, s.hidden);
    long long width = s.hidden;
    for (int l = 0; l < s.numStage; ++l) {
      long long mid = s.firstLayer == DenseFirstLayer::Keep ? width : s.growth;
      total += graphConv(width, mid, n) + batchNorm(n, mid);
      total += graphConv(mid, s.growth, n) + batchNorm(n, s.growth);
      width += s.growth;
    }
    return total + graphConv(width, s.dctN, n);
  }
  if (s.arch == Arch::Simlpe) {
    // fc_in and fc_out (n·n + n each); per block a temporal linear (T·T + T) and the layer norm's
    // alpha and beta (n each), T = input_n (docs/models.md §12.2).
    const long long t = s.inputN;
    return 2 * (n * n + n) + s.numStage * (t * t + t + 2 * n);
  }
  return 0;
}

}  // namespace mocast::model
