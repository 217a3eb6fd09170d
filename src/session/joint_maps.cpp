// Shipped joint maps (see joint_maps.h).
#include "session/joint_maps.h"

#include <cstdlib>

#include "motion/own_joints.h"
#include "motion/structure_map.h"
#include "session/resources.h"

namespace mocast::app {

std::string jointMapsDir() {
  // MOCAST_JOINTMAPS points at another folder of maps (a user's own, or a test's source tree).
  const char* env = std::getenv("MOCAST_JOINTMAPS");
  return env && *env ? std::string(env) : resourcePath("configs/jointmaps");
}

Result<std::vector<motion::JointMap>> shippedJointMaps() {
  static const Result<std::vector<motion::JointMap>> maps = motion::loadJointMaps(jointMapsDir());
  return maps;
}

Result<motion::MapBinding> bindClip(const motion::Clip& clip, const motion::JointSet& set,
                                    std::string_view forced) {
  if (set.own) {
    if (!forced.empty())
      return makeError(clip.path, 0, 0,
                       "--map " + std::string(forced) +
                           " names a joint map, but this model predicts its training "
                           "collection's own joints",
                       "leave out --map: such a model matches the clip's joints by name");
    return motion::bindOwnJoints(set, clip.skeleton, clip.path);
  }
  MOCAST_ASSIGN_OR_RETURN(auto maps, shippedJointMaps());
  return motion::bindClipSkeleton(maps, clip, set, forced);
}

}  // namespace mocast::app
