// eval --clips (see eval_clips.h).
#include "cli/eval_clips.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <iostream>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

#include <nlohmann/json.hpp>

#include "base/heap_policy.h"
#include "base/user_error.h"
#include "motion/load.h"
#include "session/clip_benchmark.h"
#include "session/model_picker.h"
#include "session/model_plugin.h"
#include "session/predictors.h"

namespace mocast::app {

namespace fs = std::filesystem;

namespace {

// Every clip the arguments name: files as given, folders' .bvh and .txt files (not recursive),
// sorted.
Result<std::vector<std::string>> listClips(const std::vector<std::string>& args) {
  std::vector<std::string> out;
  for (const std::string& a : args) {
    std::error_code ec;
    if (!fs::is_directory(a, ec)) {
      out.push_back(a);
      continue;
    }
    std::vector<std::string> inside;
    for (const auto& e : fs::directory_iterator(a, ec))
      if (e.is_regular_file() && (e.path().extension() == ".bvh" || e.path().extension() == ".txt"))
        inside.push_back(e.path().string());
    if (inside.empty())
      return makeError(a, 0, 0, "no .bvh or .txt clips in this folder",
                       "name clip files, or a folder that holds some");
    std::sort(inside.begin(), inside.end());
    out.insert(out.end(), inside.begin(), inside.end());
  }
  return out;
}

// Runs `work` on every clip with `workers` threads side by side (the clips are independent: each
// call opens its own models), and hands each result to `ready` in the clips' order as soon as it
// and those before it are done, so that the output streams as it did one clip at a time. The
// first error in that order stops the run and is returned.
template <class T>
Status forEachClip(const std::vector<std::string>& clips, int workers,
                   const std::function<Result<T>(const std::string&)>& work,
                   const std::function<void(T&)>& ready) {
  std::vector<std::optional<Result<T>>> results(clips.size());
  std::mutex lock;
  size_t next = 0, handed = 0;
  bool failed = false;
  auto handOn = [&] {  // under `lock`
    for (; handed < results.size() && results[handed]; ++handed) {
      if (!results[handed]->ok()) {
        failed = true;
        return;
      }
      ready(results[handed]->value());
    }
  };
  auto run = [&] {
    for (;;) {
      size_t i = 0;
      {
        std::lock_guard<std::mutex> guard(lock);
        if (failed || next >= clips.size()) return;
        i = next++;
      }
      Result<T> r = work(clips[i]);
      std::lock_guard<std::mutex> guard(lock);
      results[i] = std::move(r);
      handOn();
    }
  };
  std::vector<std::thread> pool;
  for (int w = 1; w < std::min<int>(workers, int(clips.size())); ++w) pool.emplace_back(run);
  run();
  for (std::thread& t : pool) t.join();
  if (failed) return results[handed]->error();
  return okStatus();
}

nlohmann::json scoreJson(const ClipScore& s) {
  nlohmann::json models = nlohmann::json::array();
  for (const ClipModelScore& m : s.models)
    models.push_back({{"model", m.model},
                      {"source", m.source},
                      {"joint_set", m.jointSet},
                      {"baseline", m.baseline},
                      {"mean_mm", m.meanMm},
                      {"last_mm", m.lastMm},
                      {"zero_velocity_mm", m.zeroVelocityMm},
                      {"constant_velocity_mm", m.constantVelocityMm},
                      {"map", m.fit.map},
                      {"model_fps", m.fit.modelFps},
                      {"resampling", m.fit.resampling},
                      {"synthesized", m.fit.synthesized},
                      {"warnings", m.fit.warnings},
                      {"skipped", m.skipped}});
  return {{"clip", s.clip},
          {"fps", s.fps},
          {"windows", s.windows},
          {"step", s.step},
          {"horizon_ms", s.horizonMs},
          {"horizon_frames", s.horizonFrames},
          {"models", models},
          {"skipped", s.skipped}};
}

// --pick: the choice on the clip's first half, its score on the second half; for a clip too short
// to judge on, the choice by rate (which sees none of its motion), scored on the whole clip; or
// why the clip was skipped.
struct PickedScore {
  std::string clip;
  ModelChoice choice;
  bool byRate = false;  // picked by rate, not on the clip's past
  // The pick as shown (blended with the baselines where the choice says so), then, when blended,
  // the model alone, then its joint set's baselines.
  ClipScore score;
  std::string skipped;

  const ClipModelScore& shown() const { return score.models.front(); }
  // The model's own forecasts: the second row when the first is the blend.
  const ClipModelScore& alone() const { return score.models[choice.blend ? 1 : 0]; }
};

// The choice as shown, and its model alone too when that is blended: both on one session's windows.
Result<std::vector<SharedModel>> pickedModels(const std::string& clip, const ModelChoice& choice,
                                              const ClipBenchmarkOptions& options) {
  MOCAST_ASSIGN_OR_RETURN(motion::Clip c, motion::loadClip(clip, options.load));
  const model::Dataset hint = datasetHint(c.format);
  std::vector<SharedModel> out;
  auto add = [&](std::unique_ptr<model::Predictor> p) {
    out.push_back(SharedModel{choice.checkpoint, std::move(p), std::make_shared<std::mutex>()});
  };
  MOCAST_ASSIGN_OR_RETURN(auto shown, openChoice(choice, hint, options.precision));
  add(std::move(shown));
  if (choice.blend) {
    MOCAST_ASSIGN_OR_RETURN(auto alone,
                            openPredictor(choice.checkpoint, hint, nullptr, options.precision));
    add(std::move(alone));
  }
  return out;
}

Result<PickedScore> pickAndScore(const std::string& clip, const std::vector<std::string>& all,
                                 const ClipBenchmarkOptions& options) {
  MOCAST_ASSIGN_OR_RETURN(PastJudgement judged, judgeOnPast(clip, all, -1, options));
  PickedScore picked{clip, {}, false, {}, ""};
  if (!judged.leftOut.empty()) {
    picked.skipped = judged.leftOut;
    return picked;
  }
  ClipBenchmarkOptions later = options;
  if (judged.choice) {
    picked.choice = *judged.choice;
    later.firstFrame = judged.before;  // the first half's end
  } else {
    // The clip was read and judged already: the choice by rate fails only where no candidate can
    // forecast the clip at all, which skips it, as any clip too short to score.
    Result<ModelChoice> byRate = pickByRate(clip, judged, options);
    if (!byRate) {
      picked.skipped = byRate.error().what;
      return picked;
    }
    picked.choice = *byRate;
    picked.byRate = true;  // nothing of the clip was seen: every window is scored
  }
  MOCAST_ASSIGN_OR_RETURN(std::vector<SharedModel> models,
                          pickedModels(clip, picked.choice, options));
  MOCAST_ASSIGN_OR_RETURN(picked.score, scoreClip(clip, models, later));
  picked.skipped = picked.score.skipped;
  return picked;
}

nlohmann::json pickedJson(const PickedScore& p) {
  if (!p.skipped.empty()) return {{"clip", p.clip}, {"skipped", p.skipped}};
  const ClipModelScore& m = p.shown();
  return {{"clip", p.clip},
          {"picked", p.choice.name},
          {"why", p.choice.why},
          {"picked_on", p.byRate ? "rate" : "past"},
          {"blend", p.choice.blend ? nlohmann::json(p.choice.blend->describe()) : nullptr},
          {"windows", p.score.windows},
          {"horizon_ms", p.score.horizonMs},
          {"mean_mm", m.meanMm},
          {"model_alone_mm", p.alone().meanMm},
          {"zero_velocity_mm", m.zeroVelocityMm},
          {"constant_velocity_mm", m.constantVelocityMm},
          {"beats_both", m.beatsBaselines()},
          {"model_alone_beats_both", p.alone().beatsBaselines()}};
}

void printPicked(const PickedScore& p) {
  if (!p.skipped.empty()) {
    std::printf("%-60s skipped: %s\n", p.clip.c_str(), p.skipped.c_str());
    return;
  }
  const ClipModelScore& m = p.shown();
  std::printf("%-60s %-22s %7.1f mm  alone %7.1f  zero-vel %7.1f  const-vel %7.1f%s\n",
              p.clip.c_str(), p.choice.name.c_str(), m.meanMm, p.alone().meanMm, m.zeroVelocityMm,
              m.constantVelocityMm, m.beatsBaselines() ? "" : "  (no better than a baseline)");
  if (p.byRate) std::printf("%-60s   (too short to judge on: picked by rate, scored whole)\n", "");
}

// The picked models' mean over the clips scored against the baselines'.
void printPickedSummary(const std::vector<PickedScore>& picks) {
  double model = 0.0, alone = 0.0, zero = 0.0, constant = 0.0;
  int beats = 0, aloneBeats = 0, scored = 0, byRate = 0;
  for (const PickedScore& p : picks) {
    if (!p.skipped.empty()) continue;
    const ClipModelScore& m = p.shown();
    model += m.meanMm, alone += p.alone().meanMm;
    zero += m.zeroVelocityMm, constant += m.constantVelocityMm;
    beats += m.beatsBaselines(), aloneBeats += p.alone().beatsBaselines(), ++scored;
    byRate += p.byRate;
  }
  const double n = std::max(1, scored);
  std::printf(
      "\nover %d clips (picked on each clip's first half, scored on its second; %d too short to "
      "judge on, picked by rate and scored whole; %zu skipped): picked %.1f mm (the models alone "
      "%.1f), zero-velocity %.1f mm, constant velocity %.1f mm; the pick beats both baselines on "
      "%d clips (the models alone on %d)\n",
      scored, byRate, picks.size() - size_t(scored), model / n, alone / n, zero / n, constant / n,
      beats, aloneBeats);
}

void printScore(const ClipScore& s) {
  if (!s.skipped.empty()) {
    std::printf("\n%s  skipped: %s\n", s.clip.c_str(), s.skipped.c_str());
    return;
  }
  std::printf("\n%s  (%g fps, %d windows every %d frames, horizon %.0f ms = %d frames)\n",
              s.clip.c_str(), s.fps, s.windows, s.step, s.horizonMs, s.horizonFrames);
  std::printf("  %-30s %-8s %-20s %6s %9s %9s %9s %9s\n", "model", "set", "map", "resamp",
              "mean mm", "last mm", "zero-vel", "const-vel");
  for (const ClipModelScore& m : s.models) {
    std::printf("  %-30s %-8s %-20s %6.2f ", m.model.c_str(), m.jointSet.c_str(),
                m.fit.map.empty() ? "-" : m.fit.map.c_str(), m.fit.resampling);
    if (!m.skipped.empty()) {
      std::printf("not scored: %s\n", m.skipped.c_str());
      continue;
    }
    std::printf("%9.1f %9.1f %9.1f %9.1f%s\n", m.meanMm, m.lastMm, m.zeroVelocityMm,
                m.constantVelocityMm,
                m.baseline || m.beatsBaselines() ? "" : "  (no better than a baseline)");
  }
}

// Per model: the mean over the clips it scored, and on how many it beat both baselines.
void printSummary(const std::vector<ClipScore>& scores) {
  struct Sum {
    double mean = 0.0;
    int clips = 0, beats = 0;
  };
  std::map<std::string, Sum> sums;
  std::vector<std::string> order;
  for (const ClipScore& s : scores)
    for (const ClipModelScore& m : s.models) {
      // A baseline stands beside the models of each rate, through that rate's resampling.
      char rate[32] = "";
      if (m.baseline) std::snprintf(rate, sizeof rate, " at %g Hz", m.fit.modelFps);
      const std::string key = m.model + " (" + m.jointSet + rate + ")";
      if (!sums.count(key)) order.push_back(key);
      Sum& sum = sums[key];
      if (std::isnan(m.meanMm)) continue;
      sum.mean += m.meanMm, ++sum.clips, sum.beats += m.beatsBaselines();
    }
  std::printf(
      "\nover %zu clips: mean MPJPE over the horizon, and clips where the model beats "
      "both baselines\n",
      scores.size());
  for (const std::string& key : order) {
    const Sum& s = sums[key];
    if (s.clips == 0)
      std::printf("  %-42s not scored on any clip\n", key.c_str());
    else
      std::printf("  %-42s %8.1f mm  %d of %d\n", key.c_str(), s.mean / s.clips, s.beats, s.clips);
  }
}

// Clips scored side by side: --threads of them (default: one per core), each model on one thread.
int clipWorkers(const EvalClipsOptions& o) {
  return o.threads > 0 ? o.threads : std::max(1, int(std::thread::hardware_concurrency()));
}

// How one kind of result is shown: per clip as JSON or a line of text, and over all the clips.
template <class T>
struct ClipReport {
  const char* jsonKey;  // the JSON list's name
  nlohmann::json (*toJson)(const T&);
  void (*print)(const T&);
  void (*summarize)(const std::vector<T>&);
};

// `work` on every clip, each result shown as it comes, then the summary (or the JSON list).
template <class T>
int runClips(const EvalClipsOptions& o, const std::vector<std::string>& clips,
             const std::function<Result<T>(const std::string&)>& work,
             const ClipReport<T>& report) {
  nlohmann::json out = nlohmann::json::array();
  std::vector<T> results;
  Status done = forEachClip<T>(clips, clipWorkers(o), work, [&](T& r) {
    o.json ? out.push_back(report.toJson(r)) : report.print(r);
    results.push_back(std::move(r));
  });
  if (!done.ok()) return reportError(done.error());
  if (o.json)
    std::cout << nlohmann::json{{report.jsonKey, out}}.dump(1) << "\n";
  else
    report.summarize(results);
  return 0;
}

}  // namespace

int runEvalClips(const EvalClipsOptions& o) {
  setHeapUse(HeapUse::Batch);
  auto clips = listClips(o.clips);
  if (!clips) return reportError(clips.error());
  auto load = o.clipOptions.toLoadOptions();
  if (!load) return reportError(load.error());
  auto mapping = o.clipOptions.toMappingOptions();
  if (!mapping) return reportError(mapping.error());
  ClipBenchmarkOptions options;
  options.load = *load;
  options.mapping = *mapping;
  options.precision = o.precision;
  options.blend = o.blend;
  const std::vector<std::string> checkpoints =
      o.checkpoints.empty() ? committedCheckpoints() : o.checkpoints;
  if (!checkpoints.empty()) {
    auto api = modelApi();
    if (!api) return reportError(api.error());
    (*api)->setThreads(1);  // the clips run side by side instead (clipWorkers)
  }
  if (o.pick)
    return runClips<PickedScore>(
        o, *clips, [&](const std::string& c) { return pickAndScore(c, checkpoints, options); },
        {"picked", pickedJson, printPicked, printPickedSummary});
  return runClips<ClipScore>(
      o, *clips, [&](const std::string& c) { return scoreClip(c, checkpoints, options); },
      {"clips", scoreJson, printScore, printSummary});
}

}  // namespace mocast::app
