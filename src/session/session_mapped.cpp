// Session forecasts for a BVH clip seen through a joint map: each window is sampled at the
// model's own rate in the training convention, predicted, and brought back onto the clip's joints
// and frames (positions interpolated linearly between predicted model frames), scored on the
// source joints that stand for the model's used joints.
#include <algorithm>
#include <cmath>
#include <cstring>

#include "model/predictor.h"
#include "motion/metrics.h"
#include "session/session.h"

namespace mocast::app {

void Session::computeMappedBatch(size_t track, const std::vector<int>& starts, bool keep) {
  model::Predictor& p = *tracks_[track].predictor;
  const model::PredictorInfo& info = p.info();
  const motion::MappedMotion& m = *mappedFor(info);
  const motion::JointSet& set = info.jointSet;
  const int inN = info.spec.inputN, outN = info.spec.outputN, nodes = set.nodeCount();
  const int joints = set.skeletonJoints, batch = int(starts.size());
  const double fc = m.clipFps(), fm = m.modelFps();
  // This model's own horizon in clip frames (outputN() is the longest among the models).
  const int showN = std::max(1, int(std::floor(outN * fc / fm + 1e-9))), observedN = inputN();

  // Model input: inN samples, 1/fm apart, the last at the last observed clip frame.
  std::vector<float> in(size_t(batch) * inN * nodes), out(size_t(batch) * outN * nodes);
  std::vector<motion::MappedSample> last(static_cast<size_t>(batch));
  for (int b = 0; b < batch; ++b) {
    double t0 = (starts[size_t(b)] + observedN - 1) / fc;
    for (int t = 0; t < inN; ++t) {
      motion::MappedSample s = m.sample(t0 - (inN - 1 - t) / fm);
      for (size_t k = 0; k < set.used.size(); ++k)
        for (int a = 0; a < 3; ++a)
          in[(size_t(b) * inN + t) * nodes + 3 * k + a] = float(s.dataset[size_t(set.used[k])][a]);
      if (t == inN - 1) last[size_t(b)] = std::move(s);
    }
  }
  {
    std::lock_guard<std::mutex> lock(*tracks_[track].predictorMutex_);
    p.predictNodes(in.data(), batch, out.data());
  }

  std::vector<std::shared_ptr<const Forecast>> made;
  const std::vector<int>& scored = m.scoredJoints();
  for (int b = 0; b < batch; ++b) {
    const motion::MappedSample& observed = last[size_t(b)];
    // Whole dataset frames: the last observed one (step −1), then each prediction, twins filled
    // and constant joints kept as observed.
    std::vector<std::vector<float>> frames(size_t(outN) + 1,
                                           std::vector<float>(size_t(joints) * 3));
    for (int j = 0; j < joints; ++j)
      for (int a = 0; a < 3; ++a)
        frames[0][size_t(3 * j + a)] = float(observed.dataset[size_t(j)][a]);
    for (int t = 0; t < outN; ++t) {
      frames[size_t(t) + 1] = frames[0];
      model::scatterNodes(set, &out[(size_t(b) * outN + t) * nodes], frames[size_t(t) + 1].data());
    }
    auto f = std::make_shared<Forecast>();
    f->predicted.resize(showN, truth_.joints);
    f->predicted.fps = truth_.fps;
    motion::Positions truthScored, predScored;
    truthScored.resize(showN, int(scored.size()));
    predScored.resize(showN, int(scored.size()));
    const int predictionStart = starts[size_t(b)] + observedN;
    std::vector<float> pose(size_t(joints) * 3);
    for (int d = 0; d < showN; ++d) {
      int frame = std::min(predictionStart + d, truth_.frames - 1);
      double t = frame / fc;
      double x = std::clamp((t - (predictionStart - 1) / fc) * fm, 0.0,
                            double(outN));  // 0 = last observed
      int lo = std::min(int(std::floor(x)), outN - 1);
      double w = x - lo;
      for (size_t i = 0; i < pose.size(); ++i)
        pose[i] = float((1.0 - w) * frames[size_t(lo)][i] + w * frames[size_t(lo) + 1][i]);
      m.toSource(pose.data(), observed, m.sample(t), f->predicted.at(d, 0));
      f->predicted.frameIndex[size_t(d)] = frame;
      for (size_t k = 0; k < scored.size(); ++k) {
        std::memcpy(predScored.at(d, int(k)), f->predicted.at(d, scored[k]), 3 * sizeof(float));
        std::memcpy(truthScored.at(d, int(k)), truth_.at(frame, scored[k]), 3 * sizeof(float));
      }
    }
    f->mpjpe = motion::mpjpePerFrame(predScored, truthScored);
    made.push_back(f);
  }
  store(track, starts, made, keep);
}

}  // namespace mocast::app
