// `mocast predict --checkpoint DIR --clip FILE --start S [--json]`: the forecast of one window
// whose first observed frame is S (at the model's rate), for the whole skeleton in mm: twin joints
// filled, constant joints from the ground truth (models.md §4.2); with the ground truth and the
// MPJPE of each predicted frame.
#include <cmath>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "app/cli.h"
#include "app/clip_options.h"
#include "app/predictors.h"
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
  ClipOptions clipOptions;
};

double round3(float v) { return std::round(double(v) * 1e3) / 1e3; }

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

int runPredict(const PredictOptions& o) {
  if (o.checkpoint.empty() == !o.zeroVelocity)
    return reportError(usageError("predict needs exactly one of --checkpoint DIR and --zero-velocity",
                                  "e.g. mocast predict --checkpoint assets/checkpoints/ltd-cmu-3d-10-25 --clip FILE --start 100"));
  auto load = o.clipOptions.toLoadOptions();
  if (!load) return reportError(load.error());
  auto clip = motion::loadClip(o.clip, *load);
  if (!clip) return reportError(clip.error());
  std::string datasetHint = clip->format == motion::Format::H36m ? "h36m" : clip->format == motion::Format::Cmu ? "cmu" : "";
  auto predictor = openPredictor(o.zeroVelocity ? std::string(kZeroVelocity) : o.checkpoint, datasetHint);
  if (!predictor) return reportError(predictor.error());
  const model::PredictorInfo& info = (*predictor)->info();
  const motion::JointSet& set = info.jointSet;
  auto clipSet = motion::jointSetFor(clip->format);
  if (!clipSet || clipSet->name != set.name) {
    std::string gives = clipSet ? clipSet->name : "a BVH skeleton of " + std::to_string(clip->skeleton.jointCount()) + " joints";
    return reportError(makeError(o.clip, 0, 0,
                                 "checkpoint expects " + std::to_string(set.nodeCount()) + " nodes (" + set.name +
                                     "); this clip gives " + gives,
                                 "use a checkpoint trained on this clip's dataset"));
  }
  motion::FkOptions fk;
  fk.zeroRoot = true;
  fk.datasetRate = true;
  motion::Positions all = motion::forwardKinematics(*clip, fk);
  const int inN = info.spec.inputN, outN = info.spec.outputN;
  int lastStart = all.frames - inN - outN;
  if (o.start < 0 || o.start > lastStart)
    return reportError(usageError("--start " + std::to_string(o.start) + " is outside the clip: at " +
                                      std::to_string(int(info.fps)) + " fps it has " + std::to_string(all.frames) +
                                      " frames, so the window (" + std::to_string(inN) + " observed + " +
                                      std::to_string(outN) + " future) can start at 0 to " + std::to_string(lastStart),
                                  "pick a start in that range"));
  std::vector<float> observed(size_t(inN) * set.nodeCount()), future(size_t(outN) * set.nodeCount());
  for (int t = 0; t < inN; ++t)
    for (size_t k = 0; k < set.used.size(); ++k)
      std::memcpy(&observed[size_t(t) * set.nodeCount() + 3 * k], all.at(o.start + t, set.used[k]), 3 * sizeof(float));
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
  std::printf("%s on %s, observed frames %d-%d at %g fps\n", info.name.c_str(), o.clip.c_str(), o.start,
              o.start + inN - 1, info.fps);
  std::printf("  frame   ms   MPJPE (mm, %d joints)\n", all.joints);
  for (int t = 0; t < outN; ++t)
    std::printf("  %5d %5d   %.2f\n", predicted.frameIndex[t], int(std::lround((t + 1) * 1000.0 / info.fps)), mpjpe[t]);
  return 0;
}

}  // namespace

CommandRun setupPredictCommand(CLI::App& parent) {
  auto o = std::make_shared<PredictOptions>();
  CLI::App* cmd = parent.add_subcommand("predict", "Forecast one window of a clip and score it");
  cmd->add_option("--checkpoint", o->checkpoint, "checkpoint folder");
  cmd->add_flag("--zero-velocity", o->zeroVelocity, "use the zero-velocity baseline instead");
  cmd->add_option("--clip", o->clip, "an H3.6M or CMU exp-map clip")->required();
  cmd->add_option("--start", o->start, "first observed frame, at the model's rate (25 Hz)")->required();
  cmd->add_flag("--json", o->json, "print {start, joint_names, predicted_mm, ground_truth_mm, mpjpe_mm}");
  o->clipOptions.addTo(cmd);
  return [o] { return runPredict(*o); };
}

}  // namespace mocast::app
