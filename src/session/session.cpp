// The session document (see session.h).
#include "session/session.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <thread>

#include "motion/fk.h"
#include "motion/joint_set.h"
#include "motion/load.h"
#include "motion/metrics.h"
#include "session/joint_maps.h"
#include "session/predictors.h"

namespace mocast::app {

namespace {

// A dataset clip seen at `model`'s frame step, its frames labelled at the model's rate: 25 Hz for
// LearnTrajDep's step whatever their true rate, the true rate for another (docs/data.md §6.1).
void seeAtStepOf(const model::PredictorInfo& model, motion::Clip& clip) {
  clip.datasetStep = model.frameStep;
  clip.datasetFps = model.fps;
}

// The rate a BVH clip is resampled to for `model`: --model-fps, or the model's own.
double rateFor(const motion::MappingOptions& options, const model::PredictorInfo& model) {
  return options.modelFps > 0 ? options.modelFps : model.framesHz();
}

const motion::MappedMotion* mapAt(const std::vector<motion::MappedMotion>& maps, double fps) {
  for (const motion::MappedMotion& m : maps)
    if (std::fabs(m.modelFps() - fps) < 1e-6) return &m;
  return nullptr;
}

// Adds a map of `clip` for `model` to `maps` unless one has its rate: models of one joint set at
// several rates each see the clip resampled to their own.
Status addMapFor(const motion::Clip& clip, const model::PredictorInfo& model,
                 const motion::MappingOptions& options, std::vector<motion::MappedMotion>& maps) {
  const double fps = rateFor(options, model);
  if (mapAt(maps, fps)) return okStatus();
  MOCAST_ASSIGN_OR_RETURN(auto b, bindClip(clip, model.jointSet, options.map));
  motion::MappingOptions atRate = options;
  atRate.modelFps = fps;
  MOCAST_ASSIGN_OR_RETURN(auto made, motion::MappedMotion::make(clip, std::move(b), atRate));
  maps.push_back(std::move(made));
  return okStatus();
}

}  // namespace

Session::Session() = default;
Session::~Session() = default;

Status Session::openClip(const std::string& path, const motion::LoadOptions& options,
                         const motion::MappingOptions& mapping) {
  MOCAST_ASSIGN_OR_RETURN(auto clip, motion::loadClip(path, options));
  std::vector<motion::MappedMotion> maps;
  motion::MappingOptions m = mapping;
  m.nonRootPositions = options.nonRootPositions;
  // A dataset clip is seen at the step of the models open (they share one, addTrack checks).
  if (clip.format != motion::Format::Bvh && !tracks_.empty())
    seeAtStepOf(tracks_.front().predictor->info(), clip);
  for (const Track& t : tracks_) {
    const motion::JointSet& want = t.predictor->info().jointSet;
    if (clip.format == motion::Format::Bvh) {
      // Every track predicts the same joint set (addTrack checks); one map per rate.
      MOCAST_TRY(addMapFor(clip, t.predictor->info(), m, maps));
    } else if (auto set = motion::jointSetFor(clip.format); !set || set->name != want.name) {
      return makeError(path, 0, 0,
                       "model " + t.name + " expects " + want.name + "; this clip gives " +
                           (set ? set->name : "another joint set"),
                       "remove the model first, or open a clip of its dataset");
    }
  }
  clip_ = std::make_unique<motion::Clip>(std::move(clip));
  mapping_ = m;
  maps_ = std::move(maps);
  seeClip();
  return okStatus();
}

// The ground truth and what is read from it, at the clip's step for a dataset clip.
void Session::seeClip() {
  motion::FkOptions fk;
  bool dataset = clip_->format != motion::Format::Bvh;
  fk.zeroRoot = dataset;  // the models' convention: the root's translation and rotation removed
  fk.datasetRate = dataset;
  fk.yUp = true;
  fk.nonRootPositions = mapping_.nonRootPositions;
  truth_ = motion::forwardKinematics(*clip_, fk);
  parents_ = clip_->skeleton.parents();
  jointNames_ = clip_->skeleton.names();
  landmarks_ = findLandmarks(*clip_);
  findStaticRoots();
  floorY_ = 0.0f;
  if (!truth_.xyz.empty()) {
    floorY_ = 1e30f;
    for (size_t i = 1; i < truth_.xyz.size(); i += 3)
      if (hiddenJoints_.empty() || !hiddenJoints_[(i / 3) % size_t(truth_.joints)])
        floorY_ = std::min(floorY_, truth_.xyz[i]);
  }
  resetCache();
  windowStart_ = std::min(windowStart_.load(), lastStart());
  horizon_ = std::clamp(horizon_, 1, outputN());
}

void Session::findStaticRoots() {
  hiddenJoints_.clear();
  followJoint_ = 0;
  const int joints = truth_.joints;
  std::vector<bool> hidden(size_t(joints), false);
  bool any = false;
  for (int j = 0; j < joints; ++j) {
    if (parents_[size_t(j)] >= 0) continue;
    // Still within 1 mm over the whole clip, while a child moves by more than 10 cm.
    auto travel = [&](int k) {
      float most = 0.0f;
      for (int f = 1; f < truth_.frames; ++f)
        for (int a = 0; a < 3; ++a)
          most = std::max(most, std::fabs(truth_.at(f, k)[a] - truth_.at(0, k)[a]));
      return most;
    };
    if (travel(j) > 1.0f) continue;
    for (int c = 0; c < joints; ++c)
      if (parents_[size_t(c)] == j && travel(c) > 100.0f) hidden[size_t(j)] = any = true;
  }
  if (!any) return;
  hiddenJoints_ = std::move(hidden);
  while (followJoint_ < joints - 1 && hiddenJoints_[size_t(followJoint_)]) ++followJoint_;
}

Status Session::addTrack(std::unique_ptr<model::Predictor> predictor, const std::string& source) {
  return addTrack(SharedModel{source, std::move(predictor), std::make_shared<std::mutex>()});
}

SharedModel Session::share(size_t track) const {
  const Track& t = tracks_.at(track);
  return SharedModel{t.source, t.predictor, t.predictorMutex_};
}

// Nothing changes until every check has passed: a refused model leaves the session as it was.
Status Session::addTrack(SharedModel model) {
  const std::string& source = model.source;
  const model::PredictorInfo& info = model.predictor->info();
  const int inputBefore = inputN();
  int predictionBefore = predictionStart();
  MOCAST_ASSIGN_OR_RETURN(auto remade, baselinesLike(*model.predictor));
  // The maps to add: all of them when the clip maps afresh, for the first model with weights.
  const bool afresh = tracks_.empty() || !remade.empty();
  MOCAST_TRY(checkDatasetClipFits(info, source, afresh));
  std::vector<motion::MappedMotion> maps;
  if (clip_ && clip_->format == motion::Format::Bvh) {
    if (!afresh && mapped() && !motion::sameJointSet(mapped()->jointSet(), info.jointSet)) {
      const std::string& other = mapped()->jointSet().name;
      std::string mine =
          info.jointSet.name + (info.jointSet.name == other ? " of other joints" : "");
      return makeError(source, 0, 0,
                       "this model predicts " + mine + "; the clip is mapped to " + other +
                           " for the other models",
                       "compare models of one joint set");
    }
    if (afresh || !mappedFor(info)) MOCAST_TRY(addMapFor(*clip_, info, mapping_, maps));
  }
  if (afresh && clip_ && clip_->format != motion::Format::Bvh &&
      info.frameStep != clip_->datasetStep) {
    // The first model with weights sets the step a dataset clip is seen at (docs/data.md §6.1).
    predictionBefore = predictionBefore * clip_->datasetStep / info.frameStep;
    seeAtStepOf(info, *clip_);
    seeClip();
  }
  Track t;
  t.name = info.name;
  t.source = source;
  t.predictor = std::move(model.predictor);
  t.predictorMutex_ = std::move(model.lock);
  {
    std::lock_guard<std::mutex> lock(cacheMutex_);
    for (size_t i = 0; i < remade.size(); ++i) {
      tracks_[i].predictor = std::move(remade[i]);
      tracks_[i].predictorMutex_ = std::make_shared<std::mutex>();
      clearForecasts(tracks_[i]);
    }
    tracks_.push_back(std::move(t));
    clearForecasts(tracks_.back());
  }
  if (afresh) maps_.clear();
  for (motion::MappedMotion& m : maps) maps_.push_back(std::move(m));
  keepPredictionStart(inputBefore, predictionBefore);
  horizon_ = std::clamp(horizon_, 1, outputN());
  return okStatus();
}

// A dataset clip (H3.6M or CMU text) feeds only models of its own joint set and frame step.
Status Session::checkDatasetClipFits(const model::PredictorInfo& info, const std::string& source,
                                     bool firstModel) const {
  if (!clip_ || clip_->format == motion::Format::Bvh) return okStatus();
  auto set = motion::jointSetFor(clip_->format);
  if (!set || set->name != info.jointSet.name)  // the clip gives the other joints
    return makeError(
        clip_->path, 0, 0,
        "checkpoint expects " + std::to_string(info.jointSet.nodeCount()) + " nodes (" +
            info.jointSet.name + "); this clip gives " +
            (set ? set->name
                 : "a BVH skeleton of " + std::to_string(clip_->skeleton.jointCount()) + " joints"),
        "open a clip of the model's dataset, or a model trained on this clip's skeleton");
  if (!firstModel && info.frameStep != clip_->datasetStep)
    return makeError(source, 0, 0,
                     "this model sees " + motion::everyNthFrame(info.frameStep) +
                         " of the dataset files; this clip shows " +
                         motion::everyNthFrame(clip_->datasetStep) + " for the other models",
                     "open it alone, or compare models that see the same frames");
  return okStatus();
}

// A baseline has no joint set or window of its own; named before a checkpoint (the viewer adds
// it at once, while checkpoints still load), it took the dataset's defaults. The first model
// with weights gives them instead, so that the two can be compared (docs/models.md §6.4).
Result<std::vector<std::unique_ptr<model::Predictor>>> Session::baselinesLike(
    const model::Predictor& model) const {
  std::vector<std::unique_ptr<model::Predictor>> remade;
  if (model.info().checkpoint.empty()) return remade;
  for (const Track& t : tracks_)
    if (!t.predictor->info().checkpoint.empty()) return remade;
  const model::Dataset hint = clip_ ? datasetHint(clip_->format) : model::Dataset::Cmu;
  for (const Track& t : tracks_) {
    MOCAST_ASSIGN_OR_RETURN(auto p, openPredictor(t.source, hint, &model));
    remade.push_back(std::move(p));
  }
  return remade;
}

void Session::removeTrack(size_t index) {
  if (index >= tracks_.size()) return;
  const int inputBefore = inputN(), predictionBefore = predictionStart();
  {
    std::lock_guard<std::mutex> lock(cacheMutex_);
    tracks_.erase(tracks_.begin() + long(index));
  }
  dropUnusedMaps();
  keepPredictionStart(inputBefore, predictionBefore);
}

// Window starts count from the first frame the longest-observing model sees, so when that length
// changes every cached forecast belongs to another start: they are dropped, and the window moves
// so that the prediction start stays where the user put it.
void Session::keepPredictionStart(int inputBefore, int predictionBefore) {
  if (inputN() != inputBefore) {
    resetCache();
    windowStart_ = std::clamp(predictionBefore - inputN(), 0, lastStart());
  } else {
    windowStart_ = std::clamp(windowStart_.load(), 0, lastStart());
  }
}

std::unique_ptr<Session> Session::snapshot() const {
  auto s = std::make_unique<Session>();
  if (clip_) s->clip_ = std::make_unique<motion::Clip>(*clip_);
  s->mapping_ = mapping_;
  s->maps_ = maps_;  // a BVH clip's forecasts go through the same maps
  s->truth_ = truth_;
  s->parents_ = parents_;
  s->jointNames_ = jointNames_;
  s->floorY_ = floorY_;
  s->hiddenJoints_ = hiddenJoints_;
  s->followJoint_ = followJoint_;
  s->landmarks_ = landmarks_;
  s->windowStart_ = windowStart_.load();
  s->horizon_ = horizon_;
  std::lock_guard<std::mutex> lock(cacheMutex_);
  // The predictors and their locks are shared; forecasts are immutable once made, so sharing
  // the cached pointers is safe too.
  s->tracks_ = tracks_;
  return s;
}

double Session::realFrameMs() const {
  if (!clip_ || clip_->format == motion::Format::Bvh) return labelledFrameMs();
  return 1000.0 * clip_->datasetStep / clip_->fps;
}

double Session::modelFps(const model::PredictorInfo& model) const {
  return rateFor(mapping_, model);
}

const motion::MappedMotion* Session::mappedFor(const model::PredictorInfo& model) const {
  return mapAt(maps_, modelFps(model));
}

std::vector<double> Session::modelRates() const {
  std::vector<double> out;
  for (const motion::MappedMotion& m : maps_) out.push_back(m.modelFps());
  return out;
}

void Session::dropUnusedMaps() {
  std::vector<motion::MappedMotion> kept;
  for (motion::MappedMotion& m : maps_) {
    bool used = false;
    for (const Track& t : tracks_)
      used |= std::fabs(modelFps(t.predictor->info()) - m.modelFps()) < 1e-6;
    if (used) kept.push_back(std::move(m));
  }
  if (kept.empty() && !maps_.empty()) kept.push_back(std::move(maps_.front()));
  maps_ = std::move(kept);
}

double Session::framesPerModelFrame(const motion::MappedMotion* map) const {
  return map ? map->clipFps() / map->modelFps() : 1.0;
}

// A mapped window of n model frames observes the clip frames that span (n − 1) model steps, and
// shows the clip frames inside the n model steps it predicts. Models that observe fewer frames
// than the longest one see the end of its window: all predict from the same frame.
int Session::inputN() const {
  // Observed clip frames of n model frames: those spanning (n − 1) model steps.
  auto span = [&](const motion::MappedMotion* map, int n) {
    return map ? int(std::ceil((n - 1) * framesPerModelFrame(map) - 1e-9)) + 1 : n;
  };
  int n = 0;
  for (const Track& t : tracks_) {
    const model::PredictorInfo& info = t.predictor->info();
    n = std::max(n, span(mappedFor(info), info.spec.inputN));
  }
  return n > 0 ? n : span(mapped(), 10);
}

int Session::outputN() const {
  // Predicted clip frames of n model frames: those inside the n model steps.
  auto span = [&](const motion::MappedMotion* map, int n) {
    return map ? std::max(1, int(std::floor(n * framesPerModelFrame(map) + 1e-9))) : n;
  };
  int n = 0;
  for (const Track& t : tracks_) {
    const model::PredictorInfo& info = t.predictor->info();
    n = std::max(n, span(mappedFor(info), info.spec.outputN));
  }
  return n > 0 ? n : span(mapped(), 10);
}

void Session::setWindowStart(int s) {
  windowStart_ = std::clamp(s, 0, lastStart());
}
void Session::setHorizon(int h) {
  horizon_ = std::clamp(h, 1, outputN());
}

void Session::resetCache() {
  std::lock_guard<std::mutex> lock(cacheMutex_);
  for (Track& t : tracks_) clearForecasts(t);
}

void Session::clearForecasts(Track& t) const {
  const size_t starts = size_t(std::max(0, lastStart() + 1));
  t.cache_.assign(starts, nullptr);
  t.rolling_.assign(starts, std::nanf(""));
  t.resident_ = 0;
}

std::shared_ptr<const Forecast> Session::cachedForecast(size_t track, int start) const {
  std::lock_guard<std::mutex> lock(cacheMutex_);
  if (track >= tracks_.size() || start < 0 || size_t(start) >= tracks_[track].cache_.size())
    return nullptr;
  return tracks_[track].cache_[size_t(start)];
}

bool Session::isComputed(size_t track, int start) const {
  std::lock_guard<std::mutex> lock(cacheMutex_);
  if (track >= tracks_.size() || start < 0) return false;
  const std::vector<float>& rolling = tracks_[track].rolling_;
  return size_t(start) < rolling.size() && !std::isnan(rolling[size_t(start)]);
}

std::shared_ptr<const Forecast> Session::forecast(size_t track, int start) {
  if (auto f = cachedForecast(track, start)) return f;
  if (!clip_ || track >= tracks_.size() || start < 0 || start > lastStart()) return nullptr;
  // The next windows too: whoever asks for one (playback, an export) usually asks for the next.
  std::vector<int> starts{start};
  for (int s = start + 1; s <= std::min(lastStart(), start + kOnDemandBatch - 1); ++s)
    if (!cachedForecast(track, s)) starts.push_back(s);
  computeBatch(track, starts, true);
  return cachedForecast(track, start);
}

void Session::computeBatch(size_t track, const std::vector<int>& starts, bool keep) {
  if (!maps_.empty()) return computeMappedBatch(track, starts, keep);
  model::Predictor& p = *tracks_[track].predictor;
  const model::PredictorInfo& info = p.info();
  const motion::JointSet& set = info.jointSet;
  const int inN = info.spec.inputN, outN = info.spec.outputN, nodes = set.nodeCount();
  const int batch = int(starts.size()), observedN = inputN();
  // This model's window ends where the longest one's does (docs/models.md §12.5).
  std::vector<float> in(size_t(batch) * inN * nodes), out(size_t(batch) * outN * nodes);
  for (int b = 0; b < batch; ++b)
    for (int t = 0; t < inN; ++t)
      for (size_t k = 0; k < set.used.size(); ++k)
        std::memcpy(&in[(size_t(b) * inN + t) * nodes + 3 * k],
                    truth_.at(starts[b] + observedN - inN + t, set.used[k]), 3 * sizeof(float));
  {
    std::lock_guard<std::mutex> lock(*tracks_[track].predictorMutex_);
    p.predictNodes(in.data(), batch, out.data());
  }
  std::vector<std::shared_ptr<const Forecast>> made;
  for (int b = 0; b < batch; ++b) {
    auto f = std::make_shared<Forecast>();
    f->predicted.resize(outN, truth_.joints);
    f->predicted.fps = truth_.fps;
    motion::Positions truth;
    truth.resize(outN, truth_.joints);
    for (int t = 0; t < outN; ++t) {
      int frame = std::min(starts[b] + observedN + t, truth_.frames - 1);
      // Constant joints come from the ground truth, as in LearnTrajDep's evaluation (docs/models.md
      // §6.1).
      std::memcpy(f->predicted.at(t, 0), truth_.at(frame, 0), sizeof(float) * 3 * truth_.joints);
      std::memcpy(truth.at(t, 0), truth_.at(frame, 0), sizeof(float) * 3 * truth_.joints);
      model::scatterNodes(set, &out[(size_t(b) * outN + t) * nodes], f->predicted.at(t, 0));
      f->predicted.frameIndex[t] = frame;
    }
    f->mpjpe = motion::mpjpePerFrame(f->predicted, truth);
    made.push_back(f);
  }
  store(track, starts, made, keep);
}

void Session::store(size_t track, const std::vector<int>& starts,
                    const std::vector<std::shared_ptr<const Forecast>>& made, bool keep) {
  std::lock_guard<std::mutex> lock(cacheMutex_);
  if (track >= tracks_.size()) return;
  Track& record = tracks_[track];
  std::vector<std::shared_ptr<const Forecast>>& cache = record.cache_;
  const int here = windowStart_.load(), radius = kResidentForecasts / 2;
  for (size_t b = 0; b < made.size(); ++b) {
    const size_t s = size_t(starts[b]);
    if (s >= cache.size()) continue;
    double sum = 0;
    for (float e : made[b]->mpjpe) sum += e;
    record.rolling_[s] =
        made[b]->mpjpe.empty() ? std::nanf("") : float(sum / made[b]->mpjpe.size());
    // The current window is always kept: it is what the caller is about to show.
    if (!keep && std::abs(int(s) - here) > radius && int(s) != here) continue;
    if (!cache[s]) ++record.resident_;
    cache[s] = made[b];
  }
  if (record.resident_ <= kResidentForecasts) return;
  auto justMade = [&](size_t s) {
    return keep && std::find(starts.begin(), starts.end(), int(s)) != starts.end();
  };
  for (size_t s = 0; s < cache.size(); ++s)
    if (cache[s] && std::abs(int(s) - here) > radius && !justMade(s))
      cache[s].reset(), --record.resident_;
}

std::vector<float> Session::rollingError(size_t track) const {
  std::lock_guard<std::mutex> lock(cacheMutex_);
  if (track >= tracks_.size()) return {};
  return tracks_[track].rolling_;
}

namespace {
// Windows per forecast batch: how often the worker publishes results and checks for cancelling.
// (The predictor itself forwards at most 32 windows at a time, for its GEMMs and memory.)
constexpr size_t kForecastBatch = 32;
}  // namespace

void Session::computeAll(const std::atomic<bool>* cancel,
                         const std::function<void(int, int)>& progress,
                         const ForecastWorkers& workers) {
  const int starts = lastStart() + 1;
  const int total = starts * int(tracks_.size());
  int done = 0;
  std::mutex progressMutex;  // the count and its reports stay in order across the workers
  auto advance = [&] {
    std::lock_guard<std::mutex> lock(progressMutex);
    ++done;
    if (progress && (done % 64 == 0 || done == total)) progress(done, total);
  };
  auto computeTrack = [&](size_t t) {
    // Nearest to the current start first, so what the user looks at fills in first.
    std::vector<int> order(size_t(std::max(starts, 0)));
    for (int s = 0; s < starts; ++s) order[size_t(s)] = s;
    int here = windowStart_.load();
    std::stable_sort(order.begin(), order.end(),
                     [&](int a, int b) { return std::abs(a - here) < std::abs(b - here); });
    std::vector<int> batch;
    for (size_t i = 0; i <= order.size(); ++i) {
      if (i < order.size() && !isComputed(t, order[i])) batch.push_back(order[i]);
      if ((batch.size() == kForecastBatch || i == order.size()) && !batch.empty()) {
        if (cancel && *cancel) return;
        computeBatch(t, batch, false);
        batch.clear();
      }
      if (i < order.size()) advance();
    }
  };
  std::atomic<size_t> nextTrack{0};
  auto work = [&] {
    for (size_t t = nextTrack++; t < tracks_.size(); t = nextTrack++) computeTrack(t);
  };
  const int threads = std::min(workers.count, int(tracks_.size()));
  if (threads <= 1) return work();
  std::vector<std::thread> pool;
  for (int i = 0; i < threads; ++i)
    pool.emplace_back([&] {
      if (workers.onStart) workers.onStart();
      work();
    });
  for (std::thread& t : pool) t.join();
}

}  // namespace mocast::app
