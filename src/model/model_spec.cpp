// Model presets and parameter arithmetic (see model_spec.h).
#include "model/model_spec.h"

namespace mocast::model {

bool applyPreset(const std::string& preset, ModelSpec& spec, std::string* dataset) {
  if (preset == "h36m-3d-10-10") {
    spec.jointSet = "h36m-22", spec.nodeCount = 66, spec.inputN = 10, spec.outputN = 10,
    spec.dctN = 15;
  } else if (preset == "h36m-3d-10-25") {
    spec.jointSet = "h36m-22", spec.nodeCount = 66, spec.inputN = 10, spec.outputN = 25,
    spec.dctN = 30;
  } else if (preset == "cmu-3d-10-25") {
    spec.jointSet = "cmu-25", spec.nodeCount = 75, spec.inputN = 10, spec.outputN = 25,
    spec.dctN = 30;
  } else {
    return false;
  }
  if (dataset) *dataset = preset.substr(0, preset.find('-'));
  return true;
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
  return 0;
}

}  // namespace mocast::model
