// Named joint sets: which joints of a dataset skeleton a model sees (one graph node per
// coordinate), which ignored joints copy a "twin" at evaluation, and how many joints the
// published MPJPE averages over (docs/models.md §5, §6.1). Besides the shipped sets, a BVH
// collection can define its own (own_joints.h): such a set carries its skeleton with it.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "motion/clip.h"
#include "motion/skeleton.h"

namespace mocast::motion {

// The name of every set a BVH collection defines from its own joints (config and meta.json).
inline constexpr const char* kCollectionJointSet = "collection";

struct JointSet {
  std::string name;                        // "h36m-22", "cmu-25" or "collection"
  Format skeleton = Format::H36m;          // the dataset skeleton the indices refer to (Bvh: own)
  int skeletonJoints = 0;                  // 32 or 38; a collection's own count
  std::vector<int> used;                   // ascending joint indices the model predicts
  std::vector<std::pair<int, int>> twins;  // (ignored joint, joint whose position it copies)
  // A collection's own skeleton: joint 0 is the root whose pose is removed, offsets in mm. Null
  // for the shipped sets, whose skeleton is the dataset's (dataset_skeletons.h).
  std::shared_ptr<const Skeleton> own;

  int nodeCount() const { return 3 * int(used.size()); }
  // Flat coordinate indices 3j+axis of the used joints (LTD's dim_used).
  std::vector<int> usedDims() const;
  bool isUsed(int joint) const;
  // Neither used nor a twin: constant under LTD's zero-root FK (e.g. the hips of H3.6M).
  bool isConstant(int joint) const;
};

// Whether two sets describe the same model joints: the same shipped set, or own sets with the
// same joint names, parents and used joints (their bone lengths may differ).
bool sameJointSet(const JointSet& a, const JointSet& b);

const JointSet& h36m22();
const JointSet& cmu25();
std::optional<JointSet> findJointSet(std::string_view name);
std::vector<std::string> jointSetNames();
// LTD keeps every second frame of the H3.6M and CMU files (docs/models.md §8); a model may be
// trained on every `frame_step`-th instead (docs/models.md §4.5).
inline constexpr int kDatasetFrameStep = 2;
// The rate of the exp-map files themselves: H3.6M 50 Hz; the CMU files state none and look like
// CMU's native 120 Hz (docs/data.md). 0 for other formats.
double datasetFileHz(Format format);
// "every frame", "every second frame", "every 5th frame": for messages and meta.json.
std::string everyNthFrame(int step);
// The true rate of the frames the models of `set` were trained on: H3.6M files are 50 Hz, CMU
// files 120 Hz, so 25 and 60 Hz at LTD's step, whatever the "40 ms" labels say; a collection's
// own joints are sampled at 25 Hz. A clip from elsewhere is resampled to this rate.
double trainingFramesHz(const JointSet& set, int frameStep = kDatasetFrameStep);
// The joint set a dataset clip is predicted with.
std::optional<JointSet> jointSetFor(Format f);

}  // namespace mocast::motion
