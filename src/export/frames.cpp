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

namespace {

// Which clip frame each exported frame shows, and from which window and step.
Status chooseFrames(const Session& session, int horizon, ExportFrames& out) {
  const int inN = session.inputN(), outN = session.outputN();
  if (out.range == ExportRange::Window) {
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
  return okStatus();
}

ExportSequence emptySequence(const ExportFrames& out, int joints) {
  ExportSequence q;
  q.positions.resize(int(out.frames.size()), joints);
  q.positions.fps = out.fps;
  q.mpjpe.assign(out.frames.size(), kNotPredicted);
  return q;
}

ExportSequence truthSequence(const Session& session, const ExportFrames& out) {
  const int joints = session.truth().joints;
  ExportSequence truth = emptySequence(out, joints);
  truth.name = "ground truth";
  truth.source = session.clip().path;
  truth.color = palette().groundTruth;
  for (size_t k = 0; k < out.frames.size(); ++k) {
    std::memcpy(truth.positions.at(int(k), 0), session.truth().frame(out.frames[k].frame),
                sizeof(float) * 3 * joints);
    truth.positions.frameIndex[k] = out.frames[k].frame;
  }
  return truth;
}

// Track `t` at every exported frame: the ground truth it was given while observed, its
// forecast after, and its last pose past a horizon shorter than the others'.
ExportSequence trackSequence(Session& session, size_t t, const ExportFrames& out,
                             const ExportSequence& truth) {
  const int joints = session.truth().joints;
  const size_t poseBytes = sizeof(float) * 3 * size_t(joints);
  const Track& track = session.tracks()[t];
  ExportSequence q = emptySequence(out, joints);
  q.name = track.name;
  q.source = track.source;
  q.color = track.color;
  q.positions.frameIndex = truth.positions.frameIndex;
  for (int k = 0; k < int(out.frames.size()); ++k) {
    const ExportFrame& f = out.frames[size_t(k)];
    auto forecast = session.forecast(t, f.windowStart);
    if (f.step <= 0 || !forecast) {
      std::memcpy(q.positions.at(k, 0), truth.positions.at(k, 0), poseBytes);
    } else if (f.step > forecast->predicted.frames) {
      std::memcpy(q.positions.at(k, 0), forecast->predicted.frame(forecast->predicted.frames - 1),
                  poseBytes);
    } else {
      std::memcpy(q.positions.at(k, 0), forecast->predicted.frame(f.step - 1), poseBytes);
      q.mpjpe[size_t(k)] = forecast->mpjpe[size_t(f.step - 1)];
    }
  }
  return q;
}

}  // namespace

Result<ExportFrames> collectExportFrames(Session& session, ExportRange range, int horizon) {
  ExportFrames out;
  out.range = range;
  out.fps = session.fps();
  MOCAST_TRY(chooseFrames(session, horizon, out));
  out.sequences.push_back(truthSequence(session, out));
  for (size_t t = 0; t < session.tracks().size(); ++t)
    out.sequences.push_back(trackSequence(session, t, out, out.sequences.front()));
  return out;
}

}  // namespace mocast::app
