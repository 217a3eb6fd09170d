// A source clip (any BVH skeleton) seen through a joint map in a model's training convention
// (docs/data.md §5): root translation and rotation removed, millimetres, the dataset's axes (up +Y,
// left +X, facing +Z; a collection's own set keeps the pelvis's axes), any time sampled by slerp,
// and optionally the dataset's bone lengths. And the way back: a predicted dataset pose onto the
// source joints, in the clip's own place and size.
#pragma once

#include <string>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include "motion/clip.h"
#include "motion/joint_map.h"
#include "motion/local_poses.h"

namespace mocast::motion {

// What a user chooses about feeding a mapped clip to a model (defined once; the CLI's --map,
// --no-bone-scale and --model-fps fill it).
struct MappingOptions {
  std::string map;         // a map name; "" picks the best one
  bool scaleBones = true;  // retarget to the dataset's bone lengths before prediction
  double modelFps = 0.0;   // > 0: the rate the model's frames are at; 0: trainingFramesHz(set)
  NonRootPositions nonRootPositions = NonRootPositions::Replace;
};

// One instant of a mapped clip.
struct MappedSample {
  std::vector<glm::dvec3> source;   // every source joint, model frame, mm, clip's own size
  std::vector<glm::dvec3> target;   // each dataset joint's place on the source, same frame
  std::vector<glm::dvec3> dataset;  // the dataset skeleton the model sees (scaled if asked)
  glm::dvec3 pelvis{0.0};           // world position of the source pelvis, mm, file axes
  glm::dquat toWorld{1, 0, 0, 0};   // rotation: model frame → world (file axes)
};

class MappedMotion {
 public:
  static Result<MappedMotion> make(const Clip& clip, MapBinding binding,
                                   const MappingOptions& options);

  const MapBinding& binding() const { return binding_; }
  const JointSet& jointSet() const { return binding_.set; }
  double modelFps() const { return modelFps_; }
  bool scaleBones() const { return scaleBones_; }
  double clipFps() const { return poses_.fps; }
  int clipFrames() const { return poses_.frames; }

  MappedSample sample(double seconds) const;

  // A predicted dataset pose (skeletonJoints × 3, model frame) → every source joint, as world mm
  // in display axes (Y up, as forwardKinematics with yUp). Bone lengths and the joints the map
  // leaves out come from `observed` (the last observed instant); the root's place and rotation
  // from `at` (the models predict root-relative poses, so the true root carries them). Joints
  // with no mapped ancestor (a floor root above the hips) take their true place at `at`.
  void toSource(const float* predicted, const MappedSample& observed, const MappedSample& at,
                float* out) const;

  // Source joints that stand for a used dataset joint: the ones a mapped forecast is scored on.
  const std::vector<int>& scoredJoints() const { return scored_; }

  // Mean angle (degrees) between the model frame's +Y and the clip's world up over its frames: a
  // check that the map's hips and head give the dataset's upright axes (small for a standing
  // figure).
  double meanUprightDegrees() const;

 private:
  // align_ from the source's hips and head at rest to the dataset's (shipped sets).
  Status alignToDataset(const std::string& clipPath);

  Skeleton skeleton_;
  MapBinding binding_;
  LocalPoses poses_;
  double mmPerUnit_ = 1.0;
  bool zUp_ = false;
  double modelFps_ = 25.0;
  bool scaleBones_ = true;
  int pelvis_ = 0;
  glm::dquat align_{1, 0, 0, 0};         // pelvis-local rest axes → dataset axes
  std::vector<glm::dvec3> datasetRest_;  // dataset skeleton rest positions, mm
  std::vector<double> datasetLength_;    // dataset bone lengths, mm
  std::vector<int> scored_;
};

}  // namespace mocast::motion
