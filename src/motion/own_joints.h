// A BVH collection's own joints as a model joint set (joint_set "collection", issue 6 §3): the
// first file's skeleton from its pelvis down, in mm, predicting every joint with a non-zero rest
// offset; and a clip of the same skeleton bound to such a set by joint name, so that it goes
// through motion::MappedMotion like a clip seen through a joint map.
#pragma once

#include <string>

#include "base/result.h"
#include "motion/clip.h"
#include "motion/joint_map.h"
#include "motion/joint_set.h"

namespace mocast::motion {

// The name of the by-name binding (where a joint map's name would be shown).
inline constexpr const char* kByNameBinding = "joints-by-name";

// The joint whose translation and rotation are removed: going down from the first root, the
// first joint with more than one child (the hips, where the legs and the spine meet; below a
// static floor root such as Bandai-Namco's joint_Root). The root itself when the skeleton never
// branches.
int pelvisJoint(const Skeleton& skeleton);

// The set of `clip`'s skeleton: joint 0 is its pelvis, then every joint below the pelvis in file
// order, offsets in mm (the clip's detected or given units). Used: the joints of at least 1 mm
// rest offset; each zero-length joint (End Sites of zero offset) copies its nearest used ancestor.
Result<JointSet> ownJointSet(const Clip& clip);

// The set from its parts, as a checkpoint records them (parents before children, joint 0 the
// only root, offsets in mm); `used` and `twins` are taken as given.
JointSet makeOwnJointSet(const std::vector<std::string>& names, const std::vector<int>& parents,
                         const std::vector<glm::dvec3>& offsetsMm, std::vector<int> used,
                         std::vector<std::pair<int, int>> twins);

// `source`'s joints bound to an own set by name (exact, else case- and punctuation-insensitive).
// An error names the joints the set needs that the clip lacks, or a joint that hangs from another
// parent than in the set.
Result<MapBinding> bindOwnJoints(const JointSet& set, const Skeleton& source,
                                 const std::string& clipPath);

}  // namespace mocast::motion
