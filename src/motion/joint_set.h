// Named joint sets: which joints of a dataset skeleton a model sees (one graph node per
// coordinate), which ignored joints copy a "twin" at evaluation, and how many joints the
// published MPJPE averages over (models.md §3.4, §3.5, §4.2).
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "motion/clip.h"

namespace mocast::motion {

struct JointSet {
  std::string name;                        // "h36m-22", "cmu-25"
  Format skeleton = Format::H36m;          // the dataset skeleton the indices refer to
  int skeletonJoints = 0;                  // 32 or 38
  std::vector<int> used;                   // ascending joint indices the model predicts
  std::vector<std::pair<int, int>> twins;  // (ignored joint, joint whose position it copies)

  int nodeCount() const { return 3 * int(used.size()); }
  // Flat coordinate indices 3j+axis of the used joints (LTD's dim_used).
  std::vector<int> usedDims() const;
  bool isUsed(int joint) const;
  // Neither used nor a twin: constant under LTD's zero-root FK (e.g. the hips of H3.6M).
  bool isConstant(int joint) const;
};

const JointSet& h36m22();
const JointSet& cmu25();
std::optional<JointSet> findJointSet(std::string_view name);
std::vector<std::string> jointSetNames();
// The true rate of the frames the models of `set` were trained on: H3.6M files are 50 Hz, CMU
// files 120 Hz, and LTD keeps every second frame of both (models.md §3.1, §10), so 25 and 60 Hz,
// whatever the "40 ms" labels say. A clip from elsewhere is resampled to this rate.
double trainingFramesHz(const JointSet& set);
// The joint set a dataset clip is predicted with.
std::optional<JointSet> jointSetFor(Format f);

}  // namespace mocast::motion
