// `mocast predict --checkpoint DIR --clip FILE --start S [--json]`: the forecast of one window
// whose first observed frame is S (at the model's rate), for the whole skeleton in mm: twin joints
// filled, constant joints from the ground truth (docs/models.md §6.1); with the ground truth and the
// MPJPE of each predicted frame. A BVH clip goes through its joint map (the session does it): S
// and the frames are then the clip's own, and the MPJPE covers the mapped joints.
#include <cmath>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "cli/command_table.h"
#include "cli/clip_options.h"
#include "cli/precision_option.h"
#include "session/predictors.h"
#include "session/session.h"
#include "motion/fk.h"
#include "motion/load.h"
#include "motion/metrics.h"

namespace mocast::app {

namespace {

struct PredictOptions {
  std::string checkpoint;
  bool zeroVelocity = false;
  std::string clip;
  int start = -1;
  bool json = false;
  model::Precision precision = model::Precision::Float32;
  ClipOptions clipOptions;
};

double round3(float v) {
  return std::round(double(v) * 1e3) / 1e3;
}

nlohmann::json framesJson(const motion::Positions& p) {
  nlohmann::json out = nlohmann::json::array();
  for (int f = 0; f < p.frames; ++f) {
    nlohmann::json frame = nlohmann::json::array();
    for (int j = 0; j < p.joints; ++j) {
      const float* q = p.at(f, j);
      frame.push_back({round3(q[0]), round3(q[1]), round3(q[2])});
    }
    out.push_back(std::move(frame));
  }
  return out;
}

// A BVH clip: the session maps it to the model's joint set and brings the forecast back.
int runMappedPredict(const PredictOptions& o) {
  auto load = o.clipOptions.toLoadOptions();
  if (!load) return reportError(load.error());
  auto mapping = o.clipOptions.toMappingOptions();
  if (!mapping) return reportError(mapping.error());
  Session session;
  if (Status s = session.openClip(o.clip, *load, *mapping); !s.ok()) return reportError(s.error());
  auto predictor = openPredictor(o.zeroVelocity ? std::string(kZeroVelocity) : o.checkpoint,
                                 datasetHint(motion::Format::Bvh), nullptr, o.precision);
  if (!predictor) return reportError(predictor.error());
  std::string name = (*predictor)->info().name;
  if (Status s =
          session.addTrack(std::move(*predictor), o.zeroVelocity ? kZeroVelocity : o.checkpoint);
      !s.ok())
    return reportError(s.error());
  const motion::MappedMotion& m = *session.mapped();
  if (o.start < 0 || o.start > session.lastStart())
    return reportError(usageError(
        "--start " + std::to_string(o.start) + " is outside the clip: at its " +
            std::to_string(int(session.fps())) + " fps it has " +
            std::to_string(session.frameCount()) + " frames, so the window (" +
            std::to_string(session.inputN()) + " observed + " + std::to_string(session.outputN()) +
            " shown) can start at 0 to " + std::to_string(session.lastStart()),
        "pick a start in that range (BVH starts count the clip's own frames)"));
  auto f = session.forecast(0, o.start);
  const motion::Positions& all = session.truth();
  motion::Positions truth;
  truth.resize(f->predicted.frames, all.joints);
  for (int t = 0; t < truth.frames; ++t)
    std::memcpy(truth.at(t, 0), all.at(f->predicted.frameIndex[size_t(t)], 0),
                sizeof(float) * 3 * all.joints);
  const motion::MapBinding& b = m.binding();
  std::vector<std::string> scored;
  for (int k : m.scoredJoints()) scored.push_back(session.jointNames()[size_t(k)]);
  if (o.json) {
    nlohmann::json errors = nlohmann::json::array();
    for (float e : f->mpjpe) errors.push_back(std::round(double(e) * 1e4) / 1e4);
    std::cout << nlohmann::json{{"start", o.start},
                                {"model", name},
                                {"fps", session.fps()},
                                {"model_fps", m.modelFps()},
                                {"input_n", session.inputN()},
                                {"map", b.map.name},
                                {"bone_scale", m.scaleBones()},
                                {"frames", f->predicted.frameIndex},
                                {"joint_names", session.jointNames()},
                                {"scored_joints", scored},
                                {"predicted_mm", framesJson(f->predicted)},
                                {"ground_truth_mm", framesJson(truth)},
                                {"mpjpe_mm", errors}}
                     .dump()
              << "\n";
    return 0;
  }
  std::printf("%s on %s through %s (%s), observed frames %d-%d at %g fps, model at %g Hz\n",
              name.c_str(), o.clip.c_str(), b.map.name.c_str(),
              m.scaleBones() ? "scaled to the model's bones" : "own bone lengths", o.start,
              o.start + session.inputN() - 1, session.fps(), m.modelFps());
  std::printf("  frame   ms   MPJPE (mm, %zu mapped joints)\n", scored.size());
  for (int t = 0; t < f->predicted.frames; ++t)
    std::printf("  %5d %5d   %.2f\n", f->predicted.frameIndex[size_t(t)],
                int(std::lround((t + 1) * 1000.0 / session.fps())), f->mpjpe[size_t(t)]);
  return 0;
}

int runPredict(const PredictOptions& o) {
  if (o.checkpoint.empty() == !o.zeroVelocity)
    return reportError(
        usageError("predict needs exactly one of --checkpoint DIR and --zero-velocity",
                   "e.g. mocast predict --checkpoint assets/checkpoints/ltd-cmu-3d-10-25 --clip "
                   "FILE --start 100"));
  auto load = o.clipOptions.toLoadOptions();
  if (!load) return reportError(load.error());
  auto clip = motion::loadClip(o.clip, *load);
  if (!clip) return reportError(clip.error());
  if (clip->format == motion::Format::Bvh) return runMappedPredict(o);
  std::string datasetHint = clip->format == motion::Format::H36m  ? "h36m"
                            : clip->format == motion::Format::Cmu ? "cmu"
                                                                  : "";
  auto predictor = openPredictor(o.zeroVelocity ? std::string(kZeroVelocity) : o.checkpoint,
                                 datasetHint, nullptr, o.precision);
  if (!predictor) return reportError(predictor.error());
  const model::PredictorInfo& info = (*predictor)->info();
  const motion::JointSet& set = info.jointSet;
  auto clipSet = motion::jointSetFor(clip->format);
  if (!clipSet || clipSet->name != set.name) {
    std::string gives =
        clipSet ? clipSet->name
                : "a BVH skeleton of " + std::to_string(clip->skeleton.jointCount()) + " joints";
    return reportError(makeError(o.clip, 0, 0,
                                 "checkpoint expects " + std::to_string(set.nodeCount()) +
                                     " nodes (" + set.name + "); this clip gives " + gives,
                                 "use a checkpoint trained on this clip's dataset"));
  }
  motion::FkOptions fk;
  fk.zeroRoot = true;
  fk.datasetRate = true;
  motion::Positions all = motion::forwardKinematics(*clip, fk);
  const int inN = info.spec.inputN, outN = info.spec.outputN;
  int lastStart = all.frames - inN - outN;
  if (o.start < 0 || o.start > lastStart)
    return reportError(usageError(
        "--start " + std::to_string(o.start) + " is outside the clip: at " +
            std::to_string(int(info.fps)) + " fps it has " + std::to_string(all.frames) +
            " frames, so the window (" + std::to_string(inN) + " observed + " +
            std::to_string(outN) + " future) can start at 0 to " + std::to_string(lastStart),
        "pick a start in that range"));
  std::vector<float> observed(size_t(inN) * set.nodeCount()),
      future(size_t(outN) * set.nodeCount());
  for (int t = 0; t < inN; ++t)
    for (size_t k = 0; k < set.used.size(); ++k)
      std::memcpy(&observed[size_t(t) * set.nodeCount() + 3 * k], all.at(o.start + t, set.used[k]),
                  3 * sizeof(float));
  (*predictor)->predictNodes(observed.data(), 1, future.data());
  motion::Positions truth, predicted;
  truth.resize(outN, all.joints);
  predicted.resize(outN, all.joints);
  truth.fps = predicted.fps = info.fps;
  for (int t = 0; t < outN; ++t) {
    int frame = o.start + inN + t;
    std::memcpy(truth.at(t, 0), all.at(frame, 0), sizeof(float) * 3 * all.joints);
    std::memcpy(predicted.at(t, 0), all.at(frame, 0), sizeof(float) * 3 * all.joints);
    model::scatterNodes(set, &future[size_t(t) * set.nodeCount()], predicted.at(t, 0));
    truth.frameIndex[t] = predicted.frameIndex[t] = frame;
  }
  std::vector<float> mpjpe = motion::mpjpePerFrame(predicted, truth);
  if (o.json) {
    nlohmann::json errors = nlohmann::json::array();
    for (float e : mpjpe) errors.push_back(std::round(double(e) * 1e4) / 1e4);
    std::cout << nlohmann::json{{"start", o.start},
                                {"model", info.name},
                                {"fps", info.fps},
                                {"input_n", inN},
                                {"frames", predicted.frameIndex},
                                {"joint_names", clip->skeleton.names()},
                                {"predicted_mm", framesJson(predicted)},
                                {"ground_truth_mm", framesJson(truth)},
                                {"mpjpe_mm", errors}}
                     .dump()
              << "\n";
    return 0;
  }
  std::printf("%s on %s, observed frames %d-%d at %g fps\n", info.name.c_str(), o.clip.c_str(),
              o.start, o.start + inN - 1, info.fps);
  std::printf("  frame   ms   MPJPE (mm, %d joints)\n", all.joints);
  for (int t = 0; t < outN; ++t)
    std::printf("  %5d %5d   %.2f\n", predicted.frameIndex[t],
                int(std::lround((t + 1) * 1000.0 / info.fps)), mpjpe[t]);
  return 0;
}

}  // namespace

CommandRun setupPredictCommand(CLI::App* cmd) {
  auto o = std::make_shared<PredictOptions>();
  cmd->add_option("--checkpoint", o->checkpoint, "checkpoint folder");
  cmd->add_flag("--zero-velocity", o->zeroVelocity, "use the zero-velocity baseline instead");
  cmd->add_option("--clip", o->clip,
                  "an H3.6M or CMU exp-map clip, or a BVH clip (through a joint map)")
      ->required();
  cmd->add_option("--start", o->start,
                  "first observed frame, at the model's rate (25 Hz); a BVH clip's own frame")
      ->required();
  cmd->add_flag("--json", o->json,
                "print {start, joint_names, predicted_mm, ground_truth_mm, mpjpe_mm}");
  addPrecisionOption(cmd, o->precision);
  o->clipOptions.addTo(cmd, true);
  return [o] { return runPredict(*o); };
}

}  // namespace mocast::app
