// `mocast predict --checkpoint DIR --clip FILE --start S [--json]`: the forecast of one window
// whose first observed frame is S (at the model's rate), for the whole skeleton in mm: twin joints
// filled, constant joints from the ground truth (docs/models.md §6.1); with the ground truth and
// the MPJPE of each predicted frame. A BVH clip goes through its joint map (the session does it): S
// and the frames are then the clip's own, and the MPJPE covers the mapped joints.
#include <cmath>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <memory>
#include <optional>

#include <nlohmann/json.hpp>

#include "cli/clip_options.h"
#include "cli/command_table.h"
#include "cli/pick_options.h"
#include "cli/positions_json.h"
#include "cli/precision_option.h"
#include "session/model_fit.h"
#include "session/model_picker.h"
#include "session/predictors.h"
#include "session/session.h"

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
  bool blend = true;  // a picked model is blended with the baselines (--no-blend)
};

// The ground truth of the frames `f` predicts.
motion::Positions truthOf(const Session& session, const Forecast& f) {
  const motion::Positions& all = session.truth();
  motion::Positions truth;
  truth.resize(f.predicted.frames, all.joints);
  truth.fps = all.fps;
  for (int t = 0; t < truth.frames; ++t) {
    std::memcpy(truth.at(t, 0), all.at(f.predicted.frameIndex[size_t(t)], 0),
                sizeof(float) * 3 * all.joints);
    truth.frameIndex[size_t(t)] = f.predicted.frameIndex[size_t(t)];
  }
  return truth;
}

// The model asked for: the picker's choice, the checkpoint named, or the zero-velocity baseline.
std::string askedSource(const PredictOptions& o, const std::optional<ModelChoice>& picked) {
  if (picked) return picked->checkpoint;
  return o.zeroVelocity ? std::string(kZeroVelocity) : o.checkpoint;
}

// The session with the clip and the one model, and the start checked against the clip.
Status openPredictSession(const PredictOptions& o, const std::optional<ModelChoice>& picked,
                          Session& session) {
  MOCAST_ASSIGN_OR_RETURN(motion::LoadOptions load, o.clipOptions.toLoadOptions());
  MOCAST_ASSIGN_OR_RETURN(motion::MappingOptions mapping, o.clipOptions.toMappingOptions());
  MOCAST_TRY(session.openClip(o.clip, load, mapping));
  const model::Dataset hint = datasetHint(session.clip().format);
  const std::string source = askedSource(o, picked);
  // A pick opens blended with the baselines where it says so.
  MOCAST_ASSIGN_OR_RETURN(auto predictor, picked
                                              ? openChoice(*picked, hint, o.precision)
                                              : openPredictor(source, hint, nullptr, o.precision));
  MOCAST_TRY(session.addTrack(std::move(predictor), source));
  if (o.start >= 0 && o.start <= session.lastStart()) return okStatus();
  const bool bvh = session.mapped() != nullptr;
  return usageError("--start " + std::to_string(o.start) + " is outside the clip: at " +
                        std::to_string(int(session.fps())) + " fps it has " +
                        std::to_string(session.frameCount()) + " frames, so the window (" +
                        std::to_string(session.inputN()) + " observed + " +
                        std::to_string(session.outputN()) + " predicted) can start at 0 to " +
                        std::to_string(session.lastStart()),
                    bvh ? "pick a start in that range (BVH starts count the clip's own frames)"
                        : "pick a start in that range");
}

nlohmann::json predictJson(const PredictOptions& o, const Session& session, const Forecast& f) {
  nlohmann::json errors = nlohmann::json::array();
  for (float e : f.mpjpe) errors.push_back(std::round(double(e) * 1e4) / 1e4);
  nlohmann::json out = {{"start", o.start},
                        {"model", session.tracks().front().name},
                        {"fps", session.fps()},
                        {"input_n", session.inputN()},
                        {"frames", f.predicted.frameIndex},
                        {"joint_names", session.jointNames()},
                        {"predicted_mm", positionsJson(f.predicted, 3)},
                        {"ground_truth_mm", positionsJson(truthOf(session, f), 3)},
                        {"mpjpe_mm", errors}};
  if (const motion::MappedMotion* m = session.mapped()) {
    std::vector<std::string> scored;
    for (int k : m->scoredJoints()) scored.push_back(session.jointNames()[size_t(k)]);
    out["model_fps"] = m->modelFps();
    out["map"] = m->binding().map.name;
    out["bone_scale"] = m->scaleBones();
    out["scored_joints"] = scored;
  }
  return out;
}

void printPredictText(const PredictOptions& o, const Session& session, const Forecast& f) {
  const std::string& name = session.tracks().front().name;
  const motion::MappedMotion* m = session.mapped();
  std::printf("%s on %s", name.c_str(), o.clip.c_str());
  if (m)
    std::printf(" through %s (%s)", m->binding().map.name.c_str(),
                m->scaleBones() ? "scaled to the model's bones" : "own bone lengths");
  std::printf(", observed frames %d-%d at %g fps", o.start, o.start + session.inputN() - 1,
              session.fps());
  if (m) std::printf(", model at %g Hz", m->modelFps());
  std::printf("\n");
  if (m)
    std::printf("  frame   ms   MPJPE (mm, %zu mapped joints)\n", m->scoredJoints().size());
  else
    std::printf("  frame   ms   MPJPE (mm, %d joints)\n", session.truth().joints);
  for (int t = 0; t < f.predicted.frames; ++t)
    std::printf("  %5d %5d   %.2f\n", f.predicted.frameIndex[size_t(t)],
                int(std::lround((t + 1) * 1000.0 / session.fps())), f.mpjpe[size_t(t)]);
}

int runPredict(PredictOptions& o) {
  if (!o.checkpoint.empty() && o.zeroVelocity)
    return reportError(
        usageError("predict takes one model: --checkpoint DIR or --zero-velocity, not both",
                   "leave both out to let mocast pick the committed model that fits the clip"));
  std::optional<ModelChoice> picked;
  if (o.checkpoint.empty() && !o.zeroVelocity) {
    // With no model named: the committed model that forecast the clip's past best (before
    // --start).
    auto choice = pickForClip(o.clip, o.clipOptions, o.precision, o.blend, o.start);
    if (!choice) return reportError(choice.error());
    picked = *choice;
    if (!o.json) sayPick(*choice);
  }
  Session session;
  if (Status s = openPredictSession(o, picked, session); !s.ok()) return reportError(s.error());
  std::shared_ptr<const Forecast> f = session.forecast(0, o.start);
  const ModelFit fit = modelFit(session, session.tracks().front().predictor->info());
  if (o.json) {
    nlohmann::json j = predictJson(o, session, *f);
    j["fit"] = {{"model_fps", fit.modelFps},    {"clip_fps", fit.clipFps},
                {"resampling", fit.resampling}, {"covered", fit.covered},
                {"required", fit.required},     {"synthesized", fit.synthesized},
                {"warnings", fit.warnings}};
    if (picked)
      j["picked"] = {
          {"checkpoint", picked->checkpoint},
          {"why", picked->why},
          {"blend", picked->blend ? nlohmann::json(picked->blend->describe()) : nullptr}};
    std::cout << j.dump() << "\n";
  } else {
    printPredictText(o, session, *f);
    for (const std::string& w : fit.warnings) std::printf("  warning: %s\n", w.c_str());
  }
  return 0;
}

}  // namespace

CommandRun setupPredictCommand(CLI::App* cmd) {
  auto o = std::make_shared<PredictOptions>();
  cmd->add_option("--checkpoint", o->checkpoint,
                  "checkpoint folder (default: the committed model that fits the clip best)");
  cmd->add_flag("--zero-velocity", o->zeroVelocity, "use the zero-velocity baseline instead");
  cmd->add_option("--clip", o->clip,
                  "an H3.6M or CMU exp-map clip, or a BVH clip (through a joint map)")
      ->required();
  cmd->add_option("--start", o->start, kStartHelp)->required();
  cmd->add_flag("--json", o->json,
                "print {start, joint_names, predicted_mm, ground_truth_mm, mpjpe_mm}");
  addPrecisionOption(cmd, o->precision);
  addBlendOption(cmd, o->blend);
  o->clipOptions.addTo(cmd, true);
  return [o] { return runPredict(*o); };
}

}  // namespace mocast::app
