// Export frame collection (see frames.h).
#include "export/frames.h"

#include <cmath>
#include <cstring>

#include "base/user_error.h"
#include "scene/palette.h"

namespace mocast::app {

float ExportSequence::meanMpjpe() const {
  double sum = 0;
  int n = 0;
  for (float e : mpjpe)
    if (!std::isnan(e)) sum += e, ++n;
  return n ? float(sum / n) : kNotPredicted;
}

Result<ExportFrames> collectExportFrames(Session& session, ExportRange range, int horizon) {
  ExportFrames out;
  out.range = range;
  out.fps = session.fps();
  const int inN = session.inputN(), outN = session.outputN();
  if (range == ExportRange::Window) {
    const int s = session.windowStart();
    for (int k = 0; k < inN + outN; ++k) out.frames.push_back({s + k, s, k - inN + 1});
  } else {
    if (horizon < 1 || horizon > outN)
      return usageError(
          "--horizon " + std::to_string(horizon) + " is outside 1.." + std::to_string(outN),
          "pick a forecast step the models predict");
    // Frame f shows the forecast made from the window starting at f - inputN - horizon + 1.
    for (int s = 0; s <= session.lastStart(); ++s)
      out.frames.push_back({s + inN + horizon - 1, s, horizon});
  }
  if (out.frames.empty() || out.frames.back().frame >= session.frameCount())
    return usageError(
        "the clip is too short for one window of " + std::to_string(inN + outN) + " frames",
        "pick a longer clip");
  const int joints = session.truth().joints, n = int(out.frames.size());
  auto init = [&](ExportSequence& q) {
    q.positions.resize(n, joints);
    q.positions.fps = out.fps;
    q.mpjpe.assign(size_t(n), kNotPredicted);
  };
  ExportSequence truth;
  truth.name = "ground truth";
  truth.source = session.clip().path;
  truth.color = palette().groundTruth;
  init(truth);
  for (int k = 0; k < n; ++k) {
    std::memcpy(truth.positions.at(k, 0), session.truth().frame(out.frames[size_t(k)].frame),
                sizeof(float) * 3 * joints);
    truth.positions.frameIndex[size_t(k)] = out.frames[size_t(k)].frame;
  }
  out.sequences.push_back(truth);
  for (size_t t = 0; t < session.tracks().size(); ++t) {
    const Track& track = session.tracks()[t];
    ExportSequence q;
    q.name = track.name;
    q.source = track.source;
    q.color = track.color;
    init(q);
    q.positions.frameIndex = truth.positions.frameIndex;
    for (int k = 0; k < n; ++k) {
      const ExportFrame& f = out.frames[size_t(k)];
      auto forecast = session.forecast(t, f.windowStart);
      if (f.step <= 0 || !forecast) {
        // Observed: the model shows the ground truth it was given.
        std::memcpy(q.positions.at(k, 0), truth.positions.at(k, 0), sizeof(float) * 3 * joints);
        continue;
      }
      if (f.step >
          forecast->predicted.frames) {  // a shorter horizon than the others: hold its last pose
        std::memcpy(q.positions.at(k, 0), forecast->predicted.frame(forecast->predicted.frames - 1),
                    sizeof(float) * 3 * joints);
        continue;
      }
      std::memcpy(q.positions.at(k, 0), forecast->predicted.frame(f.step - 1),
                  sizeof(float) * 3 * joints);
      q.mpjpe[size_t(k)] = forecast->mpjpe[size_t(f.step - 1)];
    }
    out.sequences.push_back(std::move(q));
  }
  return out;
}

}  // namespace mocast::app
