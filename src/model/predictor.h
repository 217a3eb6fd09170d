// The Predictor interface: a window of observed positions in, future positions out. Callers
// never see DCT coefficients or node layouts. The baselines are here (no LibTorch): zero and
// constant velocity; LtdGcn and DenseGcn are in the mocast_model plugin.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "model/model_spec.h"
#include "model/precision.h"
#include "motion/joint_set.h"
#include "motion/positions.h"

namespace mocast::model {

struct PredictorInfo {
  std::string name;  // meta.json name, e.g. "ltd-cmu-3d-10-25", or "zero-velocity"
  ModelSpec spec;
  motion::JointSet jointSet;
  double fps = 25.0;  // the rate the model's frames are at (dataset convention)
  // Every frameStep-th frame of the H3.6M or CMU files (BVH-trained models: the step whose rate
  // they were sampled at, motion::trainingFramesHz).
  int frameStep = motion::kDatasetFrameStep;
  std::string checkpoint;                    // folder it was loaded from ("" for built-ins)
  Precision precision = Precision::Float32;  // resolved (never Auto)
  // How its forecasts are mixed with the baselines (model/blended_predictor.h); "" when not.
  std::string blend;

  // The true rate of the model's frames: a clip from elsewhere is resampled to it.
  double framesHz() const { return motion::trainingFramesHz(jointSet, frameStep); }
};

struct CheckpointMeta;
// What a checkpoint's meta.json says about the predictor loaded from `checkpointDir`.
PredictorInfo infoFromMeta(const CheckpointMeta& meta, const std::string& checkpointDir);

class Predictor {
 public:
  virtual ~Predictor() = default;
  virtual const PredictorInfo& info() const = 0;

  // observed: batch × inputN × nodeCount (the joint set's coordinates, mm, zero-rooted);
  // future:   batch × outputN × nodeCount.
  virtual void predictNodes(const float* observed, int batch, float* future) = 0;
};

// Whole-skeleton forecast for one window: `observed` holds inputN frames of the dataset skeleton
// (zero-rooted, mm). Used joints are predicted, twin joints copy their twin, and the remaining
// joints keep their last observed position (they are constant under the LTD convention).
motion::Positions forecast(Predictor& predictor, const motion::Positions& observed);

// The same for many windows at once (faster: one batch per call of `batchSize`).
std::vector<motion::Positions> forecastMany(Predictor& predictor,
                                            const std::vector<motion::Positions>& observed,
                                            int batchSize = 256);

// Writes predicted node coordinates of one frame into a full-skeleton frame and fills twins.
void scatterNodes(const motion::JointSet& set, const float* nodes, float* skeletonFrame);

// Zero-velocity: every future frame repeats the last observed one.
std::unique_ptr<Predictor> makeZeroVelocity(const motion::JointSet& set, int inputN, int outputN,
                                            double fps = 25.0,
                                            int frameStep = motion::kDatasetFrameStep);

// Constant velocity: the last observed velocity (last frame minus the one before) carried on.
std::unique_ptr<Predictor> makeConstantVelocity(const motion::JointSet& set, int inputN,
                                                int outputN, double fps = 25.0,
                                                int frameStep = motion::kDatasetFrameStep);

}  // namespace mocast::model
