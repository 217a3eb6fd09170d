// Rolling-window scores on a clip (see clip_benchmark.h). The models of one joint set share a
// session (one joint map, the same clip joints scored); the baselines join each such group, so
// every model is compared with baselines on exactly its own joints and windows.
#include "session/clip_benchmark.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>

#include "base/user_error.h"
#include "model/averaged_predictor.h"
#include "model/checkpoint_meta.h"
#include "motion/load.h"
#include "session/predictors.h"
#include "session/resources.h"

namespace mocast::app {

namespace {

// The models of one joint set, input length and rate, in one session, and where their rows go in
// the score. Separate input lengths let a clip too short for a long-input model still score the
// others.
struct Group {
  std::unique_ptr<Session> session;
  std::vector<size_t> rows;                       // per track
  size_t zeroVelocity = 0, constantVelocity = 0;  // the baselines' tracks
  bool skipped = false;                           // too few frames for its models
};

// Models share a session when it can feed them the same frames: one joint set, window and rate.
std::string groupKey(const model::PredictorInfo& info) {
  return info.jointSet.name + "/" + std::to_string(info.spec.inputN) + "/" +
         std::to_string(info.frameStep);
}

// Real frames per second of a session's frames (the CMU convention labels 25 what is 60).
double realFps(const Session& s) {
  return 1000.0 / s.realFrameMs();
}

// The horizon of `track` in real seconds.
double horizonSeconds(const Session& s, const Track& track) {
  const model::PredictorInfo& info = track.predictor->info();
  const motion::MappedMotion* map = s.mappedFor(info);
  const double modelFps = map ? map->modelFps() : realFps(s);
  return info.spec.outputN / modelFps;
}

// The H3.6M subjects ("S1", ...) a checkpoint trained on: its training config's, or, for imported
// weights, those their source names.
std::vector<std::string> trainingSubjects(const model::CheckpointMeta& meta) {
  std::vector<std::string> out;
  const nlohmann::json config = meta.training.value("config", nlohmann::json::object());
  for (const auto& n : config.value("train_subjects", nlohmann::json::array()))
    if (n.is_number_integer()) out.push_back("S" + std::to_string(n.get<int>()));
  const nlohmann::json data = meta.source.value("training_data", nlohmann::json::object());
  for (const auto& name : data.value("subjects", nlohmann::json::array()))
    if (name.is_string()) out.push_back(name.get<std::string>());
  return out;
}

// Why a dataset model is not scored on a dataset text clip ("" when it is): the clip is one of
// its training subject's files (whose last tenth validated it), or a file of CMU's training
// folder (docs/data.md §7).
std::string seenInDatasetTraining(const model::CheckpointMeta& meta,
                                  const std::filesystem::path& clip) {
  if (clip.extension() != ".txt") return "";
  const std::string folder = clip.parent_path().filename().string();
  if (meta.dataset == "h36m") {
    const std::vector<std::string> subjects = trainingSubjects(meta);
    if (std::find(subjects.begin(), subjects.end(), folder) != subjects.end())
      return "it was trained on subject " + folder + "'s clips";
  }
  if (meta.dataset == "cmu" && clip.parent_path().parent_path().filename() == "train")
    return "it was trained on CMU's training clips";
  return "";
}

// Why `info`'s model is not scored on the clip at `path` ("" when it is): its checkpoint was
// trained (or validated) on this very file of a BVH collection, or on this dataset clip's subject
// or folder, so its error there says nothing about clips it has not seen.
std::string seenInTraining(const std::string& checkpoint, const std::string& path) {
  auto meta = model::readMeta(checkpoint);
  if (!meta) return "";
  if (!meta->training.contains("bvh")) return seenInDatasetTraining(*meta, path);
  const nlohmann::json& bvh = meta->training["bvh"];
  const std::filesystem::path clip(path);
  const std::filesystem::path folder(bvh.value("folder", std::string()));
  if (folder.filename() != clip.parent_path().filename()) return "";
  const std::string file = clip.filename().string();
  for (const char* split : {"train_files", "validation_files"})
    for (const auto& f : bvh.value(split, nlohmann::json::array()))
      if (f.is_string() && f.get<std::string>() == file)
        return std::string("it was ") + (split[0] == 't' ? "trained" : "validated") +
               " on this clip";
  return "";
}

// The same for each model of an average (all of them must be unseen).
std::string seenInTraining(const model::PredictorInfo& info, const std::string& path) {
  if (info.checkpoint.empty()) return "";
  for (const std::string& part : model::averagedParts(info.checkpoint))
    if (std::string why = seenInTraining(part, path); !why.empty()) return why;
  return "";
}

class ClipScorer {
 public:
  ClipScorer(const std::string& path, const ClipBenchmarkOptions& options)
      : path_(path), options_(options) {}
  // The checkpoints are opened here; shared models are run as they are.
  Result<ClipScore> run(const std::vector<std::string>& checkpoints,
                        std::vector<SharedModel> shared);

 private:
  Status addModel(SharedModel model);
  Status addModel(std::unique_ptr<model::Predictor> p, const std::string& source);
  Status addBaselines(model::Dataset hint);
  void skipGroupsTooLong();
  void chooseWindows();
  void scoreTrack(Group& g, size_t track);
  void dropRepeatedBaselines();
  std::string otherStep(const model::PredictorInfo& info) const;

  const std::string& path_;
  const ClipBenchmarkOptions& options_;
  std::vector<Group> groups_;
  std::map<std::string, size_t> groupOf_;  // groupKey → group
  ClipScore score_;
  std::vector<int> starts_;  // prediction starts (the first predicted frame)
};

// Why a model cannot be scored beside the first one ("" when it can): a dataset clip is seen at
// one frame step, the first model's, and the windows are counted in its frames.
std::string ClipScorer::otherStep(const model::PredictorInfo& info) const {
  if (groups_.empty()) return "";
  const motion::Clip& clip = groups_.front().session->clip();
  if (clip.format == motion::Format::Bvh || info.frameStep == clip.datasetStep) return "";
  return "it sees " + motion::everyNthFrame(info.frameStep) + " of the dataset files, the " +
         "models before it " + motion::everyNthFrame(clip.datasetStep) + ": score it alone";
}

Status ClipScorer::addModel(std::unique_ptr<model::Predictor> p, const std::string& source) {
  return addModel(SharedModel{source, std::move(p), std::make_shared<std::mutex>()});
}

Status ClipScorer::addModel(SharedModel model) {
  const model::PredictorInfo& info = model.predictor->info();
  const std::string set = info.jointSet.name;
  std::string leftOut = seenInTraining(info, path_);
  if (leftOut.empty()) leftOut = otherStep(info);
  if (!leftOut.empty()) {
    ClipModelScore row;
    row.model = info.name;
    row.source = model.source;
    row.jointSet = set;
    row.leaveOut(leftOut);
    score_.models.push_back(row);
    return okStatus();
  }
  auto it = groupOf_.find(groupKey(info));
  if (it == groupOf_.end()) {
    Group g;
    g.session = std::make_unique<Session>();
    MOCAST_TRY(g.session->openClip(path_, options_.load, options_.mapping));
    it = groupOf_.emplace(groupKey(info), groups_.size()).first;
    groups_.push_back(std::move(g));
  }
  Group& g = groups_[it->second];
  ClipModelScore row;
  row.model = info.name;
  row.source = model.source;
  row.jointSet = set;
  row.baseline = model::isBaseline(info.spec.arch);
  MOCAST_TRY(g.session->addTrack(std::move(model)));
  row.fit = modelFit(*g.session, g.session->tracks().back().predictor->info());
  g.rows.push_back(score_.models.size());
  score_.models.push_back(row);
  return okStatus();
}

// Both baselines in every group, with the window of its first model (the dataset's defaults when
// no checkpoint was named).
Status ClipScorer::addBaselines(model::Dataset hint) {
  if (groups_.empty()) {
    MOCAST_ASSIGN_OR_RETURN(auto zero, openPredictor(kZeroVelocity, hint));
    MOCAST_TRY(addModel(std::move(zero), kZeroVelocity));
  }
  const size_t count = groups_.size();
  for (size_t k = 0; k < count; ++k) {
    Group& g = groups_[k];
    const model::Predictor* like = g.session->tracks().front().predictor.get();
    for (const char* name : {kZeroVelocity, kConstantVelocity}) {
      bool present = false;
      for (const Track& t : g.session->tracks()) present |= t.source == name;
      if (!present) {
        MOCAST_ASSIGN_OR_RETURN(auto p, openPredictor(name, hint, like));
        MOCAST_TRY(addModel(std::move(p), name));
      }
      for (size_t t = 0; t < g.session->tracks().size(); ++t)
        if (g.session->tracks()[t].source == name)
          (name == kZeroVelocity ? g.zeroVelocity : g.constantVelocity) = t;
    }
  }
  return okStatus();
}

// Groups whose observed and predicted frames do not fit in the clip (before options.endFrame) are
// left out, with the reason in their rows, as long as another group fits.
void ClipScorer::skipGroupsTooLong() {
  const int frames = groups_.front().session->frameCount();
  const int limit = options_.endFrame >= 0 ? std::min(frames, options_.endFrame) : frames;
  auto needs = [](const Group& g) { return g.session->inputN() + g.session->outputN(); };
  bool anyFits = false;
  for (const Group& g : groups_) anyFits |= needs(g) <= limit;
  if (!anyFits) return;  // chooseWindows says the clip is too short
  for (Group& g : groups_) {
    if (needs(g) <= limit) continue;
    g.skipped = true;
    for (size_t row : g.rows) {
      score_.models[row].leaveOut("it needs " + std::to_string(needs(g)) +
                                  " frames of the clip, which has " + std::to_string(limit) +
                                  (limit < frames ? " to score on" : ""));
    }
  }
}

// One horizon every model covers, and prediction starts every `step` frames at which every
// model has its observed frames and its whole forecast inside the clip; none (the clip
// skipped, with the reason) when the clip is too short for that.
void ClipScorer::chooseWindows() {
  double horizon = 1e30;
  int first = 0, last = 1 << 30;
  for (const Group& g : groups_) {
    if (g.skipped) continue;
    const Session& s = *g.session;
    for (const Track& t : s.tracks()) horizon = std::min(horizon, horizonSeconds(s, t));
    first = std::max(first, s.inputN());
    last = std::min(last, s.frameCount() - s.outputN());
    score_.fps = realFps(s);
  }
  score_.horizonFrames = std::max(1, int(std::floor(horizon * score_.fps + 1e-9)));
  if (options_.firstFrame >= 0) first = std::max(first, options_.firstFrame);
  if (options_.endFrame >= 0) last = std::min(last, options_.endFrame - score_.horizonFrames);
  score_.horizonMs = 1000.0 * score_.horizonFrames / score_.fps;
  if (last < first) {
    score_.skipped = "the clip is too short to score: it needs " +
                     std::to_string(first + score_.horizonFrames) + " frames";
    for (ClipModelScore& m : score_.models) m.leaveOut(score_.skipped);
    return;
  }
  score_.step = std::max(1, (last - first) / std::max(1, options_.minWindows - 1));
  for (int p = first; p <= last; p += score_.step) starts_.push_back(p);
  score_.windows = int(starts_.size());
}

void ClipScorer::scoreTrack(Group& g, size_t track) {
  Session& s = *g.session;
  double sum = 0.0, lastSum = 0.0;
  int count = 0, lastCount = 0;
  for (int p : starts_) {
    auto f = s.forecast(track, p - s.inputN());
    if (!f) continue;
    int lastFrame = -1;
    double lastError = 0.0;
    for (int k = 0; k < f->predicted.frames; ++k) {
      const int frame = f->predicted.frameIndex[size_t(k)];
      const float e = f->mpjpe[size_t(k)];
      if (frame >= p + score_.horizonFrames || std::isnan(e)) continue;
      sum += e, ++count;
      if (frame > lastFrame) lastFrame = frame, lastError = e;
    }
    if (lastFrame >= 0) lastSum += lastError, ++lastCount;
  }
  ClipModelScore& row = score_.models[g.rows[track]];
  row.meanMm = count ? sum / count : std::nan("");
  row.lastMm = lastCount ? lastSum / lastCount : std::nan("");
}

Result<ClipScore> ClipScorer::run(const std::vector<std::string>& checkpoints,
                                  std::vector<SharedModel> shared) {
  score_.clip = path_;
  model::Dataset hint{};
  {  // only its format: each group's session holds the clip, and one copy less is held here
    MOCAST_ASSIGN_OR_RETURN(motion::Clip clip, motion::loadClip(path_, options_.load));
    hint = datasetHint(clip.format);
  }
  for (const std::string& c : checkpoints) {
    MOCAST_ASSIGN_OR_RETURN(auto p, openPredictor(c, hint, nullptr, options_.precision));
    MOCAST_TRY(addModel(std::move(p), c));
  }
  for (SharedModel& m : shared) MOCAST_TRY(addModel(std::move(m)));
  MOCAST_TRY(addBaselines(hint));
  skipGroupsTooLong();
  chooseWindows();
  if (!score_.skipped.empty()) return score_;
  for (Group& g : groups_)
    for (size_t t = 0; !g.skipped && t < g.session->tracks().size(); ++t) scoreTrack(g, t);
  for (Group& g : groups_)
    for (size_t row : g.rows) {
      if (g.skipped) continue;
      ClipModelScore& m = score_.models[row];
      m.zeroVelocityMm = score_.models[g.rows[g.zeroVelocity]].meanMm;
      m.constantVelocityMm = score_.models[g.rows[g.constantVelocity]].meanMm;
      m.horizonMs = score_.horizonMs;
      m.windows = score_.windows;
    }
  dropRepeatedBaselines();
  return score_;
}

// Groups of one joint set and rate (models of different input lengths) score the same windows, so
// their baselines' rows are the same: one row per baseline, joint set and rate stays, a scored
// one if any. Another rate resamples the clip otherwise, so its baselines keep their own rows.
void ClipScorer::dropRepeatedBaselines() {
  std::vector<ClipModelScore> kept;
  std::map<std::string, size_t> baselineRow;  // joint set + rate + baseline → row in `kept`
  for (ClipModelScore& m : score_.models) {
    if (!m.baseline) {
      kept.push_back(std::move(m));
      continue;
    }
    const std::string key = m.jointSet + "/" + std::to_string(m.fit.modelFps) + "/" + m.source;
    auto [it, isNew] = baselineRow.emplace(key, kept.size());
    if (isNew)
      kept.push_back(std::move(m));
    else if (!kept[it->second].skipped.empty() && m.skipped.empty())
      kept[it->second] = std::move(m);
  }
  score_.models = std::move(kept);
}

}  // namespace

Result<ClipScore> scoreClip(const std::string& path, const std::vector<std::string>& checkpoints,
                            const ClipBenchmarkOptions& options) {
  return ClipScorer(path, options).run(checkpoints, {});
}

Result<ClipScore> scoreClip(const std::string& path, const std::vector<SharedModel>& models,
                            const ClipBenchmarkOptions& options) {
  return ClipScorer(path, options).run({}, models);
}

std::string baselineWarning(const ClipScore& score, const ClipModelScore& m) {
  if (m.baseline || !m.skipped.empty() || m.beatsBaselines()) return "";
  const bool zero = m.zeroVelocityMm <= m.constantVelocityMm;
  char text[200];
  std::snprintf(text, sizeof text,
                "no better than %s on this clip: %.1f mm against %.1f over %.0f ms (%d windows)",
                zero ? "zero velocity" : "constant velocity", m.meanMm,
                zero ? m.zeroVelocityMm : m.constantVelocityMm, score.horizonMs, score.windows);
  return text;
}

std::vector<std::string> committedCheckpoints() {
  std::vector<std::string> out;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(resourcePath("assets/checkpoints"), ec))
    if (std::filesystem::exists(e.path() / "meta.json", ec)) out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace mocast::app
