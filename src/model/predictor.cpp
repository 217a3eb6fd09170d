// Forecast assembly around Predictor::predictNodes, a predictor's info from its meta.json, and
// the baselines.
#include "model/predictor.h"

#include <algorithm>
#include <cassert>
#include <cstring>

#include "model/checkpoint_meta.h"

namespace mocast::model {

PredictorInfo infoFromMeta(const CheckpointMeta& meta, const std::string& checkpointDir) {
  PredictorInfo info;
  info.name = meta.name;
  info.spec = meta.spec;
  info.jointSet = meta.jointSet;
  info.fps = meta.fps;
  info.frameStep = meta.frameStep;
  info.checkpoint = checkpointDir;
  return info;
}

void scatterNodes(const motion::JointSet& set, const float* nodes, float* frame) {
  for (size_t k = 0; k < set.used.size(); ++k)
    std::memcpy(frame + 3 * set.used[k], nodes + 3 * k, 3 * sizeof(float));
  for (auto [ignored, twin] : set.twins)
    std::memcpy(frame + 3 * ignored, frame + 3 * twin, 3 * sizeof(float));
}

std::vector<motion::Positions> forecastMany(Predictor& predictor,
                                            const std::vector<motion::Positions>& observed,
                                            int batchSize) {
  const PredictorInfo& info = predictor.info();
  const motion::JointSet& set = info.jointSet;
  const int inN = info.spec.inputN, outN = info.spec.outputN, nodes = set.nodeCount();
  std::vector<motion::Positions> out(observed.size());
  for (size_t start = 0; start < observed.size(); start += size_t(batchSize)) {
    int batch = int(std::min(observed.size() - start, size_t(batchSize)));
    std::vector<float> in(size_t(batch) * inN * nodes), fut(size_t(batch) * outN * nodes);
    for (int b = 0; b < batch; ++b) {
      const motion::Positions& w = observed[start + b];
      assert(w.frames >= inN && w.joints == set.skeletonJoints && "window has the wrong shape");
      for (int t = 0; t < inN; ++t)
        for (size_t k = 0; k < set.used.size(); ++k)
          std::memcpy(&in[(size_t(b) * inN + t) * nodes + 3 * k],
                      w.at(w.frames - inN + t, set.used[k]), 3 * sizeof(float));
    }
    predictor.predictNodes(in.data(), batch, fut.data());
    for (int b = 0; b < batch; ++b) {
      const motion::Positions& w = observed[start + b];
      motion::Positions& p = out[start + b];
      p.resize(outN, w.joints);
      p.fps = info.fps;
      for (int t = 0; t < outN; ++t) {
        std::memcpy(p.at(t, 0), w.frame(w.frames - 1), sizeof(float) * 3 * w.joints);
        scatterNodes(set, &fut[(size_t(b) * outN + t) * nodes], p.at(t, 0));
        p.frameIndex[t] = (w.frameIndex.empty() ? 0 : w.frameIndex.back()) + 1 + t;
      }
    }
  }
  return out;
}

motion::Positions forecast(Predictor& predictor, const motion::Positions& observed) {
  return forecastMany(predictor, {observed}, 1)[0];
}

namespace {

// The baselines: the last observed frame plus `velocityWeight` × (t + 1) × its velocity (the last
// frame minus the one before), 0 for zero velocity and 1 for constant velocity.
class Baseline final : public Predictor {
 public:
  Baseline(Arch arch, const motion::JointSet& set, int inputN, int outputN, double fps,
           int frameStep)
      : velocityWeight_(arch == Arch::ConstantVelocity && inputN >= 2 ? 1.0f : 0.0f) {
    info_.name = std::string(archName(arch));
    info_.spec.arch = arch;
    info_.spec.jointSet = set.name;
    info_.spec.nodeCount = set.nodeCount();
    info_.spec.inputN = inputN;
    info_.spec.outputN = outputN;
    info_.jointSet = set;
    info_.fps = fps;
    info_.frameStep = frameStep;
  }
  const PredictorInfo& info() const override { return info_; }
  void predictNodes(const float* observed, int batch, float* future) override {
    const int n = info_.spec.nodeCount, inN = info_.spec.inputN, outN = info_.spec.outputN;
    for (int b = 0; b < batch; ++b) {
      const float* last = observed + (size_t(b) * inN + inN - 1) * n;
      const float* before = inN >= 2 ? last - n : last;
      for (int t = 0; t < outN; ++t) {
        float* out = future + (size_t(b) * outN + t) * n;
        const float steps = velocityWeight_ * float(t + 1);
        for (int k = 0; k < n; ++k) out[k] = last[k] + steps * (last[k] - before[k]);
      }
    }
  }

 private:
  PredictorInfo info_;
  float velocityWeight_;
};

}  // namespace

std::unique_ptr<Predictor> makeZeroVelocity(const motion::JointSet& set, int inputN, int outputN,
                                            double fps, int frameStep) {
  return std::make_unique<Baseline>(Arch::ZeroVelocity, set, inputN, outputN, fps, frameStep);
}

std::unique_ptr<Predictor> makeConstantVelocity(const motion::JointSet& set, int inputN,
                                                int outputN, double fps, int frameStep) {
  return std::make_unique<Baseline>(Arch::ConstantVelocity, set, inputN, outputN, fps, frameStep);
}

}  // namespace mocast::model
