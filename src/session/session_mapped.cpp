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

namespace {

// One model's windows over a mapped clip: the input of each (inN samples, 1/fm apart, the last
// at the last observed clip frame), and its forecast brought back onto the clip's frames.
class MappedWindows {
 public:
  MappedWindows(const model::PredictorInfo& info, const motion::MappedMotion& map,
                const motion::Positions& truth, int observedN)
      : set_(info.jointSet),
        map_(map),
        truth_(truth),
        inN_(info.spec.inputN),
        outN_(info.spec.outputN),
        nodes_(set_.nodeCount()),
        observedN_(observedN),
        fc_(map.clipFps()),
        fm_(map.modelFps()),
        // This model's own horizon in clip frames (outputN() is the longest among the models).
        showN_(std::max(1, int(std::floor(outN_ * fc_ / fm_ + 1e-9)))) {}

  int outputValues(int batch) const { return batch * outN_ * nodes_; }

  // The model's input for windows `starts`; `last` gets each window's last observed sample.
  std::vector<float> inputs(const std::vector<int>& starts,
                            std::vector<motion::MappedSample>& last) const {
    const int batch = int(starts.size());
    std::vector<float> in(size_t(batch) * inN_ * nodes_);
    last.resize(size_t(batch));
    for (int b = 0; b < batch; ++b) {
      double t0 = (starts[size_t(b)] + observedN_ - 1) / fc_;
      for (int t = 0; t < inN_; ++t) {
        motion::MappedSample s = map_.sample(t0 - (inN_ - 1 - t) / fm_);
        for (size_t k = 0; k < set_.used.size(); ++k)
          for (int a = 0; a < 3; ++a)
            in[(size_t(b) * inN_ + t) * nodes_ + 3 * k + a] =
                float(s.dataset[size_t(set_.used[k])][a]);
        if (t == inN_ - 1) last[size_t(b)] = std::move(s);
      }
    }
    return in;
  }

  // Window `start`'s forecast (`out`: its outN predicted node frames) on the clip's joints and
  // frames, scored on the source joints that stand for the model's used joints.
  std::shared_ptr<const Forecast> forecast(int start, const float* out,
                                           const motion::MappedSample& observed) const {
    std::vector<std::vector<float>> frames = datasetFrames(out, observed);
    auto f = std::make_shared<Forecast>();
    f->predicted.resize(showN_, truth_.joints);
    f->predicted.fps = truth_.fps;
    const std::vector<int>& scored = map_.scoredJoints();
    motion::Positions truthScored, predScored;
    truthScored.resize(showN_, int(scored.size()));
    predScored.resize(showN_, int(scored.size()));
    const int predictionStart = start + observedN_;
    std::vector<float> pose(size_t(set_.skeletonJoints) * 3);
    for (int d = 0; d < showN_; ++d) {
      int frame = std::min(predictionStart + d, truth_.frames - 1);
      double t = frame / fc_;
      double x = std::clamp((t - (predictionStart - 1) / fc_) * fm_, 0.0,
                            double(outN_));  // 0 = last observed
      int lo = std::min(int(std::floor(x)), outN_ - 1);
      double w = x - lo;
      for (size_t i = 0; i < pose.size(); ++i)
        pose[i] = float((1.0 - w) * frames[size_t(lo)][i] + w * frames[size_t(lo) + 1][i]);
      map_.toSource(pose.data(), observed, map_.sample(t), f->predicted.at(d, 0));
      f->predicted.frameIndex[size_t(d)] = frame;
      for (size_t k = 0; k < scored.size(); ++k) {
        std::memcpy(predScored.at(d, int(k)), f->predicted.at(d, scored[k]), 3 * sizeof(float));
        std::memcpy(truthScored.at(d, int(k)), truth_.at(frame, scored[k]), 3 * sizeof(float));
      }
    }
    f->mpjpe = motion::mpjpePerFrame(predScored, truthScored);
    return f;
  }

 private:
  // Whole dataset frames: the last observed one (step −1), then each prediction, twins filled
  // and constant joints kept as observed.
  std::vector<std::vector<float>> datasetFrames(const float* out,
                                                const motion::MappedSample& observed) const {
    const int joints = set_.skeletonJoints;
    std::vector<std::vector<float>> frames(size_t(outN_) + 1,
                                           std::vector<float>(size_t(joints) * 3));
    for (int j = 0; j < joints; ++j)
      for (int a = 0; a < 3; ++a)
        frames[0][size_t(3 * j + a)] = float(observed.dataset[size_t(j)][a]);
    for (int t = 0; t < outN_; ++t) {
      frames[size_t(t) + 1] = frames[0];
      model::scatterNodes(set_, out + size_t(t) * nodes_, frames[size_t(t) + 1].data());
    }
    return frames;
  }

  const motion::JointSet& set_;
  const motion::MappedMotion& map_;
  const motion::Positions& truth_;
  const int inN_, outN_, nodes_, observedN_;
  const double fc_, fm_;
  const int showN_;
};

}  // namespace

void Session::computeMappedBatch(size_t track, const std::vector<int>& starts, bool keep) {
  model::Predictor& p = *tracks_[track].predictor;
  MappedWindows windows(p.info(), *mappedFor(p.info()), truth_, inputN());
  std::vector<motion::MappedSample> last;
  std::vector<float> in = windows.inputs(starts, last);
  std::vector<float> out(size_t(windows.outputValues(int(starts.size()))));
  {
    std::lock_guard<std::mutex> lock(*tracks_[track].predictorMutex_);
    p.predictNodes(in.data(), int(starts.size()), out.data());
  }
  std::vector<std::shared_ptr<const Forecast>> made;
  const size_t perWindow = size_t(windows.outputValues(1));
  for (size_t b = 0; b < starts.size(); ++b)
    made.push_back(windows.forecast(starts[b], out.data() + b * perWindow, last[b]));
  store(track, starts, made, keep);
}

}  // namespace mocast::app
