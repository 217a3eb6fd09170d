// The shipped joint maps (configs/jointmaps under the resource root, or $MOCAST_JOINTMAPS), read
// once, and the one place the app binds a BVH clip to a model's joint set through them.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "motion/clip.h"
#include "motion/joint_map.h"

namespace mocast::app {

// The folder they come from (the model plugin reads it too, for BVH-collection training).
std::string jointMapsDir();
Result<std::vector<motion::JointMap>> shippedJointMaps();

// The detected map (or the one named `forced`) for `clip` and `set`; for a collection's own set,
// the clip's joints by name (motion/own_joints.h).
Result<motion::MapBinding> bindClip(const motion::Clip& clip, const motion::JointSet& set,
                                    std::string_view forced);

}  // namespace mocast::app
