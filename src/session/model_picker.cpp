// Picking a model for a clip (see model_picker.h).
#include "session/model_picker.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

#include "model/averaged_predictor.h"
#include "model/checkpoint_meta.h"
#include "motion/fk.h"
#include "motion/joint_set.h"
#include "motion/load.h"
#include "session/blend_fit.h"
#include "session/past_backwards.h"
#include "session/predictors.h"

namespace mocast::app {

namespace {

// Fewer windows than this of the clip's past do not judge a model.
constexpr int kMinPastWindows = 3;

// The most models the pick averages (docs/viewer.md §3.9: more were never taken on the shared
// clips).
constexpr int kMaxAveraged = 3;

std::string millimetres(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f mm", v);
  return buf;
}

// Why no candidate can be chosen: every one was left out of the clip (trained on it, say).
std::string everyoneLeftOut(const ClipScore& s) {
  std::string why = "every candidate model was left out of this clip";
  for (const ClipModelScore& m : s.models)
    if (!m.baseline && !m.skipped.empty()) {
      why += " (" + m.model + ": " + m.skipped + ")";
      break;
    }
  return why;
}

Error noneScored(const std::string& path, const std::string& why) {
  return makeError(path, 0, 0, why, "name a checkpoint that can forecast it with --checkpoint");
}

// The candidates that were scored (not baselines, not left out): those a choice is made among.
std::vector<const ClipModelScore*> scoredCandidates(const ClipScore& s) {
  std::vector<const ClipModelScore*> out;
  for (const ClipModelScore& m : s.models)
    if (!m.baseline && m.skipped.empty()) out.push_back(&m);
  return out;
}

// The choice by rate: the model whose frames are nearest the clip's rate (in ratio).
Result<ModelChoice> byRate(const std::string& path, const ClipScore& s) {
  const std::vector<const ClipModelScore*> able = scoredCandidates(s);
  if (able.empty()) return noneScored(path, everyoneLeftOut(s));
  const ClipModelScore* best = *std::min_element(
      able.begin(), able.end(), [](const ClipModelScore* a, const ClipModelScore* b) {
        return std::fabs(std::log(a->fit.resampling)) < std::fabs(std::log(b->fit.resampling));
      });
  char why[240];
  std::snprintf(why, sizeof why,
                "the clip has too little past to judge the models on; %s's frames (%g Hz) are "
                "nearest its %g Hz of the %zu models that can forecast it",
                best->model.c_str(), best->fit.modelFps, best->fit.clipFps, able.size());
  return ModelChoice{best->source, best->model, why, std::nullopt};
}

// The candidates a clip can be fed to: any for a BVH clip (through a joint map), those of its own
// joint set and frame step for a dataset clip.
std::vector<std::string> fitting(const motion::Clip& clip, const std::vector<std::string>& all) {
  std::optional<motion::JointSet> own = motion::jointSetFor(clip.format);
  if (!own) return all;
  std::vector<std::string> out;
  for (const std::string& c : all)
    if (auto meta = model::readMeta(c);
        meta && meta->spec.jointSet == own->name && meta->frameStep == clip.datasetStep)
      out.push_back(c);
  return out;
}

double betterBaseline(const ClipModelScore& m) {
  return std::min(m.zeroVelocityMm, m.constantVelocityMm);
}

// The candidate furthest below the better baseline on the past, each at its own horizon, and why.
// None when no candidate was scored.
std::optional<ModelChoice> bestOnPast(const ClipScore& score, int before) {
  const std::vector<const ClipModelScore*> judged = scoredCandidates(score);
  if (judged.empty()) return std::nullopt;
  const ClipModelScore* best = *std::min_element(
      judged.begin(), judged.end(), [](const ClipModelScore* a, const ClipModelScore* b) {
        return a->meanMm / betterBaseline(*a) < b->meanMm / betterBaseline(*b);
      });
  const double baseline = betterBaseline(*best);
  const double percent = std::fabs(100.0 * (1.0 - best->meanMm / baseline));
  char margin[64];  // a margin under 10% keeps a decimal: "0.3% below", not "0% below"
  std::snprintf(margin, sizeof margin, percent < 10 ? "%.1f%% %s" : "%.0f%% %s", percent,
                best->meanMm < baseline ? "below" : "above");
  std::string why =
      "on " + std::to_string(best->windows) + " windows of the clip before frame " +
      std::to_string(before) + " it forecast " + millimetres(best->meanMm) + " over " +
      std::to_string(int(std::lround(best->horizonMs))) + " ms, " + margin +
      " the better baseline (" + millimetres(baseline) +
      (best->meanMm < baseline ? "), the widest margin of the " : "), the closest of the ") +
      std::to_string(judged.size()) + " models judged";
  // A pick that loses to a baseline on the past is the best there is, not a good forecast.
  if (best->meanMm >= baseline)
    why += "; no committed model beats that baseline on this clip, so trust its forecasts less";
  for (const std::string& w : best->fit.warnings) why += "; " + w;
  return ModelChoice{best->source, best->model, why, std::nullopt};
}

double belowBaseline(const ClipModelScore& m) {
  return m.meanMm / betterBaseline(m);
}

// Whether two checkpoints forecast the same window at the same rate (so can be averaged).
bool averageable(const std::string& a, const std::string& b) {
  auto ma = model::readMeta(a), mb = model::readMeta(b);
  return ma && mb && model::canAverage(model::infoFromMeta(*ma, a), model::infoFromMeta(*mb, b));
}

// The candidates after `best` on the past, best first, that can be averaged with it.
std::vector<const ClipModelScore*> runnersUp(const ClipScore& score, const ClipModelScore& best) {
  std::vector<const ClipModelScore*> judged = scoredCandidates(score), out;
  std::sort(judged.begin(), judged.end(), [](const ClipModelScore* a, const ClipModelScore* b) {
    return belowBaseline(*a) < belowBaseline(*b);
  });
  for (const ClipModelScore* m : judged)
    if (m->source != best.source && averageable(best.source, m->source)) out.push_back(m);
  return out;
}

// Each candidate scored on its own, so at its own horizon beside the baselines at that horizon:
// what the viewer shows for it, and what eval --clips --pick scores. One row per candidate.
Result<ClipScore> scoreEachOnItsHorizon(const std::string& path,
                                        const std::vector<std::string>& candidates,
                                        const ClipBenchmarkOptions& options) {
  ClipScore all;
  for (const std::string& c : candidates) {
    MOCAST_ASSIGN_OR_RETURN(ClipScore own, scoreClip(path, {c}, options));
    if (all.models.empty() || (!all.skipped.empty() && own.skipped.empty())) {
      std::vector<ClipModelScore> kept = std::move(all.models);
      all = own;
      all.models = std::move(kept);
    }
    all.windows = std::max(all.windows, own.windows);
    all.models.push_back(own.models.front());
  }
  return all;
}

// `candidates` scored on every past in `pasts` (scoreClip), their windows pooled.
Result<ClipScore> scoreOnPasts(const std::string& path, const std::vector<std::string>& candidates,
                               const std::vector<ClipBenchmarkOptions>& pasts) {
  MOCAST_ASSIGN_OR_RETURN(ClipScore score, scoreClip(path, candidates, pasts.front()));
  for (size_t i = 1; i < pasts.size(); ++i) {
    MOCAST_ASSIGN_OR_RETURN(ClipScore more, scoreClip(path, candidates, pasts[i]));
    score = withWindowsOf(std::move(score), more);
  }
  return score;
}

// The choice averaged with the runners-up in `judgedOn`, one by one, while each makes the average
// better on `pasts`, up to kMaxAveraged models (model/averaged_predictor.h): the choice then
// becomes the average, named "A + B".
Status averageWithRunnersUp(const std::string& path, const ClipScore& judgedOn, ModelChoice& choice,
                            const std::vector<ClipBenchmarkOptions>& pasts) {
  const ClipModelScore* best = nullptr;
  for (const ClipModelScore& m : judgedOn.models)
    if (m.source == choice.checkpoint) best = &m;
  if (best == nullptr) return okStatus();
  std::string members = best->source, names;
  double ratio = belowBaseline(*best), meanMm = best->meanMm;
  int count = 1;
  for (const ClipModelScore* next : runnersUp(judgedOn, *best)) {
    if (count >= kMaxAveraged) break;
    const std::string tried = members + model::kAverageJoin + next->source;
    MOCAST_ASSIGN_OR_RETURN(ClipScore together, scoreOnPasts(path, {tried}, pasts));
    const ClipModelScore& mean = together.models.front();
    if (!mean.skipped.empty() || belowBaseline(mean) >= ratio) break;
    members = tried, ratio = belowBaseline(mean), meanMm = mean.meanMm, ++count;
    names += (names.empty() ? "" : " and ") + next->model;
    choice.name = mean.model;
  }
  if (count == 1) return okStatus();
  choice.checkpoint = members;
  choice.why += "; averaged with " + names + ", the next best, which together forecast " +
                millimetres(meanMm) + " on the same past" +
                (pasts.size() > 1 ? " and on it played backwards" : "");
  return okStatus();
}

// The choice averaged with the runners-up, judged on the past as it was, and for a figure in
// place on that past played backwards too (docs/viewer.md §3.10).
Status averageOnPast(const std::string& path, const std::vector<std::string>& candidates,
                     const motion::Clip& clip, const ClipBenchmarkOptions& past,
                     PastJudgement& judged) {
  if (!staysInPlace(clip, past.endFrame))
    return averageWithRunnersUp(path, judged.past, *judged.choice, {past});
  const ClipBenchmarkOptions backwards = playedBackwards(past, clip);
  MOCAST_ASSIGN_OR_RETURN(ClipScore back, scoreEachOnItsHorizon(path, candidates, backwards));
  return averageWithRunnersUp(path, withWindowsOf(judged.past, back), *judged.choice,
                              {past, backwards});
}

}  // namespace

Result<PastJudgement> judgeOnPast(const std::string& path, const std::vector<std::string>& all,
                                  int before, const ClipBenchmarkOptions& options) {
  MOCAST_ASSIGN_OR_RETURN(motion::Clip clip, motion::loadClip(path, options.load));
  const std::vector<std::string> candidates = fitting(clip, all);
  if (candidates.empty())
    return makeError(path, 0, 0, "no committed model fits this clip",
                     "name one with --checkpoint, or check assets/checkpoints");
  ClipBenchmarkOptions past = options;
  // Half of the frames the session holds: a dataset clip's are every datasetStep-th of the file's.
  const int sessionFrames = motion::framesAtRate(clip, clip.format != motion::Format::Bvh);
  past.endFrame = before >= 0 ? before : sessionFrames / 2;
  past.minWindows = 10;
  MOCAST_ASSIGN_OR_RETURN(ClipScore score, scoreEachOnItsHorizon(path, candidates, past));
  PastJudgement judged{std::move(score), past.endFrame, std::nullopt, ""};
  if (judged.past.skipped.empty() && judged.past.windows >= kMinPastWindows) {
    judged.choice = bestOnPast(judged.past, past.endFrame);
    if (!judged.choice) judged.leftOut = everyoneLeftOut(judged.past);
  }
  if (judged.choice && options.average)
    MOCAST_TRY(averageOnPast(path, candidates, clip, past, judged));
  if (judged.choice && options.blend) {
    MOCAST_ASSIGN_OR_RETURN(judged.choice->blend, fitBlend(path, judged.choice->checkpoint,
                                                           {past, playedBackwards(past, clip)}));
    judged.choice->why +=
        "; blended with the baselines by weights fit on the same past and on it played "
        "backwards (" +
        judged.choice->blend->describe() + ")";
  }
  return judged;
}

Result<ModelChoice> pickByRate(const std::string& path, const PastJudgement& judged,
                               const ClipBenchmarkOptions& options) {
  if (!judged.leftOut.empty()) return noneScored(path, judged.leftOut);
  // Judged by rate, on the models the whole clip can feed.
  std::vector<std::string> candidates;
  for (const ClipModelScore& m : judged.past.models)
    if (!m.baseline) candidates.push_back(m.source);
  MOCAST_ASSIGN_OR_RETURN(ClipScore whole, scoreClip(path, candidates, options));
  if (!whole.skipped.empty())
    return makeError(path, 0, 0, whole.skipped + " by any committed model",
                     "forecast a longer clip");
  return byRate(path, whole);
}

Result<ModelChoice> pickModel(const std::string& path, const std::vector<std::string>& all,
                              int before, const ClipBenchmarkOptions& options) {
  MOCAST_ASSIGN_OR_RETURN(PastJudgement judged, judgeOnPast(path, all, before, options));
  if (judged.choice) return *judged.choice;
  return pickByRate(path, judged, options);
}

Result<std::unique_ptr<model::Predictor>> openChoice(const ModelChoice& choice,
                                                     model::Dataset datasetHint,
                                                     model::Precision precision) {
  MOCAST_ASSIGN_OR_RETURN(auto model,
                          openPredictor(choice.checkpoint, datasetHint, nullptr, precision));
  if (!choice.blend) return model;
  return model::makeBlended(std::shared_ptr<model::Predictor>(std::move(model)), *choice.blend);
}

}  // namespace mocast::app
