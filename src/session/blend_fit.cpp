// Fitting a model's blend with the baselines on a clip's past (see blend_fit.h): the model and both
// baselines in one session, so that they see the same windows through the same joint map, and one
// small least-squares problem per future clip frame, then the weights at the model's own frames.
#include "session/blend_fit.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include "base/user_error.h"
#include "session/predictors.h"
#include "session/session.h"

namespace mocast::app {

namespace {

constexpr int kMaxWindows = 200;

// |z + w·(u, v) − truth|² up to a constant, for w = (a, c).
double blendCost(const double g[2][2], const double b[2], double a, double c) {
  return a * a * g[0][0] + 2 * a * c * g[0][1] + c * c * g[1][1] - 2 * (a * b[0] + c * b[1]);
}

// The normal equations of one future frame, summed over windows and scored joints.
struct FrameSums {
  double g[2][2] = {{0, 0}, {0, 0}};
  double b[2] = {0, 0};
};

class BlendFitter {
 public:
  BlendFitter(const std::string& path, const std::string& checkpoint)
      : path_(path), checkpoint_(checkpoint) {}

  // Adds the windows of one past (the clip as `past` reads it) to the sums.
  Status addPast(const ClipBenchmarkOptions& past) {
    Session session;
    MOCAST_TRY(open(session, past));
    for (int start : windowStarts(session, past)) MOCAST_TRY(addWindow(session, start));
    return okStatus();
  }

  Result<model::BlendWeights> weights() const {
    if (windows_ == 0)
      return makeError(path_, 0, 0, "the clip's past is too short to fit the blend on",
                       "use a longer clip, or show the model alone with --no-blend");
    return weightsAtModelFrames();
  }

 private:
  Status open(Session& session, const ClipBenchmarkOptions& past) {
    MOCAST_TRY(session.openClip(path_, past.load, past.mapping));
    const model::Dataset hint = datasetHint(session.clip().format);
    MOCAST_ASSIGN_OR_RETURN(auto model, openPredictor(checkpoint_, hint, nullptr, past.precision));
    MOCAST_ASSIGN_OR_RETURN(auto zero, openPredictor(kZeroVelocity, hint, model.get()));
    MOCAST_ASSIGN_OR_RETURN(auto constant, openPredictor(kConstantVelocity, hint, model.get()));
    const model::PredictorInfo info = model->info();
    MOCAST_TRY(session.addTrack(std::move(model), checkpoint_));
    MOCAST_TRY(session.addTrack(std::move(zero), kZeroVelocity));
    MOCAST_TRY(session.addTrack(std::move(constant), kConstantVelocity));
    outputN_ = info.spec.outputN;
    const motion::MappedMotion* map = session.mappedFor(info);
    clipFramesPerModelFrame_ = map ? map->clipFps() / map->modelFps() : 1.0;
    scored_.clear();
    if (map) scored_ = map->scoredJoints();
    for (int j = 0; map == nullptr && j < session.truth().joints; ++j) scored_.push_back(j);
    return okStatus();
  }

  // Prediction starts whose forecast ends before past.endFrame: every frame's, up to
  // kMaxWindows spread evenly (more windows than the scorer's, for steadier weights).
  static std::vector<int> windowStarts(const Session& session, const ClipBenchmarkOptions& past) {
    const int end =
        past.endFrame >= 0 ? std::min(past.endFrame, session.frameCount()) : session.frameCount();
    const int first = session.inputN(), last = end - session.outputN();
    std::vector<int> out;
    const int step = std::max(1, (last - first + kMaxWindows - 1) / kMaxWindows);
    for (int p = first; p <= last; p += step) out.push_back(p);
    return out;
  }

  Status addWindow(Session& session, int predictionStart) {
    const int start = predictionStart - session.inputN();
    auto model = session.forecast(0, start), zero = session.forecast(1, start),
         constant = session.forecast(2, start);
    if (!model || !zero || !constant) return okStatus();
    const motion::Positions& truth = session.truth();
    const int frames = model->predicted.frames;
    if (sums_.size() < size_t(frames)) sums_.resize(size_t(frames));
    for (int d = 0; d < frames; ++d) {
      FrameSums& s = sums_[size_t(d)];
      const int frame = model->predicted.frameIndex[size_t(d)];
      for (int j : scored_)
        for (int a = 0; a < 3; ++a) {
          const double z = zero->predicted.at(d, j)[a];
          const double u = model->predicted.at(d, j)[a] - z;
          const double v = constant->predicted.at(d, j)[a] - z;
          const double r = truth.at(frame, j)[a] - z;
          s.g[0][0] += u * u, s.g[0][1] += u * v, s.g[1][1] += v * v;
          s.b[0] += u * r, s.b[1] += v * r;
        }
    }
    ++windows_;
    return okStatus();
  }

  // The best blend of each future clip frame, read at each model frame's time (linearly between
  // clip frames): output frame t lies (t + 1) model steps after the last observed frame.
  model::BlendWeights weightsAtModelFrames() const {
    std::vector<BlendPair> perClipFrame;
    for (FrameSums s : sums_) {
      s.g[1][0] = s.g[0][1];
      perClipFrame.push_back(bestBlendOnTriangle(s.g, s.b));
    }
    model::BlendWeights w;
    const int last = int(perClipFrame.size()) - 1;
    for (int t = 0; t < outputN_; ++t) {
      const double x = std::clamp((t + 1) * clipFramesPerModelFrame_ - 1.0, 0.0, double(last));
      const int lo = std::min(int(x), std::max(0, last - 1));
      const int hi = std::min(lo + 1, last);
      const double f = x - lo;
      const BlendPair& p = perClipFrame[size_t(lo)];
      const BlendPair& q = perClipFrame[size_t(hi)];
      w.model.push_back(float((1 - f) * p.model + f * q.model));
      w.constantVelocity.push_back(float((1 - f) * p.constantVelocity + f * q.constantVelocity));
    }
    return w;
  }

  const std::string& path_;
  const std::string& checkpoint_;
  int outputN_ = 0;
  int windows_ = 0;
  double clipFramesPerModelFrame_ = 1.0;
  std::vector<int> scored_;
  std::vector<FrameSums> sums_;  // per future clip frame
};

}  // namespace

BlendPair bestBlendOnTriangle(const double g[2][2], const double b[2]) {
  std::vector<BlendPair> candidates = {{0, 0}, {1, 0}, {0, 1}};
  const double det = g[0][0] * g[1][1] - g[0][1] * g[1][0];
  if (std::fabs(det) > 1e-12 * (g[0][0] * g[1][1] + 1e-30)) {  // the unconstrained optimum
    const double a = (b[0] * g[1][1] - b[1] * g[0][1]) / det;
    const double c = (b[1] * g[0][0] - b[0] * g[1][0]) / det;
    if (a >= 0 && c >= 0 && a + c <= 1) candidates.push_back({a, c});
  }
  // The best point of each edge: c = 0, a = 0, and a + c = 1 (a = s, c = 1 − s).
  if (g[0][0] > 0) candidates.push_back({std::clamp(b[0] / g[0][0], 0.0, 1.0), 0});
  if (g[1][1] > 0) candidates.push_back({0, std::clamp(b[1] / g[1][1], 0.0, 1.0)});
  const double curvature = g[0][0] - 2 * g[0][1] + g[1][1];
  if (curvature > 0) {
    const double s = std::clamp((b[0] - b[1] - g[0][1] + g[1][1]) / curvature, 0.0, 1.0);
    candidates.push_back({s, 1 - s});
  }
  BlendPair best = candidates.front();
  for (const BlendPair& m : candidates)
    if (blendCost(g, b, m.model, m.constantVelocity) <
        blendCost(g, b, best.model, best.constantVelocity))
      best = m;
  return best;
}

Result<model::BlendWeights> fitBlend(const std::string& path, const std::string& checkpoint,
                                     const std::vector<ClipBenchmarkOptions>& pasts) {
  if (isBaselineName(checkpoint))
    return usageError(checkpoint + " is a baseline already", "blend a checkpoint's forecasts");
  BlendFitter fitter(path, checkpoint);
  for (const ClipBenchmarkOptions& past : pasts) MOCAST_TRY(fitter.addPast(past));
  return fitter.weights();
}

Result<model::BlendWeights> fitBlend(const std::string& path, const std::string& checkpoint,
                                     const ClipBenchmarkOptions& past) {
  return fitBlend(path, checkpoint, std::vector<ClipBenchmarkOptions>{past});
}

}  // namespace mocast::app
