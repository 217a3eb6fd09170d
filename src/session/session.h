// The one document everyone reads: a clip (as ground-truth positions at the models' rate), the
// models (tracks) and the current prediction start and horizon, with forecasts and errors cached
// per start frame. The viewer, `mocast render`, `predict`-like exports all go through it.
//
// Frame indices are at the session rate: the dataset's 25 Hz for H3.6M/CMU clips, the clip's
// own rate otherwise. A window starting at s observes frames s..s+inputN-1 and predicts the
// next outputN frames; the "prediction start" is s + inputN. inputN is the longest of the
// models' input lengths; a model that observes fewer frames sees the last of them, so every
// model predicts from the same frame. A BVH clip reaches the models through a joint map
// (motion/mapped_motion.h): the models see it resampled to their own rate (one map per rate, all
// of one joint set), and inputN / outputN count the clip's frames those model frames span.
#pragma once

#include <atomic>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec4.hpp>

#include "model/predictor.h"
#include "motion/clip.h"
#include "motion/load_options.h"
#include "motion/mapped_motion.h"
#include "motion/positions.h"
#include "session/landmarks.h"

namespace mocast::app {

struct Forecast {
  motion::Positions predicted;  // outputN × joints, mm
  std::vector<float> mpjpe;     // per predicted frame, averaged over every skeleton joint
};

class Session;

// A model as a session holds it, to be held by another session too: the predictor and the lock
// that lets one call of it run at a time. The viewer's clip check scores the viewer's own models
// this way, instead of loading them twice.
struct SharedModel {
  std::string source;  // checkpoint folder, or the baseline's name
  std::shared_ptr<model::Predictor> predictor;
  std::shared_ptr<std::mutex> lock;
};

struct Track {
  std::string name;    // meta.json name, or "zero-velocity"
  std::string source;  // checkpoint folder, or "zero-velocity"
  glm::vec4 color{1.0f};
  bool visible = true;
  std::shared_ptr<model::Predictor> predictor;

 private:
  friend class Session;
  // The session's record of this track's forecasts, read and written under its cache lock.
  std::vector<std::shared_ptr<const Forecast>> cache_;  // [start]; null: evicted or not made
  std::vector<float> rolling_;  // [start]: mean error over the horizon, NaN until made
  int resident_ = 0;            // non-null entries of cache_
  std::shared_ptr<std::mutex> predictorMutex_;  // one call of the model at a time, snapshots too
};

// How Session::computeAll spreads the tracks over threads: `count` threads take the next track
// not yet taken, each after running `onStart` (e.g. to give itself its share of the cores).
struct ForecastWorkers {
  int count = 1;  // 1: the calling thread computes every track, nothing else runs
  std::function<void()> onStart;
};

class Session {
 public:
  Session();
  ~Session();

  Status openClip(const std::string& path, const motion::LoadOptions& options = {},
                  const motion::MappingOptions& mapping = {});
  // Adds a model; it must predict the clip's joint set. The prediction start stays; the other
  // tracks' forecasts are dropped only when the model observes more frames than they all do.
  // The first model with weights makes the baselines before it take its joint set and window.
  Status addTrack(std::unique_ptr<model::Predictor> predictor, const std::string& source);
  // The same for a model another session holds (see share): both run it, one call at a time.
  Status addTrack(SharedModel model);
  SharedModel share(size_t track) const;
  void removeTrack(size_t index);

  bool hasClip() const { return clip_ != nullptr; }
  const motion::Clip& clip() const { return *clip_; }
  const motion::Positions& truth() const { return truth_; }  // every frame, session rate
  const std::vector<int>& parents() const { return parents_; }
  const std::vector<std::string>& jointNames() const { return jointNames_; }
  double fps() const { return truth_.fps; }
  // Milliseconds per frame as the models label them (40 for the datasets' 25 Hz convention).
  double labelledFrameMs() const { return 1000.0 / fps(); }
  // Real milliseconds per session frame when the clip's true rate differs from the label (CMU).
  double realFrameMs() const;
  int frameCount() const { return truth_.frames; }
  float floorHeight() const { return floorY_; }
  // Joints not drawn: a root that never moves while the body travels (Bandai's joint_Root at the
  // world origin) would draw a bone from the origin to the pelvis. Empty when none.
  const std::vector<bool>& hiddenJoints() const { return hiddenJoints_; }
  // The joint the camera follows: the first one drawn (the pelvis when a static root is hidden).
  int followJoint() const { return followJoint_; }
  // Hips, head, wrists and ankles by role (camera presets, trails); -1 where not found.
  const Landmarks& landmarks() const { return landmarks_; }

  std::vector<Track>& tracks() { return tracks_; }
  const std::vector<Track>& tracks() const { return tracks_; }
  int inputN() const;   // the longest of the models' (10 without models), in session frames
  int outputN() const;  // the longest horizon among the models (10 without models), session frames

  // The joint map a BVH clip is fed to the models through (null for dataset clips and before a
  // model is added): the first model's rate; mappedFor gives each model's.
  const motion::MappedMotion* mapped() const { return maps_.empty() ? nullptr : &maps_.front(); }
  const motion::MappedMotion* mappedFor(const model::PredictorInfo& model) const;
  // The rates the models see a BVH clip at, in the order they were added (empty otherwise).
  std::vector<double> modelRates() const;
  // Valid window starts: 0 .. lastStart().
  int lastStart() const { return std::max(0, frameCount() - inputN() - outputN()); }

  int windowStart() const { return windowStart_.load(); }
  void setWindowStart(int s);
  int predictionStart() const { return windowStart() + inputN(); }
  void setPredictionStart(int p) { setWindowStart(p - inputN()); }
  int horizon() const { return horizon_; }  // 1..outputN
  void setHorizon(int h);

  // The forecast of `track` for the window starting at `start`, computed now if needed.
  std::shared_ptr<const Forecast> forecast(size_t track, int start);
  // The cached forecast or nullptr (never computes). Only the kResidentForecasts windows nearest
  // the current start stay cached; the rest are recomputed on demand.
  std::shared_ptr<const Forecast> cachedForecast(size_t track, int start) const;
  // Mean MPJPE over the horizon of every window start (NaN where not computed yet). Kept for
  // every start, evicted or not.
  std::vector<float> rollingError(size_t track) const;
  // A 4,000-frame clip with 3 models would hold ~140 MB of forecasts; the viewer shows one
  // window at a time and plots only the rolling error, so it keeps this many per track (±10 s
  // around the start at 25 Hz).
  static constexpr int kResidentForecasts = 512;
  // Windows computed together when a forecast is asked for that is not cached.
  static constexpr int kOnDemandBatch = 8;
  // Computes every missing forecast, in batches, nearest to the current start first.
  // `cancel` stops it early; `progress` gets (done, total), from one thread at a time.
  void computeAll(const std::atomic<bool>* cancel = nullptr,
                  const std::function<void(int, int)>& progress = {},
                  const ForecastWorkers& workers = {});

  // A copy for another thread (the viewer's export): the clip, the tracks (sharing their
  // predictors and each predictor's lock, so no model runs twice at once), the current window and
  // the forecasts cached so far. Later changes to either session do not reach the other.
  std::unique_ptr<Session> snapshot() const;

  // Errors worth showing the user (load failures, incompatible models).
  std::vector<std::string>& messages() { return messages_; }

 private:
  void resetCache();
  // The ground truth and what is read from it (floor, static roots), at the clip's step.
  void seeClip();
  // After a track came or went: see addTrack.
  void keepPredictionStart(int inputBefore, int predictionBefore);
  // Sets hiddenJoints_ and followJoint_ from truth_.
  void findStaticRoots();
  // Whether the window at `start` has been predicted (its rolling error is known).
  bool isComputed(size_t track, int start) const;
  // `keep`: cache all of these, however far from the current start (asked for on demand).
  void computeBatch(size_t track, const std::vector<int>& starts, bool keep);
  void computeMappedBatch(size_t track, const std::vector<int>& starts, bool keep);
  // Empty forecast records for every window start of the clip.
  void clearForecasts(Track& track) const;
  // Records the rolling errors of `made` (one per start), caches those near the current start
  // (or all, with `keep`), and evicts the ones farthest from it beyond kResidentForecasts.
  void store(size_t track, const std::vector<int>& starts,
             const std::vector<std::shared_ptr<const Forecast>>& made, bool keep);
  // The baseline tracks remade like `model` when no track has weights yet, else none (addTrack).
  Result<std::vector<std::unique_ptr<model::Predictor>>> baselinesLike(
      const model::Predictor& model) const;
  // `firstModel`: the model sets the step the clip is seen at, so any step fits.
  Status checkDatasetClipFits(const model::PredictorInfo& model, const std::string& source,
                              bool firstModel) const;
  // Drops the maps at rates no track uses any longer, keeping the first while none does.
  void dropUnusedMaps();
  // The rate a BVH clip is resampled to for `model`: --model-fps, or the model's own.
  double modelFps(const model::PredictorInfo& model) const;
  // Model frames → session frames for window lengths (1 when no map is in use).
  double framesPerModelFrame(const motion::MappedMotion* map) const;

  std::unique_ptr<motion::Clip> clip_;
  motion::MappingOptions mapping_;
  std::vector<motion::MappedMotion> maps_;  // one per model rate; the first is mapped()
  motion::Positions truth_;
  std::vector<int> parents_;
  std::vector<std::string> jointNames_;
  float floorY_ = 0.0f;
  std::vector<bool> hiddenJoints_;
  int followJoint_ = 0;
  Landmarks landmarks_;
  std::vector<Track> tracks_;
  std::atomic<int> windowStart_{0};  // read by the forecasting thread
  int horizon_ = 1;
  mutable std::mutex cacheMutex_;  // guards each track's forecast record
  std::vector<std::string> messages_;
};

}  // namespace mocast::app
